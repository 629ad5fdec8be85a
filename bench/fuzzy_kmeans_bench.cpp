// Fuzzy k-means (Alg. 4.2) on intel (n = 155,648, σ = 0.05 m) from the grid-sampling models of
// the thesis's smallest and largest reference sizes, k = 6,970 and k = 60,651 (Sec. 5.3: 18
// and 12 iterations, 7.5 and 80 minutes on a 2.8 GHz PC), until no mean moves by ε: the default
// 1 cm, and 1 mm; fuzzy_iterations (1000) ends the runs that take longer. On one thread and two.
// Reported: iterations, milliseconds per iteration, and the log-likelihood of the initial model,
// of the means, and of the means snapped back to distinct samples (the final map).
//
// The log is read from $SAMPLEMAP_DATA_DIR/carmen (default ../shared/datasets, as bench/run).
#include <benchmark/benchmark.h>

#include <chrono>
#include <vector>

#include "bench_data.h"
#include "optimisers/snapping.h"
#include "samplemap/evaluation/likelihood.h"
#include "samplemap/learning/stage_options.h"
#include "samplemap/optimisers/fuzzy_kmeans.h"

namespace {

// Arguments: k, threads, ε in micrometres.
void BM_fuzzy_kmeans(benchmark::State& state) {
    const std::vector<Eigen::Vector2d>& data = samplemap::bench::intel_samples().points;
    const std::vector<Eigen::Vector2d>& initial =
        samplemap::bench::intel_grid_model(static_cast<std::size_t>(state.range(0)));
    samplemap::LearningOptions learning;
    learning.threads = static_cast<int>(state.range(1));
    learning.epsilon = 1e-6 * static_cast<double>(state.range(2));
    const samplemap::FuzzyKMeansOptions options = samplemap::fuzzy_kmeans_options(learning);
    samplemap::FuzzyKMeansResult r;
    double seconds = 0.0;
    for (auto _ : state) {
        const auto start = std::chrono::steady_clock::now();
        r = samplemap::fuzzy_kmeans(data, initial, options);
        seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }
    const std::vector<Eigen::Vector2d> snapped =
        samplemap::model_points(data, samplemap::snap_to_distinct_samples(data, r.means));
    state.counters["size"] = static_cast<double>(initial.size());
    state.counters["iterations"] = r.iterations;
    state.counters["converged"] = r.converged;
    state.counters["ms_per_iteration"] = 1e3 * seconds / (r.iterations + 1);  // + the last E-step
    state.counters["LL_initial"] = r.log_likelihood.front();
    state.counters["LL_means"] = r.log_likelihood.back();
    state.counters["LL_snapped"] =
        samplemap::log_likelihood(data, snapped, samplemap::likelihood_options(learning)).value;
}

}  // namespace

BENCHMARK(BM_fuzzy_kmeans)
    ->ArgNames({"k", "threads", "epsilon_um"})
    ->Args({6970, 1, 10000})  // the default ε, 1 cm
    ->Args({6970, 2, 10000})
    ->Args({6970, 2, 1000})  // 1 mm: 99 % of the gain of full convergence, ~9x the iterations
    ->Args({60651, 1, 10000})
    ->Args({60651, 2, 10000})
    ->Iterations(1)
    ->Unit(benchmark::kSecond);
BENCHMARK_MAIN();
