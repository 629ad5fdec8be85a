"""Times the Python peers on the same points as samplemap's benchmarks.

Usage: peers.py SAMPLES.f64 MODEL.f64 — prints one JSON object {name: {"s": median seconds,
...}}. Peers: Open3D voxel_down_sample / voxel_down_sample_and_trace at 5 cm, Open3D
farthest_point_down_sample and fpsample's bucket_fps_kdline_sampling (h=7) to k = 6970, and
50 k-means iterations from MODEL's means with faiss (every point used: the subsampling and
minimum-size checks are switched off) and scikit-learn's Lloyd.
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

    init = np.fromfile(sys.argv[2], dtype=np.float64).reshape(-1, 2)
    k = len(init)
    import faiss

    def faiss_kmeans():
        km = faiss.Kmeans(2, k, niter=50, max_points_per_centroid=len(xy),
                          min_points_per_centroid=1, seed=1)
        km.train(xy.astype(np.float32), init_centroids=init.astype(np.float32))
        return km
    seconds, km = median_seconds(faiss_kmeans, 3)
    distances, _ = km.index.search(xy.astype(np.float32), 1)
    out["faiss.Kmeans_50_iterations"] = {"s": seconds, "k": k, "sse": float(distances.sum())}

    from sklearn.cluster import KMeans

    def sklearn_kmeans():
        return KMeans(n_clusters=k, init=init, n_init=1, algorithm="lloyd", max_iter=50,
                      tol=0.0).fit(xy)
    seconds, skm = median_seconds(sklearn_kmeans, 1)
    out["sklearn.KMeans_lloyd_50_iterations"] = {"s": seconds, "k": k, "sse": float(skm.inertia_),
                                                 "iterations": int(skm.n_iter_)}
    print(json.dumps(out))


if __name__ == "__main__":
    main()
