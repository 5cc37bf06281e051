#!/usr/bin/env python3
"""How much too small or too large an estimated trajectory is against the ground truth.

Fits the estimate onto the truth (TUM trajectories, poses paired by stamp to the millisecond) by a
rotation and translation, and again allowing one scale as well (Umeyama's similarity, in the
plane), and prints the scale and both RMS errors. A map whose rooms all come out smaller than they
are shows as a scale above 1 that takes much of the ATE away; an unbiased one as a scale near 1.
Then, with a run's stats.csv, the same scale within each visit to a room (truth over estimate
too): the lengths of the truth's displacements from the visit's first pose against the
estimate's.

Usage: scripts/trajectory_scale.py GROUNDTRUTH ESTIMATE [STATS_CSV]
"""

import math
import sys


def read_tum(path):
    poses = {}
    with open(path) as f:
        for number, line in enumerate(f, 1):
            if line.startswith("#") or not line.strip():
                continue
            fields = line.split()
            if len(fields) < 3:
                sys.exit(f"trajectory_scale.py: {path}:{number}: expected a stamp and a position")
            poses[round(float(fields[0]), 3)] = (float(fields[1]), float(fields[2]))
    return poses


def fit(estimate, truth):
    """The rotation angle, scale and centroids of the similarity taking `estimate` onto `truth`."""
    n = len(estimate)
    ex, ey = sum(p[0] for p in estimate) / n, sum(p[1] for p in estimate) / n
    tx, ty = sum(p[0] for p in truth) / n, sum(p[1] for p in truth) / n
    dot = cross = spread = 0.0
    for (ax, ay), (bx, by) in zip(estimate, truth):
        ax, ay, bx, by = ax - ex, ay - ey, bx - tx, by - ty
        dot += ax * bx + ay * by
        cross += ax * by - ay * bx
        spread += ax * ax + ay * ay
    angle = math.atan2(cross, dot)
    scale = (dot * math.cos(angle) + cross * math.sin(angle)) / spread
    return angle, scale, (ex, ey), (tx, ty)


def rmse(estimate, truth, angle, scale, e0, t0):
    c, s = math.cos(angle), math.sin(angle)
    total = 0.0
    for (ax, ay), (bx, by) in zip(estimate, truth):
        ax, ay = ax - e0[0], ay - e0[1]
        total += (scale * (c * ax - s * ay) + t0[0] - bx) ** 2 + (scale * (s * ax + c * ay) + t0[1] - by) ** 2
    return math.sqrt(total / len(estimate))


def visit_scales(stamps, estimate, truth, stats_path):
    room = {}
    with open(stats_path) as f:
        for line in f:
            if line.startswith("frame"):
                continue
            fields = line.split(",")
            room[round(float(fields[1]), 3)] = fields[2]
    visits = []
    for k, stamp in enumerate(stamps):
        if not visits or room.get(stamp) != visits[-1][0]:
            visits.append((room.get(stamp), []))
        visits[-1][1].append(k)
    for name, frames in visits:
        if len(frames) < 20:
            continue
        first = frames[0]
        along = squares = 0.0
        for k in frames:
            e = math.hypot(estimate[k][0] - estimate[first][0], estimate[k][1] - estimate[first][1])
            t = math.hypot(truth[k][0] - truth[first][0], truth[k][1] - truth[first][1])
            along += e * t
            squares += e * e
        if squares > 0.0:
            print(f"room {name}: {len(frames)} frames from {stamps[first]:.1f} s, scale within the visit "
                  f"{along / squares:.4f}")


def main():
    if len(sys.argv) not in (3, 4):
        sys.exit(__doc__.strip().splitlines()[-1])
    truth_poses, estimate_poses = read_tum(sys.argv[1]), read_tum(sys.argv[2])
    stamps = sorted(set(truth_poses) & set(estimate_poses))
    if len(stamps) < 3:
        sys.exit(f"trajectory_scale.py: {sys.argv[2]}: fewer than 3 poses share a stamp with {sys.argv[1]}")
    estimate = [estimate_poses[s] for s in stamps]
    truth = [truth_poses[s] for s in stamps]
    angle, scale, e0, t0 = fit(estimate, truth)
    print(f"paired poses {len(stamps)}")
    print(f"best-fit scale {scale:.4f} (truth over estimate)")
    print(f"rmse with that scale {rmse(estimate, truth, angle, scale, e0, t0):.3f} m")
    # Without the scale, the best rotation is the same angle (the scale does not change it).
    print(f"rmse rigid {rmse(estimate, truth, angle, 1.0, e0, t0):.3f} m")
    if len(sys.argv) == 4:
        visit_scales(stamps, estimate, truth, sys.argv[3])


if __name__ == "__main__":
    main()
