// One entry point for the iterative optimisers of Chapter 4, chained after any reducer.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "samplemap/evaluation/likelihood.h"
#include "samplemap/optimisers/fuzzy_kmeans.h"
#include "samplemap/optimisers/kmeans.h"
#include "samplemap/optimisers/simulated_annealing.h"
#include "samplemap/types.h"

namespace samplemap {

enum class Optimiser { KMeans, Fuzzy, Annealing };

/// "kmeans", "fuzzy", "sa" (the names the command line uses); nullopt for anything else.
std::optional<Optimiser> parse_optimiser(const std::string& name);
const char* optimiser_name(Optimiser optimiser);

/// Each optimiser's own options; optimise_options() (learning/stage_options.h) sets all of them
/// from one LearningOptions, so that they share its σ and threads.
struct OptimiseOptions {
    KMeansOptions kmeans;
    FuzzyKMeansOptions fuzzy;
    AnnealingOptions annealing;
    /// The log-likelihood reported before and after k-means and fuzzy k-means, and before
    /// annealing (which reports its own best one).
    LikelihoodOptions likelihood;
    /// Called after each iteration with (iteration, a short status such as "12 changed"); it
    /// replaces the optimisers' own progress callbacks.
    std::function<void(std::uint64_t, const std::string&)> progress;
};

struct OptimiseReport {
    /// 64 bits: simulated annealing may run up to 10^15 moves (sa_iterations).
    std::uint64_t iterations = 0;
    double log_likelihood_before = 0.0;  ///< of the model it started from
    double log_likelihood_after = 0.0;   ///< of the returned model, after snapping
};

/// Runs one optimiser from `model` and returns a model of the same size: k-means and fuzzy
/// k-means snap their means back to distinct samples; simulated annealing returns the best
/// model it saw. The likelihoods use the fast evaluation.
Model optimise(const std::vector<Eigen::Vector2d>& samples, const Model& model, Optimiser optimiser,
               const OptimiseOptions& options, OptimiseReport& report);

}  // namespace samplemap
