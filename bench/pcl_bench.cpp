// PCL's grid down-samplers on the same points as samplemap's benchmarks (bench/peers).
// Usage: pcl_bench SAMPLES.f64 — prints a JSON object {name: {"s": median seconds, "k": size}}.
#include <pcl/filters/uniform_sampling.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <vector>

namespace {

template <class F>
std::pair<double, std::size_t> median_seconds(F&& run, int repeats) {
    std::vector<double> times;
    std::size_t size = 0;
    for (int r = 0; r < repeats; ++r) {
        const auto start = std::chrono::steady_clock::now();
        size = run();
        times.push_back(
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    }
    std::sort(times.begin(), times.end());
    return {times[times.size() / 2], size};
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 2) return 2;
    std::ifstream in(argv[1], std::ios::binary | std::ios::ate);
    pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
    const std::size_t bytes = static_cast<std::size_t>(in.tellg());
    in.seekg(0);
    std::vector<double> values(bytes / sizeof(double));
    in.read(reinterpret_cast<char*>(values.data()), static_cast<std::streamsize>(bytes));
    for (std::size_t i = 0; i + 1 < values.size(); i += 2)
        cloud->push_back(
            pcl::PointXYZ(static_cast<float>(values[i]), static_cast<float>(values[i + 1]), 0.f));

    const auto voxel = median_seconds(
        [&] {
            pcl::VoxelGrid<pcl::PointXYZ> filter;
            filter.setInputCloud(cloud);
            filter.setLeafSize(0.05f, 0.05f, 0.05f);
            pcl::PointCloud<pcl::PointXYZ> out;
            filter.filter(out);
            return out.size();
        },
        20);
    const auto uniform = median_seconds(
        [&] {
            pcl::UniformSampling<pcl::PointXYZ> filter;
            filter.setInputCloud(cloud);
            filter.setRadiusSearch(0.05);
            pcl::PointCloud<pcl::PointXYZ> out;
            filter.filter(out);
            return out.size();
        },
        20);
    std::printf(
        "{\"pcl.VoxelGrid_5cm\": {\"s\": %.9f, \"k\": %zu}, "
        "\"pcl.UniformSampling_5cm\": {\"s\": %.9f, \"k\": %zu}}\n",
        voxel.first, voxel.second, uniform.first, uniform.second);
    return 0;
}
