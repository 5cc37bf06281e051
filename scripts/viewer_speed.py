#!/usr/bin/env python3
"""The viewer's redraw rate against the floor of its renderer (issue 13, README "Measured").

    scripts/viewer_speed.py [--work DIR] [--points 250000] [--width 1280 --height 800] [--seconds 15] [--rounds 3]
                            [--hide-panes]

1. Writes the soak's corridor world (scripts/soak.py) with enough rooms that the accumulated
   cloud holds --points points, simulates it at 160x120 and 10 Hz and maps it with --history.
2. Replays the run in the viewer under Xvfb (`roomslam view OUT`), opened at the frame where the
   accumulated cloud first holds --points points, in the top-down view (the whole map in the
   frame), playing at x4 for --seconds seconds, and reads its report: renders per second while
   playing, points in view, time per redraw.
3. Runs tests/benchmarks/vtk_points_floor (plain VTK: the same number of coloured points in a
   window of the same size, seen from above, all in the frame) for as long, right after; steps 2
   and 3 take turns --rounds times, and the medians are printed with their ratio.
"""
import argparse
import json
import os
import re
import shutil
import statistics
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import soak  # noqa: E402


def run(command, **kwargs):
    return subprocess.run(command, check=True, capture_output=True, text=True, **kwargs).stdout


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--work", default="build/viewer-speed")
    parser.add_argument("--binary", default="build/bin/roomslam")
    parser.add_argument("--floor", default="build/bin/vtk_points_floor")
    parser.add_argument("--points", type=int, default=250000)
    parser.add_argument("--frames", type=int, default=12000, help="frames of the generated sequence")
    parser.add_argument("--width", type=int, default=1280)
    parser.add_argument("--height", type=int, default=800)
    parser.add_argument("--seconds", type=float, default=15.0)
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--hide-panes", action="store_true", help="press p first: the 3D view alone")
    args = parser.parse_args()
    os.makedirs(args.work, exist_ok=True)
    seq, out = os.path.join(args.work, "seq"), os.path.join(args.work, "out")
    world = soak.make_world(args.frames)
    world_path = os.path.join(args.work, "world.json")
    with open(world_path, "w") as f:
        json.dump(world, f)
    if not os.path.exists(os.path.join(out, "history.jsonl")):
        shutil.rmtree(seq, ignore_errors=True)
        print(f"viewer speed: {world['name']}: simulating and mapping", flush=True)
        run([args.binary, "simulate", world_path, "-o", seq, "--width", "160", "--height", "120", "--rate", "10"])
        run([args.binary, "run", seq, "-o", out, "--history"])
    frames = sum(1 for line in open(os.path.join(out, "trajectory.txt")) if not line.startswith("#"))
    screen = f"-screen 0 {args.width}x{args.height + 200}x24"
    # Where the accumulated cloud reaches --points: the viewer accumulates every 5th frame; a
    # first pass opens at the last frame and reports the points in view there.
    probe = run(["xvfb-run", "-a", "-s", screen, args.binary, "view", out, "--start", str(frames - 1),
                 "--width", str(args.width), "--height", str(args.height), "--keys", "q"])
    total = int(re.search(r"up to (\d+) points", probe).group(1))
    start = int(frames * min(1.0, args.points / max(total, 1)))
    start = min(start, frames - int(args.seconds * 10 * 4) - 10)
    print(f"viewer speed: {frames} frames, {total} points in view at the end; playing from frame {start}", flush=True)
    keys = f"t,space,plus,plus,wait:{args.seconds},q"  # top-down, every point in the frame; playing at x4
    if args.hide_panes:
        keys = "p," + keys
    # Viewer and floor in turns, --rounds times: the medians are compared, so that load from
    # elsewhere on the machine falls on both.
    viewer_rates, floor_rates, points = [], [], 0
    for _ in range(args.rounds):
        viewer = run(["xvfb-run", "-a", "-s", screen, args.binary, "view", out, "--start", str(start), "--width",
                      str(args.width), "--height", str(args.height), "--keys", keys])
        line = [l for l in viewer.splitlines() if l.startswith("viewer:")][-1]
        print(line, flush=True)
        viewer_rates.append(float(re.search(r"\(([\d.]+) per second\)", line).group(1)))
        points = int(re.search(r"up to (\d+) points", line).group(1))
        floor = run(["xvfb-run", "-a", "-s", screen, args.floor, str(points), str(args.width), str(args.height),
                     str(args.seconds)]).strip()
        print(floor, flush=True)
        floor_rates.append(float(re.search(r": ([\d.]+) per second", floor).group(1)))
    rate, floor_rate = statistics.median(viewer_rates), statistics.median(floor_rates)
    print(f"viewer speed: median of {args.rounds}: the viewer redraws at {rate:.1f} per second, the floor at "
          f"{floor_rate:.1f}: the floor is {floor_rate / rate:.2f} times the viewer's rate ({points} points, "
          f"{args.width} x {args.height}, panes {'hidden' if args.hide_panes else 'shown'})")

if __name__ == "__main__":
    main()
