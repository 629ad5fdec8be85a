// One run of a pipeline stage as the experiment measures it: the stage's options translated
// from a copy of the user's learning options, as learn() translates them, the stage run and
// timed, and its model judged at the options' σ.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "experiment/measurements.h"
#include "experiment/results.h"

namespace rawlog_reducer {

/// The options `reduce` would be given to learn a map with `reducer` alone: the user's, with
/// that reducer and no optimiser.
samplemap::LearningOptions reducer_options(const Setting& s, samplemap::ReduceMethod reducer);

/// The reducer of `options`: with a size, the size search and (but for fps, whose run is the
/// search) one timed run at the parameter found, which must give the same model.
ReducerRun run_reducer(const Setting& s, const samplemap::LearningOptions& options);

/// `run_reducer` for each of `seeds` seeds from the options' seed up.
SeededRuns run_seeds(const Setting& s, const samplemap::LearningOptions& options, int seeds);

/// What an optimiser run sets beyond the user's options.
struct OptimiserSettings {
    double sigma = 0.0;
    double epsilon = 0.0;  ///< fuzzy k-means's ε; 0 keeps the user's
    int repetitions = 1;   ///< runs timed (the same model each time)
    std::optional<samplemap::FuzzyRule> rule =
        std::nullopt;  ///< fuzzy k-means's rule; none keeps the user's
};

/// k-means or fuzzy k-means from `start` with the user's options and `settings`.
OptimiserRun run_optimiser(const Setting& s, const samplemap::Model& start,
                           samplemap::Optimiser optimiser, const OptimiserSettings& settings);

/// Simulated annealing from `start` (named `name`) with the user's options at acceptance p0.
AnnealingRun run_annealing(const Setting& s, const std::string& name, const samplemap::Model& start,
                           double p0);

}  // namespace rawlog_reducer
