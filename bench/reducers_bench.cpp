// The reducers of Chapter 3 on intel (n = 155,648), one benchmark each, same input as the
// peers in bench/peers.
#include <benchmark/benchmark.h>

#include <cstdlib>

#include "samplemap/farthest_point_sampling.h"
#include "samplemap/grid_sampling.h"
#include "samplemap/incremental_clustering.h"
#include "samplemap/mrpt/log_reader.h"
#include "samplemap/projection.h"

namespace {

const samplemap::SampleSet& intel() {
    static const samplemap::SampleSet samples = [] {
        const char* dir = std::getenv("SAMPLEMAP_DATA_DIR");
        return samplemap::project(samplemap::mrpt_adapter::read_log(
            std::string(dir ? dir : "../shared/datasets") + "/carmen/intel-corrected.log.gz"));
    }();
    return samples;
}

void BM_gbs_5cm(benchmark::State& state) {
    samplemap::GridFrame frame;
    frame.resolution = 0.05;
    std::size_t k = 0;
    for (auto _ : state)
        k = samplemap::grid_sampling(intel().points, frame).size();
    state.counters["k"] = static_cast<double>(k);
}

void BM_fps_6970(benchmark::State& state) {
    samplemap::FarthestPointOptions options;
    options.size = 6970;
    options.first = 0;
    for (auto _ : state)
        benchmark::DoNotOptimize(samplemap::farthest_point_sampling(intel().points, options));
    state.counters["k"] = 6970;
}

void BM_ic_5cm(benchmark::State& state) {
    samplemap::IncrementalClusteringOptions options;
    options.max_radius = 0.05;
    options.first = 0;
    std::size_t k = 0;
    for (auto _ : state)
        k = samplemap::incremental_clustering(intel().points, options).seeds.size();
    state.counters["k"] = static_cast<double>(k);
}

}  // namespace

BENCHMARK(BM_gbs_5cm)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_fps_6970)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ic_5cm)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
