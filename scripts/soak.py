#!/usr/bin/env python3
"""The soak run of the reliability issue: a long generated sequence through many rooms, mapped
while the resident memory is sampled.

    scripts/soak.py [--frames 100000] [--work DIR] [--binary build/bin/roomslam] [--keep-sequence]

1. Writes a world: a straight corridor with square rooms off both sides, split every five room
   pairs by a cross wall with a doorway, a chair and a table in every room, and a path that enters
   every room once, drives a loop inside it and leaves, until the path takes --frames frames at
   10 Hz (about 200 rooms for 100,000 frames).
2. Simulates it at 160x120 and 10 Hz (`roomslam simulate`).
3. Runs `roomslam run` on it under a pseudo-terminal, so that its progress line says which frame
   it is at, and samples its resident memory (VmRSS) twice a second.
4. Reports, from the samples and the run's stats.csv: the memory against the frames processed
   and the rooms mapped by then (a least-squares slope, MB per room, after the first tenth), and
   the per-frame time (front end + back end) in each tenth of the sequence, the last against the
   second. The report goes to WORK/report.md and to standard output.
"""
import argparse
import json
import math
import os
import pty
import re
import select
import shutil
import subprocess
import sys
import time

SPEED, TURN_RATE, RATE = 0.4, 0.6, 10.0  # simulate's defaults, at 10 Hz


def path_seconds(path):
    seconds, heading = 0.0, None
    for (x0, y0), (x1, y1) in zip(path, path[1:]):
        angle = math.atan2(y1 - y0, x1 - x0)
        if heading is not None:
            seconds += abs(math.remainder(angle - heading, 2 * math.pi)) / TURN_RATE
        heading = angle
        seconds += math.hypot(x1 - x0, y1 - y0) / SPEED
    return seconds


def make_world(frames):
    """Rooms 4 m wide and 4 m deep on both sides of a 2 m corridor along x (y in [-1, 1])."""
    walls, objects, rooms, path = [], [], [], [(0.5, 0.0)]
    width, depth, door = 4.0, 4.0, 1.0
    pair = 0
    # The simulator's turns take a little less than this estimate: 6 % to spare.
    while path_seconds(path) * RATE < 1.06 * frames:
        x0 = pair * width
        for side in (1, -1):
            y_near, y_far = side * 1.0, side * (1.0 + depth)
            cx = x0 + width / 2
            # The corridor wall along this room, with its doorway in the middle.
            walls.append({"from": [x0, y_near], "to": [cx - door / 2, y_near]})
            walls.append({"from": [cx + door / 2, y_near], "to": [x0 + width, y_near]})
            walls.append({"from": [x0, y_far], "to": [x0 + width, y_far]})
            walls.append({"from": [x0, y_near], "to": [x0, y_far]})
            rooms.append({"name": f"room {len(rooms)}",
                          "polygon": [[x0, y_near], [x0 + width, y_near], [x0 + width, y_far], [x0, y_far]]})
            objects.append({"class": "chair", "position": [x0 + 0.5, side * (1.0 + depth - 0.5)],
                            "size": [0.5, 0.5, 0.9]})
            objects.append({"class": "dining table", "position": [x0 + width - 0.8, side * (1.0 + depth - 0.6)],
                            "size": [1.0, 0.7, 0.75]})
            # Into the room, a loop inside it, and back out to the corridor.
            inner = side * (1.0 + 1.2)
            far = side * (1.0 + depth - 1.4)
            path += [(cx, 0.0), (cx, inner), (x0 + 1.2, inner), (x0 + 1.2, far), (x0 + width - 1.2, far),
                     (x0 + width - 1.2, inner), (cx, inner), (cx, 0.0)]
        pair += 1
        if pair % 5 == 0:  # a cross wall with a doorway splits the corridor
            x = pair * width
            walls.append({"from": [x, -1.0], "to": [x, -door / 2]})
            walls.append({"from": [x, door / 2], "to": [x, 1.0]})
    x_end = pair * width
    walls.append({"from": [x_end, -1.0], "to": [x_end, 1.0]})
    walls.append({"from": [0.0, -1.0], "to": [0.0, 1.0]})
    path.append((x_end - 0.5, 0.0))
    clean = [path[0]]
    for p in path[1:]:
        if math.dist(p, clean[-1]) > 1e-6:
            clean.append(p)
    for w in walls:
        w["height"] = 2.5
    return {"format": "roomslam-world/1", "name": f"soak-{len(rooms)}-rooms", "walls": walls,
            "objects": objects, "rooms": rooms, "path": [list(p) for p in clean]}


def rss_mb(pid):
    try:
        with open(f"/proc/{pid}/status") as status:
            for line in status:
                if line.startswith("VmRSS:"):
                    return int(line.split()[1]) / 1024.0
    except OSError:
        return None
    return None


def run_sampled(command, log_path):
    """Runs `command` with its stderr on a pseudo-terminal; returns [(seconds, frame, rss_mb)]."""
    pid, master = pty.fork()
    if pid == 0:
        os.execv(command[0], command)
    samples, frame, start, last_sample = [], 0, time.time(), 0.0
    buffer = b""
    progress = re.compile(rb"run [^:]*: (\d+)/(\d+)")
    with open(log_path, "wb") as log:
        while True:
            ready, _, _ = select.select([master], [], [], 0.1)
            if ready:
                try:
                    chunk = os.read(master, 65536)
                except OSError:
                    chunk = b""
                if not chunk:
                    break
                log.write(chunk)
                buffer = (buffer + chunk)[-4096:]
                found = progress.findall(buffer)
                if found:
                    frame = int(found[-1][0])
            now = time.time() - start
            if now - last_sample >= 0.5:
                rss = rss_mb(pid)
                if rss is not None:
                    samples.append((now, frame, rss))
                last_sample = now
    _, status = os.waitpid(pid, 0)
    if os.waitstatus_to_exitcode(status) != 0:
        sys.exit(f"soak: the run failed, see {log_path}")
    return samples


def least_squares_slope(xs, ys):
    n = len(xs)
    mx, my = sum(xs) / n, sum(ys) / n
    sxx = sum((x - mx) ** 2 for x in xs)
    return sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sxx if sxx > 0 else 0.0


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--frames", type=int, default=100000)
    parser.add_argument("--work", default="build/soak")
    parser.add_argument("--binary", default="build/bin/roomslam")
    parser.add_argument("--keep-sequence", action="store_true",
                        help="keep WORK/seq (gigabytes) and map it again next time without simulating")
    args = parser.parse_args()
    binary = os.path.abspath(args.binary)
    os.makedirs(args.work, exist_ok=True)
    world = make_world(args.frames)
    world_path = os.path.join(args.work, "world.json")
    with open(world_path, "w") as f:
        json.dump(world, f)
    seq, out = os.path.join(args.work, "seq"), os.path.join(args.work, "out")
    t0 = time.time()
    if args.keep_sequence and os.path.exists(os.path.join(seq, "rgb.txt")):
        print(f"soak: {world['name']}: mapping the kept sequence again", flush=True)
    else:
        print(f"soak: {world['name']}, {len(world['path'])} waypoints; simulating", flush=True)
        subprocess.run([binary, "simulate", world_path, "-o", seq, "--width", "160", "--height", "120",
                        "--rate", str(RATE)], check=True, stdout=subprocess.DEVNULL)
    simulate_s = time.time() - t0
    print(f"soak: simulated in {simulate_s:.0f} s; mapping", flush=True)
    samples = run_sampled([binary, "run", seq, "-o", out], os.path.join(args.work, "run.log"))
    wall_s = samples[-1][0] if samples else 0.0

    # Rooms mapped by each frame, and the per-frame time, from stats.csv.
    rooms_by_frame, seen, times = [], set(), []
    with open(os.path.join(out, "stats.csv")) as stats:
        next(stats)
        for line in stats:
            frame, _, room, _, _, frontend, backend = line.strip().split(",")
            seen.add(int(room))
            rooms_by_frame.append(len(seen))
            times.append(float(frontend) + float(backend))
    frames = len(times)
    with open(os.path.join(out, "map.json")) as f:
        mapped = json.load(f)
    # While frames are processed: from the end of the first tenth to before the last frame (after
    # it come the final optimisation and the floor plan's rendering).
    warm = [s for s in samples if frames // 10 <= s[1] < frames]
    rooms_at = [rooms_by_frame[min(s[1], frames) - 1] for s in warm]
    per_room = least_squares_slope(rooms_at, [s[2] for s in warm]) if len(warm) > 2 else float("nan")
    per_kframe = least_squares_slope([s[1] / 1000 for s in warm], [s[2] for s in warm]) if len(warm) > 2 else float("nan")
    tenths = []
    for k in range(10):
        part = sorted(times[k * frames // 10:(k + 1) * frames // 10])
        tenths.append(part[len(part) // 2] if part else float("nan"))
    peak = max(s[2] for s in samples)
    lines = [
        f"# Soak: {frames} frames at 160x120, 10 Hz, {len(world['rooms'])} true rooms",
        "",
        f"Command: `scripts/soak.sh --frames {args.frames}` (simulated in {simulate_s:.0f} s, mapped in {wall_s:.0f} s,"
        f" {frames / wall_s if wall_s else 0:.0f} frames per second)",
        "",
        f"- rooms mapped: {len(mapped['rooms'])} ({len(seen)} room ids entered), objects: {len(mapped['objects'])}",
        f"- resident memory: {warm[0][2] if warm else float('nan'):.0f} MB at frame {warm[0][1] if warm else 0}"
        f" ({rooms_at[0] if rooms_at else 0} rooms), {warm[-1][2] if warm else float('nan'):.0f} MB at frame"
        f" {warm[-1][1] if warm else 0} ({rooms_at[-1] if rooms_at else 0} rooms), peak {peak:.0f} MB",
        f"- growth after the first tenth: {per_room:.2f} MB per mapped room (least squares over {len(warm)} samples),"
        f" {per_kframe:.3f} MB per 1000 frames",
        "- median time per frame (front end + back end, ms) in each tenth of the sequence: "
        + ", ".join(f"{t:.2f}" for t in tenths),
        f"- last tenth against the second: {tenths[-1] / tenths[1] if tenths[1] else float('nan'):.2f}",
    ]
    report = "\n".join(lines) + "\n"
    with open(os.path.join(args.work, "report.md"), "w") as f:
        f.write(report)
    with open(os.path.join(args.work, "samples.csv"), "w") as f:
        f.write("seconds,frame,rss_mb\n")
        for s in samples:
            f.write(f"{s[0]:.1f},{s[1]},{s[2]:.1f}\n")
    print(report, end="")
    if not args.keep_sequence:
        shutil.rmtree(seq, ignore_errors=True)  # gigabytes of images


if __name__ == "__main__":
    main()
