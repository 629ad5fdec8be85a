#!/usr/bin/env python3
"""Where a trajectory's occupied area differs from a corrected log's (docs/slam-alignment.md).

Usage: slam_area_windows.py CORRECTED.log.gz RAW.clf.bz2 POSES.txt

POSES is the raw log's TUM trajectory (reduce --save-poses); the corrected log's scans are found
in the raw log by identical ranges, as score-poses finds them. Prints the trajectory's mean and
largest distance from the corrected positions after the best rigid fit (a fold or a shortened
corridor moves whole stretches: metres), and the occupied area (5 cm cells, 0 < range <= 10 m)
summed over windows of w consecutive kept scans with either set of poses: windows of one scan
agree by construction; a difference that is already there in windows of two scans is jitter
from one scan's pose to the next, not a wrong loop. Last, for each two consecutive kept scans,
the share of the second's end-points within 5 cm of an end-point of the first when the second is
placed at the corrected relative pose or at the trajectory's (higher: the two scans agree
better), its median and mean over the pairs.
"""
import bisect
import bz2
import gzip
import math
import statistics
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


def end_points(ranges, pose):
    """The scan's end-points (0 < range <= 10 m) in the world, the sensor at pose."""
    x, y, theta = pose
    c, s = math.cos(theta), math.sin(theta)
    points = []
    for a, d in zip(beam_angles(len(ranges)), ranges):
        if 0 < d <= MAX_RANGE:
            bx, by = d * math.cos(a), d * math.sin(a)
            points.append((x + c * bx - s * by, y + s * bx + c * by))
    return points


def cell_of(point):
    return math.floor(point[0] / CELL), math.floor(point[1] / CELL)


def cells(scans, poses):
    return {cell_of(p) for (ranges, _), pose in zip(scans, poses) for p in end_points(ranges, pose)}


def compose(a, b):
    c, s = math.cos(a[2]), math.sin(a[2])
    return a[0] + c * b[0] - s * b[1], a[1] + s * b[0] + c * b[1], a[2] + b[2]


def relative(a, b):
    """b in the frame of a."""
    c, s = math.cos(a[2]), math.sin(a[2])
    dx, dy = b[0] - a[0], b[1] - a[1]
    return c * dx + s * dy, -s * dx + c * dy, b[2] - a[2]


def share_near(points, reference):
    """The share of points within CELL of a point of reference."""
    by_cell = {}
    for p in reference:
        by_cell.setdefault(cell_of(p), []).append(p)
    near = 0
    for p in points:
        i, j = cell_of(p)
        near += any((p[0] - q[0]) ** 2 + (p[1] - q[1]) ** 2 <= CELL * CELL
                    for di in (-1, 0, 1) for dj in (-1, 0, 1) for q in by_cell.get((i + di, j + dj), ()))
    return near / len(points) if points else 0.0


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
    shares = {"corrected": [], "these": []}
    for k in range(len(match) - 1):
        first = end_points(corrected[k][0], reference[k])
        step = relative(trajectory[match[k]], trajectory[match[k + 1]])
        for name, pose in (("corrected", reference[k + 1]), ("these", compose(reference[k], step))):
            shares[name].append(share_near(end_points(corrected[k + 1][0], pose), first))
    for name, values in shares.items():
        print(f"consecutive scans, {name} relative poses: median {statistics.median(values):.3f}, "
              f"mean {statistics.fmean(values):.3f} of the second's end-points within {CELL} m "
              f"of the first's ({len(values)} pairs)")


if __name__ == "__main__":
    main()
