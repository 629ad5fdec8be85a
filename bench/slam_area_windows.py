#!/usr/bin/env python3
"""Where a trajectory's occupied area differs from a corrected log's (docs/slam-alignment.md).

Usage: slam_area_windows.py CORRECTED.log.gz RAW.clf.bz2 POSES.txt

POSES is the raw log's TUM trajectory (reduce --save-poses); the corrected log's scans are found
in the raw log by identical ranges, as score-poses finds them. Prints the trajectory's mean and
largest distance from the corrected positions after the best rigid fit (a fold or a shortened
corridor moves whole stretches: metres), and the occupied area (5 cm cells, 0 < range <= 10 m)
summed over windows of w consecutive kept scans with either set of poses: windows of one scan
agree by construction; a difference that is already there in windows of two scans is jitter
from one scan's pose to the next, not a wrong loop.
"""
import bisect
import bz2
import gzip
import math
import sys

CELL = 0.05
MAX_RANGE = 10.0


def laser_lines(stream):
    """(ranges, pose) of each FLASER line: the pose is the laser's, as samplemap reads it."""
    for line in stream:
        if line.startswith("FLASER "):
            fields = line.split()
            n = int(fields[1])
            ranges = tuple(float(v) for v in fields[2 : 2 + n])
            yield ranges, tuple(float(v) for v in fields[2 + n : 5 + n])


def tum_poses(path):
    poses = []
    for line in open(path):
        if line.strip() and not line.startswith("#"):
            v = [float(x) for x in line.split()]
            poses.append((v[1], v[2], 2 * math.atan2(v[6], v[7])))
    return poses


def beam_angles(n):
    """samplemap's carmen_laser_angles for 180 degrees."""
    step = math.pi / (n if n % 2 == 0 else max(n - 1, 1))
    return [-math.pi / 2 + step * i for i in range(n)]


def cells(scans, poses):
    occupied = set()
    for (ranges, _), (x, y, theta) in zip(scans, poses):
        c, s = math.cos(theta), math.sin(theta)
        for a, d in zip(beam_angles(len(ranges)), ranges):
            if 0 < d <= MAX_RANGE:
                bx, by = d * math.cos(a), d * math.sin(a)
                occupied.add((math.floor((x + c * bx - s * by) / CELL),
                              math.floor((y + s * bx + c * by) / CELL)))
    return occupied


def rigid_fit(source, target):
    """source's positions turned and shifted onto target's (least squares)."""
    n = len(source)
    sx, sy = sum(p[0] for p in source) / n, sum(p[1] for p in source) / n
    tx, ty = sum(p[0] for p in target) / n, sum(p[1] for p in target) / n
    dot = sum((p[0] - sx) * (q[0] - tx) + (p[1] - sy) * (q[1] - ty) for p, q in zip(source, target))
    cross = sum((p[0] - sx) * (q[1] - ty) - (p[1] - sy) * (q[0] - tx) for p, q in zip(source, target))
    turn = math.atan2(cross, dot)
    c, s = math.cos(turn), math.sin(turn)
    return [(tx + c * (p[0] - sx) - s * (p[1] - sy), ty + s * (p[0] - sx) + c * (p[1] - sy), p[2] + turn)
            for p in source]


def main():
    corrected_path, raw_path, poses_path = sys.argv[1:4]
    corrected = list(laser_lines(gzip.open(corrected_path, "rt")))
    raw = list(laser_lines(bz2.open(raw_path, "rt")))
    trajectory = tum_poses(poses_path)
    if len(trajectory) != len(raw):
        sys.exit(f"{poses_path}: {len(trajectory)} poses for {len(raw)} scans")
    by_ranges = {}
    for k, (ranges, _) in enumerate(raw):
        by_ranges.setdefault(ranges, []).append(k)
    match = []
    for ranges, _ in corrected:
        candidates = by_ranges[ranges]
        match.append(candidates[bisect.bisect_left(candidates, match[-1] + 1 if match else 0)])
    reference = [pose for _, pose in corrected]
    fitted = rigid_fit([trajectory[k] for k in match], reference)
    distance = [math.hypot(p[0] - q[0], p[1] - q[1]) for p, q in zip(fitted, reference)]
    print(f"{len(match)} kept scans; after a rigid fit, {sum(distance) / len(distance):.3f} m "
          f"from the corrected positions on average, {max(distance):.3f} m at most")
    for window in (1, 2, 5, 20, len(match)):
        with_corrected = with_poses = 0
        for k in range(0, len(match) - window + 1, window):
            with_corrected += len(cells(corrected[k : k + window], reference[k : k + window]))
            with_poses += len(cells(corrected[k : k + window], fitted[k : k + window]))
        print(f"windows of {window:4d} scans: {with_poses * CELL * CELL:8.1f} m^2 with these poses, "
              f"{with_corrected * CELL * CELL:8.1f} m^2 with the corrected "
              f"({100 * (with_poses / with_corrected - 1):+.1f} %)")


if __name__ == "__main__":
    main()
