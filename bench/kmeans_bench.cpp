// k-means on intel (n = 155,648) from a grid-sampling model of the thesis's size k = 6,970:
// 50 iterations, on one thread and on all. bench/peers runs faiss and scikit-learn from the
// same initial means.
#include <benchmark/benchmark.h>

#include "bench_data.h"
#include "samplemap/evaluation/squared_error.h"
#include "samplemap/learning/stage_options.h"
#include "samplemap/optimisers/kmeans.h"

namespace {

void BM_kmeans_6970_50_iterations(benchmark::State& state) {
    samplemap::LearningOptions learning;
    learning.threads = static_cast<int>(state.range(0));
    samplemap::KMeansOptions options = samplemap::kmeans_options(learning);
    options.iterations = 50;  // no key: the pipeline runs k-means until it converges
    samplemap::KMeansResult r;
    for (auto _ : state)
        r = samplemap::kmeans(samplemap::bench::intel_samples().points,
                              samplemap::bench::intel_grid_model(6970), options);
    state.counters["iterations"] = r.iterations;
    state.counters["k"] = static_cast<double>(r.means.size());
    state.counters["sse"] =
        samplemap::squared_error(samplemap::bench::intel_samples().points, r.means);
}

}  // namespace

BENCHMARK(BM_kmeans_6970_50_iterations)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
