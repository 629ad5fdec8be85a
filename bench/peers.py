"""Times the Python peers on the same points as samplemap's benchmarks.

Usage: peers.py SAMPLES.f64 — prints one JSON object {name: seconds (median), ...}.
Peers: Open3D voxel_down_sample / voxel_down_sample_and_trace at 5 cm, Open3D
farthest_point_down_sample and fpsample's bucket_fps_kdline_sampling (h=7) to k = 6970.
"""
import json
import statistics
import sys
import time

import numpy as np


def median_seconds(run, repeats):
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        result = run()
        times.append(time.perf_counter() - start)
    return statistics.median(times), result


def main():
    xy = np.fromfile(sys.argv[1], dtype=np.float64).reshape(-1, 2)
    xyz = np.column_stack([xy, np.zeros(len(xy))])
    out = {"n": len(xy)}

    import open3d as o3d

    cloud = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(xyz))
    lo, hi = cloud.get_min_bound(), cloud.get_max_bound()
    seconds, down = median_seconds(lambda: cloud.voxel_down_sample(0.05), 20)
    out["open3d.voxel_down_sample_5cm"] = {"s": seconds, "k": len(down.points)}
    seconds, traced = median_seconds(
        lambda: cloud.voxel_down_sample_and_trace(0.05, lo, hi, False), 10)
    out["open3d.voxel_down_sample_and_trace_5cm"] = {"s": seconds, "k": len(traced[0].points)}
    seconds, fps = median_seconds(lambda: cloud.farthest_point_down_sample(6970), 1)
    out["open3d.farthest_point_down_sample_6970"] = {"s": seconds, "k": len(fps.points)}

    import fpsample

    points32 = xyz.astype(np.float32)
    seconds, idx = median_seconds(
        lambda: fpsample.bucket_fps_kdline_sampling(points32, 6970, h=7), 10)
    out["fpsample.bucket_fps_kdline_sampling_h7_6970"] = {"s": seconds, "k": len(idx)}
    print(json.dumps(out))


if __name__ == "__main__":
    main()
