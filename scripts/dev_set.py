#!/usr/bin/env python3
"""Runs the development set and writes its table into docs/results.md.

The development set is the ten real floors of ../shared/worlds/ipa (the IPA room segmentation
benchmark's maps, with their hand-drawn rooms) and the bundled worlds of assets/worlds, at both
simulator profiles and seeds 1-3, 320x240, 10 Hz. Each sequence is simulated once and mapped with
every configuration asked for (`--variant NAME=CONFIG.json`; the default configuration is always
`on`), so an ablation costs one run a sequence, not one simulation. Each run is scored by
`roomslam eval --map --world --json`; the records go to WORK/records.jsonl (the command to
WORK/command.txt), which `--table-only` turns into the tables again without running anything.

Usage:
  scripts/dev_set.py [--worlds ipa|bundled|all|NAME,...] [--profiles default,realistic]
                     [--seeds 1,2,3] [--jobs 2] [--work DIR] [--bin ROOMSLAM] [--ipa DIR]
                     [--variant NAME=CONFIG ...] [--ablate SECTION.KEY[=VALUE],...]
                     [--about TEXT] [--join DIR[:on=NAME],...] [--write docs/results.md] [--table-only]

`--about` says in a sentence what build the sweep ran (kept in WORK/about.txt, quoted in the table's
header). `--join` adds the variants of other sweeps' WORK folders to the tables, each sweep named in
the header with its command and its about.txt; a joined sweep's own `on` rows are left out, and the
header says in how many runs they differ from this sweep's `on`, so that a reader knows whether the
joined rows compare with this build's defaults. `--join DIR:on=NAME` adds that sweep's `on` rows too,
as variant NAME: the build before a rule, when the rule switched off maps byte for byte as it did,
so that a new rule's off-and-on figure needs no second mapping of every sequence.
"""

import argparse
import concurrent.futures
import json
import os
import pathlib
import re
import shutil
import subprocess
import sys
import time

ROOT = pathlib.Path(__file__).resolve().parent.parent
BIN = ROOT / "build" / "bin" / "roomslam"
IPA = (ROOT / ".." / "shared" / "worlds" / "ipa").resolve()
BUNDLED = ROOT / "assets" / "worlds"

# The targets: rooms as the benchmark scores them, the trajectory per profile, objects.
TARGETS = {
    "recall": 0.85, "precision": 0.85, "worst_overlap": 0.10, "least_covered": 0.80,
    "ate": {"default": 0.10, "realistic": 0.25}, "ate_ratio": {"default": 0.25, "realistic": 0.50},
    "objects_found": 0.60, "object_error": 0.25, "unmatched": 0.10,
}
BEGIN, END = "<!-- dev_set.py: begin -->", "<!-- dev_set.py: end -->"


def worlds(selection):
    if selection in ("ipa", "all") and not IPA.is_dir():
        sys.exit(f"dev_set.py: no folder {IPA} of the IPA worlds: give it with --ipa DIR")
    ipa = sorted(IPA.glob("*.json")) if IPA.is_dir() else []
    bundled = sorted(BUNDLED.glob("*.json"))
    if selection == "ipa":
        return ipa
    if selection == "bundled":
        return bundled
    if selection == "all":
        return ipa + bundled
    by_name = {w.stem: w for w in ipa + bundled}
    chosen = []
    for name in selection.split(","):
        if name not in by_name:
            sys.exit(f"dev_set.py: --worlds: no world named {name!r} (have {', '.join(sorted(by_name))})")
        chosen.append(by_name[name])
    return chosen


def run(command):
    result = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if result.returncode != 0:
        raise RuntimeError(f"{' '.join(map(str, command))}: exit {result.returncode}\n{result.stderr[-2000:]}")
    return result.stdout


def score(world, profile, seed, variants, work):
    """Simulates one sequence, maps it with each variant and returns one record per variant."""
    name = f"{world.stem}-{profile}-{seed}"
    sequence = work / name
    start = time.monotonic()
    run([BIN, "simulate", world, "-o", sequence, "--width", "320", "--height", "240", "--rate", "10",
         "--seed", str(seed), "--profile", profile])
    simulated = time.monotonic() - start
    records = []
    try:
        for variant, config in variants.items():
            out = work / f"{name}-{variant}"
            began = time.monotonic()
            command = [BIN, "run", sequence, "-o", out]
            if config:
                command += ["--config", config]
            summary = run(command)
            seconds = time.monotonic() - began
            # The run's own figure: the dead reckoning at the frames' times (an odometry file's
            # clock may be offset from the ground truth's, so its poses need not match by stamp).
            odometry = re.search(r"odometry alone: ([0-9.]+)", summary)
            evaluation = out / "evaluation.json"
            run([BIN, "eval", "--gt", sequence / "groundtruth.txt", "--est", out / "trajectory.txt",
                 "--map", out / "map.json", "--world", sequence / "world.json",
                 "--json", evaluation])
            figures = json.loads(evaluation.read_text())
            records.append({"world": world.stem, "set": "ipa" if world.parent == IPA else "bundled",
                            "profile": profile, "seed": seed, "variant": variant,
                            "simulate_s": simulated, "run_s": seconds, "ate_m": figures["ate"]["rmse_m"],
                            "odometry_ate_m": float(odometry.group(1)) if odometry else None, "map": figures["map"]})
            shutil.rmtree(out)
    finally:
        shutil.rmtree(sequence, ignore_errors=True)
    return records


def misses(r):
    """The targets a run misses, as short words."""
    rooms, objects, profile = r["map"]["rooms"], r["map"]["objects"], r["profile"]
    missed = []
    if rooms["recall"] is not None and rooms["recall"] < TARGETS["recall"]:
        missed.append("recall")
    if rooms["precision"] is None or rooms["precision"] < TARGETS["precision"]:
        missed.append("precision")
    if rooms["worst_overlap"] > TARGETS["worst_overlap"]:
        missed.append("overlap")
    if rooms["least_covered"] is not None and rooms["least_covered"] < TARGETS["least_covered"]:
        missed.append("coverage")
    if r["ate_m"] > TARGETS["ate"][profile]:
        missed.append("ATE")
    if r["odometry_ate_m"] and r["ate_m"] > TARGETS["ate_ratio"][profile] * r["odometry_ate_m"]:
        missed.append("ratio")
    if found_share(objects) is not None and found_share(objects) < TARGETS["objects_found"]:
        missed.append("objects")
    if objects["mapped_of_world_classes"] and objects["median_error_m"] >= TARGETS["object_error"]:
        missed.append("object error")
    if objects["duplicates"] > 0:
        missed.append("duplicates")
    if objects["mapped"] and objects["unmatched"] > TARGETS["unmatched"] * objects["mapped"]:
        missed.append("unmatched")
    return missed


def found_share(objects):
    """The share of the objects the camera saw (of all the world's, in records made before the
    simulator counted them) with a mapped object of their class within 0.6 m."""
    if objects.get("detected") is not None:
        return objects["detected_found_within_0.6_m"] / objects["detected"] if objects["detected"] else None
    return objects["true_found_within_0.6_m"] / objects["true"] if objects["true"] else None


def mean(values):
    values = [v for v in values if v is not None]
    return sum(values) / len(values) if values else None


def fmt(value, digits=2):
    return "n/a" if value is None else f"{value:.{digits}f}"


def per_map_table(records, variant="on"):
    rows = ["| world | profile | runs | recall (min) | precision (min) | worst overlap (max) | least covered (min) | "
            "ATE m (max) | ATE / odometry (max) | objects found (min) | median object error m (max) | duplicates | "
            "unmatched (max) | targets met | missed |",
            "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
    groups = {}
    for r in records:
        if r["variant"] == variant:
            groups.setdefault((r["set"], r["world"], r["profile"]), []).append(r)
    for (_, world, profile), runs in sorted(groups.items()):
        rooms = [r["map"]["rooms"] for r in runs]
        objects = [r["map"]["objects"] for r in runs]
        found = [found_share(o) for o in objects]
        unmatched = [o["unmatched"] / o["mapped"] if o["mapped"] else 0.0 for o in objects]
        missed = sorted({m for r in runs for m in misses(r)})
        rows.append(
            f"| {world} | {profile} | {len(runs)} | {fmt(min_or_none(x['recall'] for x in rooms))} | "
            f"{fmt(min_or_none(x['precision'] for x in rooms))} | {100 * max(x['worst_overlap'] for x in rooms):.0f} % | "
            f"{fmt(min_or_none(x['least_covered'] for x in rooms))} | {max(r['ate_m'] for r in runs):.3f} | "
            f"{ratio(runs)} | {fmt(min_or_none(found))} | "
            f"{max(o['median_error_m'] for o in objects):.3f} | {sum(o['duplicates'] for o in objects)} | "
            f"{100 * max(unmatched):.0f} % | {sum(not misses(r) for r in runs)} of {len(runs)} | "
            f"{', '.join(missed) or '-'} |")
    return rows


def ratio(runs):
    """The largest ATE over the odometry's of the runs that have the odometry's (0: not measured)."""
    ratios = [r["ate_m"] / r["odometry_ate_m"] for r in runs if r["odometry_ate_m"]]
    missing = len(runs) - len(ratios)
    text = f"{100 * max(ratios):.0f} %" if ratios else "n/a"
    return text + (f" ({missing} not measured)" if missing else "")


def min_or_none(values):
    values = [v for v in values if v is not None]
    return min(values) if values else None


def totals_table(records):
    rows = ["| variant | set | runs | mean recall | mean precision | runs with overlap > 10 % | mean ATE m | "
            "mean objects found | duplicates | runs meeting every target |",
            "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
    groups = {}
    for r in records:
        groups.setdefault((r["variant"] != "on", r["variant"], r["set"]), []).append(r)
    for (_, variant, world_set), runs in sorted(groups.items()):
        rooms = [r["map"]["rooms"] for r in runs]
        objects = [r["map"]["objects"] for r in runs]
        rows.append(
            f"| {variant} | {world_set} | {len(runs)} | {fmt(mean(x['recall'] for x in rooms), 3)} | "
            f"{fmt(mean(x['precision'] for x in rooms), 3)} | {sum(x['worst_overlap'] > 0.10 for x in rooms)} | "
            f"{mean(r['ate_m'] for r in runs):.3f} | "
            f"{fmt(mean(found_share(o) for o in objects))} | "
            f"{sum(o['duplicates'] for o in objects)} | {sum(not misses(r) for r in runs)} of {len(runs)} |")
    return rows


def load(work):
    """A sweep's records, command and about text (empty where the sweep kept none)."""
    records_file, command_file, about_file = work / "records.jsonl", work / "command.txt", work / "about.txt"
    if not records_file.is_file():
        sys.exit(f"dev_set.py: {records_file}: no such file (a sweep's --work folder holds one)")
    records = []
    for number, line in enumerate(records_file.read_text().splitlines(), 1):
        if not line.strip():
            continue
        try:
            records.append(json.loads(line))
        except json.JSONDecodeError as error:
            sys.exit(f"dev_set.py: {records_file}:{number}: not a JSON record ({error.msg})")
    command = command_file.read_text().strip() if command_file.is_file() else "scripts/dev_set.py"
    about = about_file.read_text().strip() if about_file.is_file() else ""
    return records, command, about


def join(records, sweeps):
    """This sweep's records with the other sweeps' variants, and a sentence on each joined sweep.

    `sweeps` holds (WORK folder, name or None): with a name, that sweep's own `on` rows join too, as
    variant NAME (the build before a rule, when the rule switched off maps as that build did)."""
    def key(r):
        return r["world"], r["profile"], r["seed"]
    own_on = {key(r): r for r in records if r["variant"] == "on"}
    own_variants = {r["variant"] for r in records}
    joined, sentences = list(records), []
    for work, on_as in sweeps:
        theirs, command, about = load(work)
        pairs = [(r, own_on[key(r)]) for r in theirs if r["variant"] == "on" and key(r) in own_on]
        differ = sum((a["map"], a["ate_m"]) != (b["map"], b["ate_m"]) for a, b in pairs)
        compared = len(pairs)
        added = [r for r in theirs if r["variant"] != "on"]
        if on_as:
            added += [dict(r, variant=on_as) for r in theirs if r["variant"] == "on"]
        clash = {r["variant"] for r in added} & own_variants
        if clash:
            sys.exit(f"dev_set.py: --join {work}: variant {sorted(clash)[0]!r} is in more than one sweep")
        own_variants |= {r["variant"] for r in added}
        joined += added
        names = ", ".join(f"`{v}`" for v in sorted({r["variant"] for r in added})) or "none"
        renamed = f" (its `on` as `{on_as}`)" if on_as else ""
        sentences.append(f"Joined: the rows {names} of `{command}`{renamed}" + (f" ({about})" if about else "") +
                         f"; that sweep's own `on` differs from this one's in {differ} of the {compared} runs "
                         "both made.")
    return joined, sentences


def section(records, command, about="", joined=()):
    seeds = sorted({r["seed"] for r in records})
    profiles = sorted({r["profile"] for r in records})
    counted = all(r["map"]["objects"].get("detected") is not None for r in records)
    denominator = ("the objects the camera saw (boxed in 10 frames or more)" if counted else
                   "all of the world's objects (these records predate the simulator's counts of what the camera saw)")
    lines = [BEGIN, "## The development set", "",
             f"Made by `{command}`" + (f" ({about})" if about else "") + f", table written "
             f"{time.strftime('%Y-%m-%d')} ({len(records)} runs; seeds "
             f"{', '.join(map(str, seeds))}; profiles {', '.join(profiles)}; 320x240, 10 Hz). Each row is one "
             "world at one profile over its seeds, with the worst seed's figure in each column. Rooms are scored "
             "as the IPA benchmark scores a segmentation (recall over the true rooms the path enters, precision "
             "over the mapped rooms); objects found are the share of " + denominator + " with a mapped object "
             "of their class within 0.6 m." + "".join(" " + sentence for sentence in joined), "",
             "Targets: recall and precision >= 0.85, worst overlap <= 10 %, every entered room >= 80 % covered, "
             "ATE <= 0.10 m and 25 % of the odometry's (default) or 0.25 m and 50 % (realistic), objects found "
             ">= 60 %, median object error < 0.25 m, no duplicates, <= 10 % unmatched.", "",
             "### Totals", ""] + totals_table(records) + ["", "### Per world (configuration `on`)", ""]
    lines += per_map_table(records) + ["", END]
    return "\n".join(lines) + "\n"


def write_results(path, text):
    old = path.read_text() if path.exists() else "# Results\n\nTables written by the scripts that measure them.\n\n"
    if BEGIN in old and END in old:
        new = old[: old.index(BEGIN)] + text + old[old.index(END) + len(END) + 1:]
    else:
        new = old.rstrip("\n") + "\n\n" + text
    temporary = path.with_suffix(".md.tmp")
    temporary.write_text(new)
    os.replace(temporary, path)


def main():
    global BIN, IPA
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--worlds", default="all")
    parser.add_argument("--profiles", default="default,realistic")
    parser.add_argument("--seeds", default="1,2,3")
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--bin", type=pathlib.Path, default=BIN, help="the roomslam executable to run")
    parser.add_argument("--ipa", type=pathlib.Path, default=IPA, help="the folder of the IPA worlds")
    parser.add_argument("--work", type=pathlib.Path, default=pathlib.Path("/tmp/roomslam-dev-set"))
    parser.add_argument("--variant", action="append", default=[], help="NAME=CONFIG.json, mapped beside 'on'")
    parser.add_argument("--ablate", default="",
                        help="SECTION.KEY[=VALUE],...: a variant KEY_off for each switch, set false, or KEY_VALUE "
                             "for each parameter set to VALUE (the paper's value of a changed default)")
    parser.add_argument("--write", type=pathlib.Path, help="results file to write the tables into")
    parser.add_argument("--table-only", action="store_true", help="tables from WORK/records.jsonl, no runs")
    parser.add_argument("--about", help="a sentence on the build the sweep runs, kept in WORK/about.txt")
    parser.add_argument("--join", default="",
                        help="DIR[:on=NAME],...: other sweeps' WORK folders whose variants join the tables; "
                             "on=NAME adds that sweep's own `on` rows as variant NAME")
    args = parser.parse_args()

    BIN = args.bin.resolve()
    IPA = args.ipa.resolve()
    records_file = args.work / "records.jsonl"
    if not args.table_only:
        variants = {"on": None}
        for item in args.variant:
            name, _, config = item.partition("=")
            if not name or not config or name == "on" or not pathlib.Path(config).is_file():
                sys.exit(f"dev_set.py: --variant {item!r}: expected NAME=CONFIG.json naming a file, NAME not 'on'")
            variants[name] = str(pathlib.Path(config).resolve())
        args.work.mkdir(parents=True, exist_ok=True)
        for switch in filter(None, args.ablate.split(",")):
            setting, _, value = switch.partition("=")
            table, _, key = setting.partition(".")
            name = f"{key}_{value}" if value else f"{key}_off"
            try:  # an integer stays one: integer keys refuse 3.0
                number = (int(value) if value.lstrip("-").isdigit() else float(value)) if value else False
            except ValueError:
                number = None
            if not table or not key or name in variants or number is None:
                sys.exit(f"dev_set.py: --ablate {switch!r}: expected SECTION.KEY or SECTION.KEY=NUMBER, each once")
            config = args.work / f"{name}.json"
            config.write_text(json.dumps({"format": "roomslam-config/1", table: {key: number}}) + "\n")
            variants[name] = str(config)
        cases = [(w, p, int(s)) for w in worlds(args.worlds) for p in args.profiles.split(",")
                 for s in args.seeds.split(",")]
        records_file.write_text("")
        # --about's sentence is kept on its own (about.txt), not in the command.
        command, skip = ["scripts/dev_set.py"], False
        for argument in sys.argv[1:]:
            if not skip and argument != "--about" and not argument.startswith("--about="):
                command.append(argument)
            skip = argument == "--about"
        (args.work / "command.txt").write_text(" ".join(command) + "\n")
        (args.work / "about.txt").write_text((args.about or "") + "\n")
        with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
            futures = {pool.submit(score, w, p, s, variants, args.work): (w, p, s) for w, p, s in cases}
            for done, future in enumerate(concurrent.futures.as_completed(futures), 1):
                world, profile, seed = futures[future]
                for record in future.result():
                    with records_file.open("a") as f:
                        f.write(json.dumps(record) + "\n")
                    rooms = record["map"]["rooms"]
                    print(f"[{done}/{len(cases)}] {world.stem} {profile} {seed} {record['variant']}: recall "
                          f"{fmt(rooms['recall'])} precision {fmt(rooms['precision'])} overlap "
                          f"{100 * rooms['worst_overlap']:.0f} % ATE {record['ate_m']:.3f} m; missed "
                          f"{', '.join(misses(record)) or 'none'}", flush=True)
    if args.table_only and args.about is not None:
        (args.work / "about.txt").write_text(args.about + "\n")
    records, command, about = load(args.work)
    sweeps = []
    for item in filter(None, args.join.split(",")):
        folder, _, rename = item.partition(":")
        name = rename.partition("on=")[2] if rename.startswith("on=") else None
        if rename and (not name or name == "on"):
            sys.exit(f"dev_set.py: --join {item!r}: expected DIR or DIR:on=NAME, NAME not 'on'")
        sweeps.append((pathlib.Path(folder), name))
    records, joined = join(records, sweeps)
    text = section(records, command, about, joined)
    print(text)
    if args.write:
        write_results(args.write, text)


if __name__ == "__main__":
    main()
