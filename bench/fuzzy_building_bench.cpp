// Fuzzy k-means on one large building under the global rule, next to k-means in the same run:
// freiburg-079 (n = 1,654,968, one part) from its 5 cm grid-sampling model (k ≈ 50,000),
// k-means, then fuzzy k-means from k-means' snapped map (the pipeline's order), by plain EM, by
// SQUAREM, by quasi-Newton EM and by SQUAREM with a step length per tile of means
// (FuzzyKMeansOptions::acceleration).
// Printed per run: iterations, CPU seconds of the process (all threads) in all and per
// iteration, the log-likelihood of the means and of the snapped map, the samples evaluated per
// iteration as a fraction of n, and the fuzzy runs' CPU time over k-means'.
//
//   fuzzy_building_bench [LOG [RUNS [ITERATIONS]]]
//
// LOG default freiburg-079; RUNS a subset of plain,squarem,qn,local (default plain,qn);
// ITERATIONS caps the fuzzy runs (default: the pipeline's cap), to time iterations without
// running to the end.
//
// The log is read from $SAMPLEMAP_DATA_DIR/carmen (default ../shared/datasets, as bench/run).
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>
#include <utility>
#include <vector>

#include "bench_data.h"
#include "samplemap/evaluation/likelihood.h"
#include "samplemap/optimisers/fuzzy_kmeans.h"
#include "samplemap/optimisers/optimise.h"

namespace {

double cpu_seconds() {
    return static_cast<double>(std::clock()) / CLOCKS_PER_SEC;
}

}  // namespace

int main(int argc, char** argv) {
    using namespace samplemap;
    const std::string name = argc > 1 ? argv[1] : "freiburg-079";
    const std::string runs = argc > 2 ? argv[2] : "plain,qn";
    const int cap = argc > 3 ? std::atoi(argv[3]) : 0;
    const ScanLog log = mrpt_adapter::read_log(bench::carmen_log_path(name));
    const LearningOptions learning;  // gbs at 5 cm, σ 0.05 m, ε 1 cm, the global rule
    const SampleSet samples = project(log, projection_options(learning));
    const std::vector<Eigen::Vector2d>& data = samples.points;
    const Model start = reduce(log, samples, reduce_options(learning, samples.points)).model;
    std::printf("%s: n = %zu, gbs 5 cm: k = %zu\n", name.c_str(), data.size(), start.size());

    const OptimiseOptions options = optimise_options(learning);
    OptimiseReport kmeans_report;
    double t = cpu_seconds();
    const Model kmeans_map = optimise(data, start, Optimiser::KMeans, options, kmeans_report);
    const double kmeans_cpu = cpu_seconds() - t;
    std::printf("kmeans: %llu iterations, %.1f s CPU, map LL %.1f -> %.1f\n",
                static_cast<unsigned long long>(kmeans_report.iterations), kmeans_cpu,
                kmeans_report.log_likelihood_before, kmeans_report.log_likelihood_after);

    const std::pair<const char*, FuzzyAcceleration> methods[] = {
        {"plain", FuzzyAcceleration::None},
        {"squarem", FuzzyAcceleration::Squarem},
        {"qn", FuzzyAcceleration::QuasiNewton},
        {"local", FuzzyAcceleration::LocalSquarem}};
    for (const auto& method : methods) {
        const char* const run = method.first;
        if (runs.find(run) == std::string::npos) continue;
        FuzzyKMeansOptions fuzzy = options.fuzzy;
        fuzzy.acceleration = method.second;
        if (cap > 0) fuzzy.iterations = cap;
        t = cpu_seconds();
        // One line per iteration on stderr, to follow a long run and chart LL against CPU.
        fuzzy.progress = [&](int iteration, double ll, double max_shift) {
            std::fprintf(stderr, "%s %d %.1f %.3f %.6f\n", run, iteration, cpu_seconds() - t, ll,
                         max_shift);
        };
        const FuzzyKMeansResult r = fuzzy_kmeans(data, model_points(data, kmeans_map), fuzzy);
        const double cpu = cpu_seconds() - t;
        const Model snapped = snap_to_distinct_samples(data, r.means);
        const double map_ll =
            log_likelihood(data, model_points(data, snapped), options.likelihood).value;
        std::printf(
            "fuzzy %s (global): %d iterations%s, %.1f s CPU (%.1fx kmeans, %.2f s per iteration), "
            "means LL %.1f, map LL %.1f, %.3f of the samples evaluated per iteration\n",
            run, r.iterations, r.converged ? "" : " (not converged)", cpu, cpu / kmeans_cpu,
            cpu / std::max(r.iterations, 1), r.log_likelihood.back(), map_ll,
            static_cast<double>(r.sample_evaluations) /
                (static_cast<double>(data.size()) * (r.iterations + 1)));
    }
    return 0;
}
