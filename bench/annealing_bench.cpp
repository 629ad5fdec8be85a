// Simulated annealing (Alg. 4.3) in the setting of the thesis's Sec. 5.4: Sieg Hall (seattle,
// n = 83,892), k = 4,500 from farthest-point sampling, and otherwise the pipeline's default
// options, which are Sec. 5.4's (σ = 0.05 m, α = 0.95, m = k, t_f = 0.05, t0 from the mean worse
// trial move, p0 = e^-1, seed 0), the schedule run to its end, from the fps model and from its
// k-means and fuzzy k-means results (Fig. 5.12).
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
#include "samplemap/learning/stage_options.h"
#include "samplemap/optimisers/optimise.h"
#include "samplemap/optimisers/simulated_annealing.h"

namespace {

constexpr std::size_t kModelSize = 4500;

using samplemap::AnnealingOptions;
using samplemap::AnnealingProposal;
using samplemap::AnnealingResult;

struct Run {
    AnnealingResult result;
    double seconds = 0.0;
};

Run anneal(const std::vector<Eigen::Vector2d>& samples, const samplemap::Model& start,
           const samplemap::LearningOptions& learning, const AnnealingOptions& options,
           const char* label) {
    const auto t0 = std::chrono::steady_clock::now();
    Run run;
    run.result = samplemap::simulated_annealing(samples, start, options);
    run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const AnnealingResult& r = run.result;
    const double fresh =
        samplemap::log_likelihood(samples, samplemap::model_points(samples, r.best),
                                  samplemap::likelihood_options(learning))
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

/// Temperature steps of the schedule from t0 (Alg. 4.3, line 2): its length at one move each.
std::uint64_t temperature_steps(double t0, AnnealingOptions o) {
    o.steps = 1;
    return samplemap::schedule_length(t0, 1, o);
}

/// The thesis's schedule with the uniform proposal, then the local proposal in as many
/// iterations; prints which reached the higher LL.
void compare(const std::vector<Eigen::Vector2d>& samples, const samplemap::Model& start,
             samplemap::LearningOptions learning, const std::string& name) {
    learning.sa_proposal = AnnealingProposal::Uniform;
    const Run u = anneal(samples, start, learning, samplemap::annealing_options(learning),
                         (name + " uniform").c_str());

    // The local proposal's own t0, from its trial moves (the run stops after one iteration).
    learning.sa_proposal = AnnealingProposal::Local;
    learning.sa_iterations = 1;
    const double t0 =
        samplemap::simulated_annealing(samples, start, samplemap::annealing_options(learning))
            .initial_temperature;
    learning.sa_iterations = u.result.iterations;
    AnnealingOptions local = samplemap::annealing_options(learning);
    local.initial_temperature = t0;
    local.steps =
        (u.result.iterations + temperature_steps(t0, local) - 1) / temperature_steps(t0, local);
    const Run l = anneal(samples, start, learning, local, (name + " local").c_str());
    std::printf("%s: %s proposal reaches the higher LL (by %.1f)\n\n", name.c_str(),
                l.result.best_log_likelihood > u.result.best_log_likelihood ? "local" : "uniform",
                std::abs(l.result.best_log_likelihood - u.result.best_log_likelihood));
}

}  // namespace

int main() {
    samplemap::LearningOptions learning;
    learning.reducer = samplemap::ReduceMethod::FarthestPoint;
    learning.size = std::to_string(kModelSize);
    const samplemap::ScanLog log =
        samplemap::mrpt_adapter::read_log(samplemap::bench::carmen_log_path("seattle"));
    const samplemap::SampleSet samples =
        samplemap::project(log, samplemap::projection_options(learning));
    const samplemap::Model fps =
        samplemap::reduce(log, samples, samplemap::reduce_options(learning, samples.points)).model;

    std::printf("seattle: n = %zu, k = %zu, sigma = %.2f m\n", samples.size(), fps.size(),
                learning.sigma);
    compare(samples.points, fps, learning, "fps");
    // The other two starts of Fig. 5.12: k-means and fuzzy k-means from the fps model.
    for (const samplemap::Optimiser optimiser :
         {samplemap::Optimiser::KMeans, samplemap::Optimiser::Fuzzy}) {
        samplemap::OptimiseReport report;
        const auto t0 = std::chrono::steady_clock::now();
        const samplemap::Model start = samplemap::optimise(
            samples.points, fps, optimiser, samplemap::optimise_options(learning), report);
        const std::string name = std::string(samplemap::optimiser_name(optimiser)) + "(fps)";
        std::printf("%s: %llu iterations, %.1f s, LL %.1f -> %.1f\n", name.c_str(),
                    static_cast<unsigned long long>(report.iterations),
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(),
                    report.log_likelihood_before, report.log_likelihood_after);
        compare(samples.points, start, learning, name);
    }
    return 0;
}
