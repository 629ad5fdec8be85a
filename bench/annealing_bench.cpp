// Simulated annealing (Alg. 4.3) in the setting of the thesis's Sec. 5.4: Sieg Hall (seattle,
// n = 83,892), k = 4,500 from farthest-point sampling (seed 0), σ = 0.05 m, and the schedule of
// Sec. 5.4 (α = 0.95, m = k, t_f = 0.05, t0 from the mean worse trial move, p0 = e^-1) run to
// its end, from the fps model and from its k-means and fuzzy k-means results (Fig. 5.12).
//
// For each start: the thesis's uniform proposal with its own schedule, then the local proposal
// with the same iteration budget (its own t0, m stretched so that its schedule spans the
// budget). Printed per run: iterations, seconds, µs per iteration, t0, acceptance rate, LL of
// the start and of the best model, and how far the tracked LL is from a fresh evaluation.
//
// Measured here (one thread, two shared cores): 14-17 µs per iteration, so the ~520,000
// iterations of each schedule (t0 ≈ 15-19 nats) take 7-9 s; the thesis's 382,500, at 2 s each,
// would have taken 9 days. All three starts end near LL = -273,900; the local proposal, in as
// many iterations, ends ~9,300 lower.
//
// A plain program rather than Google Benchmark: one run of the schedule takes seconds, and its
// numbers (LL, acceptance) matter as much as its time. Single-threaded, like the search.
// The log is read from $SAMPLEMAP_DATA_DIR/carmen (default ../shared/datasets, as bench/run).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>

#include "bench_data.h"
#include "samplemap/evaluation/likelihood.h"
#include "samplemap/optimisers/optimise.h"
#include "samplemap/optimisers/simulated_annealing.h"

namespace {

constexpr std::size_t kModelSize = 4500;
constexpr double kSigma = 0.05;

using samplemap::AnnealingOptions;
using samplemap::AnnealingProposal;
using samplemap::AnnealingResult;

struct Run {
    AnnealingResult result;
    double seconds = 0.0;
};

Run anneal(const std::vector<Eigen::Vector2d>& samples, const samplemap::Model& start,
           const AnnealingOptions& options, const char* label) {
    const auto t0 = std::chrono::steady_clock::now();
    Run run;
    run.result = samplemap::simulated_annealing(samples, start, options);
    run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const AnnealingResult& r = run.result;
    const double fresh =
        samplemap::log_likelihood(samples, samplemap::model_points(samples, r.best), {kSigma})
            .value;
    std::printf(
        "%-22s %8llu it %7.2f s %6.2f us/it  t0 %8.3f  accepted %5.1f%%  LL %.1f -> best %.1f "
        "(%+.1f)  |tracked - fresh| / |LL| %.1e\n",
        label, static_cast<unsigned long long>(r.iterations), run.seconds,
        1e6 * run.seconds / static_cast<double>(r.iterations), r.initial_temperature,
        100.0 * static_cast<double>(r.accepted) / static_cast<double>(r.iterations),
        r.initial_log_likelihood, r.best_log_likelihood,
        r.best_log_likelihood - r.initial_log_likelihood,
        std::abs(r.best_log_likelihood - fresh) / std::abs(fresh));
    std::fflush(stdout);
    return run;
}

/// Temperature steps of the schedule from t0 (Alg. 4.3, line 2).
std::uint64_t temperature_steps(double t0, const AnnealingOptions& o) {
    std::uint64_t steps = 0;
    for (double t = t0; t >= o.final_temperature; t *= o.cooling)
        ++steps;
    return steps;
}

/// The thesis's schedule with the uniform proposal, then the local proposal in as many
/// iterations; prints which reached the higher LL.
void compare(const std::vector<Eigen::Vector2d>& samples, const samplemap::Model& start,
             const std::string& name) {
    AnnealingOptions uniform;
    uniform.sigma = kSigma;
    const Run u = anneal(samples, start, uniform, (name + " uniform").c_str());

    // The local proposal's own t0, from its trial moves (the run stops after one iteration).
    AnnealingOptions local = uniform;
    local.proposal = AnnealingProposal::Local;
    local.max_iterations = 1;
    const double t0 = samplemap::simulated_annealing(samples, start, local).initial_temperature;
    local.initial_temperature = t0;
    local.max_iterations = u.result.iterations;
    local.steps_per_temperature =
        (u.result.iterations + temperature_steps(t0, local) - 1) / temperature_steps(t0, local);
    const Run l = anneal(samples, start, local, (name + " local").c_str());
    std::printf("%s: %s proposal reaches the higher LL (by %.1f)\n\n", name.c_str(),
                l.result.best_log_likelihood > u.result.best_log_likelihood ? "local" : "uniform",
                std::abs(l.result.best_log_likelihood - u.result.best_log_likelihood));
}

}  // namespace

int main() {
    const samplemap::ScanLog log =
        samplemap::mrpt_adapter::read_log(samplemap::bench::carmen_log_path("seattle"));
    const samplemap::SampleSet samples = samplemap::project(log);

    samplemap::ReduceOptions reduce;
    reduce.method = samplemap::ReduceMethod::FarthestPoint;
    reduce.size = kModelSize;
    reduce.seed = 0;
    const samplemap::Model fps = samplemap::reduce(log, samples, reduce).model;

    std::printf("seattle: n = %zu, k = %zu, sigma = %.2f m\n", samples.size(), fps.size(), kSigma);
    compare(samples.points, fps, "fps");
    // The other two starts of Fig. 5.12: k-means and fuzzy k-means from the fps model.
    for (const samplemap::Optimiser optimiser :
         {samplemap::Optimiser::KMeans, samplemap::Optimiser::Fuzzy}) {
        samplemap::OptimiseOptions options;
        options.sigma = kSigma;
        samplemap::OptimiseReport report;
        const auto t0 = std::chrono::steady_clock::now();
        const samplemap::Model start =
            samplemap::optimise(samples.points, fps, optimiser, options, report);
        const std::string name = std::string(samplemap::optimiser_name(optimiser)) + "(fps)";
        std::printf("%s: %llu iterations, %.1f s, LL %.1f -> %.1f\n", name.c_str(),
                    static_cast<unsigned long long>(report.iterations),
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(),
                    report.log_likelihood_before, report.log_likelihood_after);
        compare(samples.points, start, name);
    }
    return 0;
}
