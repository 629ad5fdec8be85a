// Fast vs exact log-likelihood (Eq. 2.7) on the intel log: n = 155,648 samples under a
// 6,970-sample model at σ = 0.05 m, the size of the thesis's intel experiments.
//
// The model is a random subset of the samples, drawn with a partial Fisher-Yates shuffle from
// std::mt19937 (seed 1). The engine's output is fixed by the standard and the draw uses a plain
// modulo instead of std::uniform_int_distribution (whose algorithm each library chooses), so
// the model is the same on every platform.
//
// The exact evaluation sums all n·k ≈ 1.1e9 terms and runs once; after the runs, the ratio
// of the two times and the fast evaluation's error are printed.
//
// The log is read from $SAMPLEMAP_DATA_DIR/carmen (default ../shared/datasets, as bench/run).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <map>
#include <numeric>
#include <random>
#include <string>
#include <vector>

#include "bench_data.h"
#include "samplemap/evaluation/likelihood.h"
#include "samplemap/learning/stage_options.h"

namespace {

constexpr std::size_t kModelSize = 6970;

/// The pipeline's σ, on one thread.
samplemap::LikelihoodOptions likelihood() {
    samplemap::LearningOptions learning;
    learning.threads = 1;
    return samplemap::likelihood_options(learning);
}

struct Problem {
    std::vector<Eigen::Vector2d> data;
    std::vector<Eigen::Vector2d> model;
};

const Problem& problem() {
    static const Problem p = [] {
        Problem q;
        q.data = samplemap::bench::intel_samples().points;
        std::vector<std::uint32_t> order(q.data.size());
        std::iota(order.begin(), order.end(), 0u);
        std::mt19937 rng(1);
        for (std::size_t i = 0; i < kModelSize; ++i) {
            std::swap(order[i], order[i + rng() % (order.size() - i)]);
            q.model.push_back(q.data[order[i]]);
        }
        return q;
    }();
    return p;
}

// Filled by the benchmarks, reported by main().
double fast_value = 0.0, fast_bound = 0.0, exact_value = 0.0;

void BM_LogLikelihoodFast(benchmark::State& state) {
    const Problem& p = problem();
    const samplemap::LikelihoodOptions options = likelihood();
    samplemap::LogLikelihood ll;
    for (auto _ : state) {
        ll = samplemap::log_likelihood(p.data, p.model, options);
        benchmark::DoNotOptimize(ll);
    }
    fast_value = ll.value;
    fast_bound = ll.error_bound;
    state.counters["n"] = static_cast<double>(p.data.size());
    state.counters["k"] = static_cast<double>(p.model.size());
    state.counters["cutoff"] = ll.cutoff;
}
BENCHMARK(BM_LogLikelihoodFast)
    ->Unit(benchmark::kMillisecond)
    ->ComputeStatistics("min", [](const std::vector<double>& v) {
        return *std::min_element(v.begin(), v.end());
    });

void BM_LogLikelihoodExact(benchmark::State& state) {
    const Problem& p = problem();
    const double sigma = likelihood().sigma;
    double value = 0.0;
    for (auto _ : state) {
        value = samplemap::log_likelihood_exact(p.data, p.model, sigma);
        benchmark::DoNotOptimize(value);
    }
    exact_value = value;
}
BENCHMARK(BM_LogLikelihoodExact)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(1);

/// The console output, plus the fastest real time per iteration (seconds) of each benchmark,
/// over its repetitions (or their "min" statistic when only aggregates are reported): on a
/// shared machine the minimum is the least disturbed.
class TimingReporter : public benchmark::ConsoleReporter {
  public:
    std::map<std::string, double> seconds;

    void ReportRuns(const std::vector<Run>& runs) override {
        ConsoleReporter::ReportRuns(runs);
        for (const Run& run : runs) {
            if (run.run_type == Run::RT_Aggregate && run.aggregate_name != "min") continue;
            const double t =
                run.GetAdjustedRealTime() / benchmark::GetTimeUnitMultiplier(run.time_unit);
            const auto [it, inserted] = seconds.emplace(run.run_name.function_name, t);
            if (!inserted) it->second = std::min(it->second, t);
        }
    }
};

}  // namespace

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    TimingReporter reporter;
    benchmark::RunSpecifiedBenchmarks(&reporter);
    benchmark::Shutdown();

    const auto fast = reporter.seconds.find("BM_LogLikelihoodFast");
    const auto exact = reporter.seconds.find("BM_LogLikelihoodExact");
    if (fast != reporter.seconds.end() && exact != reporter.seconds.end()) {
        std::printf("fast %.1f ms, exact %.0f ms: exact / fast = %.0f\n", 1e3 * fast->second,
                    1e3 * exact->second, exact->second / fast->second);
        std::printf("LL fast %.12g, exact %.12g, |difference| %.3g (bound %.3g), relative %.3g\n",
                    fast_value, exact_value, std::abs(fast_value - exact_value), fast_bound,
                    std::abs(fast_value - exact_value) / std::abs(exact_value));
    }
    return 0;
}
