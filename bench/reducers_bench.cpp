// The reducers of Chapter 3 on intel (n = 155,648), one benchmark each, same input as the
// peers in bench/peers, each as learn() runs it: through reduce(), with the pipeline's default
// options (ic and fps start from the sample the seed draws).
#include <benchmark/benchmark.h>

#include <malloc.h>
#include <octomap/OcTree.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <string>
#include <utility>
#include <vector>

#include "bench_data.h"
#include "reducers/farthest_point_sampling.h"
#include "reducers/grid_sampling.h"
#include "reducers/incremental_clustering.h"
#include "reducers/occupancy_grid_sampling.h"
#include "samplemap/geometry/projection.h"
#include "samplemap/learning/stage_options.h"
#include "samplemap/mrpt/log_reader.h"
#include "samplemap/reducers/reduce.h"

// Heap accounting for the memory comparison: every operator new in the process (OctoMap's
// nodes included) goes through here, so a benchmark can report the peak it added.
std::atomic<std::size_t> heap_now{0}, heap_peak{0};

void* operator new(std::size_t size) {
    void* p = std::malloc(size);
    if (!p) throw std::bad_alloc();
    const std::size_t now = heap_now += malloc_usable_size(p);
    for (std::size_t peak = heap_peak; now > peak && !heap_peak.compare_exchange_weak(peak, now);) {
    }
    return p;
}
void operator delete(void* p) noexcept {
    if (!p) return;
    heap_now -= malloc_usable_size(p);
    std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
    operator delete(p);
}

namespace {

// Peak heap, MB, that `run` adds above what was allocated when it started.
template <class F>
double peak_heap_mb(F&& run) {
    const std::size_t base = heap_now;
    heap_peak = base;
    run();
    return static_cast<double>(heap_peak - base) / 1e6;
}

using samplemap::bench::intel_log;

const samplemap::SampleSet& intel() {
    return samplemap::bench::intel_samples();
}

/// `reducer` with the default options but for the given keys, e.g. {{"size", "6970"}}.
samplemap::ReduceOptions reducer_options(
    const char* reducer, const std::vector<std::pair<std::string, std::string>>& keys = {}) {
    samplemap::LearningOptions learning;
    samplemap::set_learning_option(learning, "reducer", reducer);
    samplemap::set_learning_options(learning, keys);
    samplemap::validate(learning);
    return samplemap::reduce_options(learning, intel().points);
}

/// Times reduce() with `options` and reports the map's size.
void run_reducer(benchmark::State& state, const samplemap::ReduceOptions& options) {
    std::size_t k = 0;
    for (auto _ : state)
        k = samplemap::reduce(intel_log(), intel(), options).model.size();
    state.counters["k"] = static_cast<double>(k);
}

void BM_gbs_5cm(benchmark::State& state) {
    run_reducer(state, reducer_options("gbs", {{"resolution", "0.05"}}));
}

void BM_fps_6970(benchmark::State& state) {
    run_reducer(state, reducer_options("fps", {{"size", "6970"}}));
}

void BM_ic_5cm(benchmark::State& state) {
    run_reducer(state, reducer_options("ic", {{"radius", "0.05"}}));
}

void BM_ogs_5cm(benchmark::State& state) {
    const samplemap::ReduceOptions options = reducer_options("ogs", {{"resolution", "0.05"}});
    run_reducer(state, options);
    state.counters["peak_heap_MB"] =
        peak_heap_mb([&] { samplemap::reduce(intel_log(), intel(), options); });
}

// The same beams into OctoMap at the same resolution, as a 2-D slice at z = 0: end-points
// within 10 m are hits, longer and no-return beams clear their first 10 m (maxrange).
void BM_octomap_insertPointCloud_5cm(benchmark::State& state) {
    std::vector<std::pair<octomap::point3d, octomap::Pointcloud>> scans;
    for (const samplemap::Scan& scan : intel_log().scans) {
        const samplemap::Pose2 s = scan.sensor_in_world();
        octomap::Pointcloud cloud;
        for (std::size_t b = 0; b < scan.ranges.size(); ++b) {
            const double d = samplemap::is_no_return(scan.ranges[b]) ? 1000.0 : scan.ranges[b];
            if (!(d > 0)) continue;
            const Eigen::Vector2d e = samplemap::beam_end(s, scan.angles[b], d);
            cloud.push_back(static_cast<float>(e.x()), static_cast<float>(e.y()), 0.0f);
        }
        scans.push_back({octomap::point3d(static_cast<float>(s.x), static_cast<float>(s.y), 0.0f),
                         std::move(cloud)});
    }
    std::size_t bytes = 0;
    const auto insert_all = [&] {
        octomap::OcTree tree(0.05);
        for (const auto& [origin, cloud] : scans)
            tree.insertPointCloud(cloud, origin, 10.0);
        bytes = tree.memoryUsage();
    };
    for (auto _ : state)
        insert_all();
    state.counters["memoryUsage_MB"] = static_cast<double>(bytes) / 1e6;
    state.counters["peak_heap_MB"] = peak_heap_mb(insert_all);
}

}  // namespace

BENCHMARK(BM_gbs_5cm)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_fps_6970)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ic_5cm)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ogs_5cm)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_octomap_insertPointCloud_5cm)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
