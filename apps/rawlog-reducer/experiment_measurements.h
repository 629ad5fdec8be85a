// The measurements of the experiment command (thesis Chapter 5 and Fig. 2.3): reducers at the
// reference sizes and over seeds, k-means and fuzzy k-means from every start, simulated
// annealing, the memory of grids and the likelihood against σ, as plain results for the report.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "elapsed.h"
#include "experiment_statistics.h"
#include "memory_figures.h"
#include "samplemap/learning/learning_options.h"
#include "samplemap/optimisers/optimise.h"
#include "samplemap/types.h"

namespace rawlog_reducer {

/// What the experiment measures beyond the learning options.
struct ExperimentPlan {
    std::vector<double> resolutions = {0.15, 0.1, 0.05, 0.025};
    std::vector<double> compare_sigmas = {0.02};
    int seeds = 5;
    std::size_t sa_size = 4500;
};

/// The experiment's data and settings, shared by every part.
struct Setting {
    const samplemap::ScanLog* log = nullptr;
    const samplemap::SampleSet* samples = nullptr;
    samplemap::LearningOptions options;  // sigma, epsilon, max_range, sa_iterations, threads
    bool progress = true;
    Clock::time_point start = Clock::now();
    /// A progress line on stderr, unless progress is off.
    void say(const std::string& what) const;
    double log_likelihood(const samplemap::Model& model, double sigma) const;
};

/// One reducer run: its model, the parameter it used and its time (the size search excluded).
struct ReducerRun {
    samplemap::Model model;
    double parameter = 0.0;
    int search_runs = 0;
    double seconds = 0.0;         ///< one run at `parameter` (fps: the run)
    double search_seconds = 0.0;  ///< the size search (gbs: the run)
    double log_likelihood = 0.0;
};

/// ic or fps over the seeds at one size.
struct SeededRuns {
    std::vector<ReducerRun> runs;  ///< by seed 0, 1, …
    std::vector<double> lls() const {
        std::vector<double> v;
        for (const ReducerRun& r : runs)
            v.push_back(r.log_likelihood);
        return v;
    }
    double mean_size() const {
        double total = 0.0;
        for (const ReducerRun& r : runs)
            total += static_cast<double>(r.model.size());
        return total / static_cast<double>(runs.size());
    }
};

struct OptimiserRun {
    samplemap::Model model;
    std::uint64_t iterations = 0;
    double before = 0.0, after = 0.0;  ///< LL at the optimiser's σ
    double seconds = 0.0;
    double gain() const { return after - before; }
};

/// One start of the optimiser experiments (Sec. 5.2-5.3): a reducer's model at a size.
struct Start {
    int reducer = 0;  ///< into kReducers
    int size = 0;     ///< into the reference sizes
    samplemap::Model model;
    double ll = 0.0;
    OptimiserRun kmeans, fuzzy;
    /// At each comparison σ: the start's and k-means's LL, and fuzzy k-means run at that σ.
    std::vector<double> ll_compare, kmeans_compare;
    std::vector<OptimiserRun> fuzzy_compare;
};

struct AnnealingRun {
    std::string start;  ///< "fps", "k-means(fps)", "fuzzy(fps)"
    double acceptance = 0.0;
    samplemap::AnnealingResult result;
    std::vector<Eigen::Vector2d> curve;  ///< (iterations, LL of the current model)
    double seconds = 0.0;
    double fresh_ll = 0.0;  ///< the best model's LL evaluated afresh
    double lowest() const {
        double low = result.initial_log_likelihood;
        for (const Eigen::Vector2d& p : curve)
            low = std::min(low, p.y());
        return low;
    }
    /// LL of the current model at the last temperature step ending by `iteration`.
    double at(double iteration) const {
        double ll = result.initial_log_likelihood;
        for (const Eigen::Vector2d& p : curve)
            if (p.x() <= iteration) ll = p.y();
        return ll;
    }
};

/// Everything measured, in the order the report shows it.
struct Results {
    std::size_t n = 0;
    double area = 0.0;                ///< m², of the samples' bounding box
    std::vector<double> resolutions;  ///< descending, so sizes ascend
    std::vector<ReducerRun> gbs;      ///< per resolution
    std::vector<std::size_t> sizes;   ///< the reference sizes
    std::vector<ReducerRun> ogs;
    std::vector<SeededRuns> ic, fps;              ///< per reference size
    std::vector<std::size_t> sweep_sizes;         ///< Fig. 5.4
    std::vector<SeededRuns> sweep_ic, sweep_fps;  ///< per sweep size
    std::vector<Start> starts;                    ///< reducer-major
    OptimiserRun kmeans_again, fuzzy_again;       ///< from the smallest gbs start's results
    std::vector<AnnealingRun> annealing;
    std::size_t sa_size = 0;
    std::vector<GridMemory> grids;  ///< per resolution (descending)
    std::vector<double> sweep_sigmas;
    std::vector<std::array<double, 4>> sigma_ll;  ///< gbs, fps, k-means(gbs), k-means(fps)
    double seconds = 0.0;

    const Start& start(int reducer, int size) const {
        return starts[static_cast<std::size_t>(reducer * static_cast<int>(sizes.size()) + size)];
    }
    double reducer_ll(int reducer, int size) const {
        switch (reducer) {
            case 0:
                return gbs[static_cast<std::size_t>(size)].log_likelihood;
            case 1:
                return mean(ic[static_cast<std::size_t>(size)].lls());
            case 2:
                return mean(fps[static_cast<std::size_t>(size)].lls());
            default:
                return ogs[static_cast<std::size_t>(size)].log_likelihood;
        }
    }
    double reducer_seconds(int reducer, int size) const {
        const auto i = static_cast<std::size_t>(size);
        switch (reducer) {
            case 0:
                return gbs[i].seconds;
            case 1:
                return ic[i].runs.front().seconds;
            case 2:
                return fps[i].runs.front().seconds;
            default:
                return ogs[i].seconds;
        }
    }
};

/// Eq. 4.24: the iterations of the schedule from t0, m per temperature while t >= t_f.
std::uint64_t schedule_length(double t0, std::size_t m);

/// Every measurement of the report, in its order.
Results run_experiment(const Setting& s, const ExperimentPlan& plan);

}  // namespace rawlog_reducer
