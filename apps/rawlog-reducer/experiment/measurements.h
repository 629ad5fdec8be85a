// The measurements of the experiment command (thesis Chapter 5 and Fig. 2.3): reducers at the
// reference sizes and over seeds, k-means and fuzzy k-means from every start, simulated
// annealing, the memory of grids and the likelihood against σ.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "elapsed.h"
#include "experiment/results.h"
#include "samplemap/learning/learning_options.h"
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
    const samplemap::SampleSet* samples = nullptr;  ///< of `log` at the options' max_range
    /// The user's options, validated as reduce's are. Every stage runs with a copy of them in
    /// which the experiment sets what it varies (reducer, resolution, size, seed, σ, p0).
    samplemap::LearningOptions options;
    bool progress = true;
    Clock::time_point start = Clock::now();
    /// A progress line on stderr, unless progress is off.
    void say(const std::string& what) const;
    double log_likelihood(const samplemap::Model& model, double sigma) const;
};

/// Every measurement of the report, in its order. `check_sizes`, if given, sees the reference
/// sizes (gbs at the resolutions, coarsest first) before anything else runs, and may throw.
Results run_experiment(
    const Setting& s, const ExperimentPlan& plan,
    const std::function<void(const std::vector<std::size_t>&)>& check_sizes = {});

}  // namespace rawlog_reducer
