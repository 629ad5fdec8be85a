// What the experiment measures (thesis Chapter 5 and Fig. 2.3), as plain results keyed by the
// reducer, optimiser and annealing start they belong to, for the claims and the report.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "experiment/statistics.h"
#include "memory_figures.h"
#include "samplemap/learning/learning_options.h"
#include "samplemap/optimisers/optimise.h"
#include "samplemap/types.h"

namespace rawlog_reducer {

/// One reducer run: the options `reduce` would be given for it, its model, the parameter it
/// used and its time (the size search excluded).
struct ReducerRun {
    samplemap::LearningOptions options;
    samplemap::Model model;
    double parameter = 0.0;
    int search_runs = 0;
    /// Repeated runs at `parameter` (fps: the run), kTimingRepetitions of them.
    std::vector<double> repeated_seconds;
    double seconds = 0.0;         ///< the least of `repeated_seconds`
    double search_seconds = 0.0;  ///< the size search (gbs: the run)
    double log_likelihood = 0.0;
};

/// A reducer's runs at one size, by seed (one run for a reducer without randomness).
struct SeededRuns {
    std::vector<ReducerRun> runs;  ///< by seed, from the options' seed up
    std::vector<double> lls() const;
    double mean_size() const;
};

/// One reducer at a list of sizes.
struct ReducerResults {
    samplemap::ReduceMethod reducer = samplemap::ReduceMethod::GridSampling;
    std::vector<SeededRuns> at_size;  ///< per size
    /// The run of the first seed at size `size`.
    const ReducerRun& first(std::size_t size) const { return at_size[size].runs.front(); }
    /// The mean LL over the seeds at size `size`.
    double log_likelihood(std::size_t size) const { return mean(at_size[size].lls()); }
    /// The time of the first seed's run at size `size` (the least of its repetitions).
    double seconds(std::size_t size) const { return first(size).seconds; }
    /// The repeated times of the first seed's run at size `size`.
    const std::vector<double>& repeated_seconds(std::size_t size) const {
        return first(size).repeated_seconds;
    }
};

/// The results of `reducer` among `all`; std::logic_error when it was not run.
const ReducerResults& results_of(const std::vector<ReducerResults>& all,
                                 samplemap::ReduceMethod reducer);

struct OptimiserRun {
    samplemap::Model model;
    std::uint64_t iterations = 0;
    double before = 0.0, after = 0.0;  ///< LL at the optimiser's σ
    double seconds = 0.0;              ///< the least of `repeated_seconds`
    std::vector<double> repeated_seconds;
    double gain() const { return after - before; }
};

/// One start of the optimiser experiments (Sec. 5.2-5.3): a reducer's model at a size.
struct Start {
    samplemap::ReduceMethod reducer = samplemap::ReduceMethod::GridSampling;
    std::size_t size = 0;  ///< into the reference sizes
    samplemap::Model model;
    double ll = 0.0;
    OptimiserRun kmeans, fuzzy;
    /// Fuzzy k-means with the part rule (each independent part stops on its own), beside
    /// `fuzzy`, which runs with the options' rule.
    OptimiserRun fuzzy_part;
    /// At each comparison σ: the start's and k-means's LL, and fuzzy k-means run at that σ.
    std::vector<double> ll_compare, kmeans_compare;
    std::vector<OptimiserRun> fuzzy_compare;
};

/// The acceptance p0 of a mean worse trial move at t0 (Sec. 5.4): the thesis's e^-1, and the
/// greedier 1 % of Fig. 5.14.
inline const double kThesisAcceptance = std::exp(-1.0);
constexpr double kGreedyAcceptance = 0.01;

/// The models annealing starts from (Sec. 5.4): an fps model and its optimisers' results.
inline const char* const kAnnealFromFps = "fps";
inline const char* const kAnnealFromKMeans = "k-means(fps)";
inline const char* const kAnnealFromFuzzy = "fuzzy(fps)";

struct AnnealingRun {
    std::string start;  ///< kAnnealFromFps, kAnnealFromKMeans or kAnnealFromFuzzy
    double acceptance = 0.0;
    samplemap::AnnealingResult result;
    std::uint64_t schedule_length = 0;   ///< Eq. 4.24 from the t0 found
    std::vector<Eigen::Vector2d> curve;  ///< (iterations, LL of the current model)
    double seconds = 0.0;
    double fresh_ll = 0.0;  ///< the best model's LL evaluated afresh
    double lowest() const;
    /// LL of the current model at the last temperature step ending by `iteration`.
    double at(double iteration) const;
};

/// Fig. 3.5: LL of farthest-point sampling's and the greedy strategy's models against the
/// size, on a subset of the samples small enough for the greedy strategy.
struct GreedyComparison {
    std::size_t n = 0;                         ///< the subset: the log's first n samples
    std::vector<Eigen::Vector2d> fps, greedy;  ///< (k, LL of the subset)
};

/// Fig. 4.2: LL of the means after each iteration of k-means and fuzzy k-means from one start
/// (the start's LL first), and last the LL after snapping the means to samples.
struct IterationTraces {
    std::vector<double> kmeans, fuzzy;
};

/// LL of two models and their k-means results at one σ (Fig. 2.3).
struct SigmaPoint {
    double gbs = 0.0, fps = 0.0, kmeans_gbs = 0.0, kmeans_fps = 0.0;
};

/// Everything measured, in the order the report shows it.
struct Results {
    std::size_t n = 0;
    double area = 0.0;                       ///< m², of the samples' bounding box
    std::vector<double> resolutions;         ///< gbs's, descending, so sizes ascend
    std::vector<std::size_t> sizes;          ///< the reference sizes
    std::vector<ReducerResults> reducers;    ///< at the reference sizes, in kThesisReducers order
    std::vector<std::size_t> sweep_sizes;    ///< Fig. 5.4
    std::vector<ReducerResults> sweep;       ///< ic and fps at the sweep sizes
    std::vector<Start> starts;               ///< reducer-major, in the order of `reducers`
    std::vector<double> compare_epsilons;    ///< fuzzy k-means's ε at each comparison σ
    GreedyComparison greedy;                 ///< Fig. 3.5
    IterationTraces traces;                  ///< Fig. 4.2, from the smallest gbs start
    OptimiserRun kmeans_again, fuzzy_again;  ///< from the smallest gbs start's results
    std::vector<AnnealingRun> annealing;
    std::size_t sa_size = 0;
    std::vector<GridMemory> grids;  ///< per resolution (descending)
    std::vector<double> sweep_sigmas;
    std::vector<SigmaPoint> sigma_ll;  ///< per sweep σ
    double seconds = 0.0;

    const ReducerResults& reducer(samplemap::ReduceMethod method) const {
        return results_of(reducers, method);
    }
    const ReducerResults& swept(samplemap::ReduceMethod method) const {
        return results_of(sweep, method);
    }
    /// The start from `reducer`'s model at reference size `size`; std::logic_error if none.
    const Start& start(samplemap::ReduceMethod reducer, std::size_t size) const;
    /// The annealing runs with acceptance `p0`, in the order of their starts.
    std::vector<const AnnealingRun*> annealing_at(double p0) const;
    /// The annealing run from `start` with acceptance `p0`; std::logic_error if none.
    const AnnealingRun& annealing_run(const std::string& start, double p0) const;
};

}  // namespace rawlog_reducer
