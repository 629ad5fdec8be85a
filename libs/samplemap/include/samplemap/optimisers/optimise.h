// One entry point for the iterative optimisers of Chapter 4, chained after any reducer.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "samplemap/optimisers/simulated_annealing.h"
#include "samplemap/types.h"

namespace samplemap {

enum class Optimiser { KMeans, Fuzzy, Annealing };

/// "kmeans", "fuzzy", "sa" (the names the command line uses); nullopt for anything else.
std::optional<Optimiser> parse_optimiser(const std::string& name);
const char* optimiser_name(Optimiser optimiser);

struct OptimiseOptions {
    double sigma = 0.05;          ///< σ of the mixture (Eq. 2.7): fuzzy k-means' model, and the
                                  ///< likelihood that is reported
    double epsilon = 0.01;        ///< fuzzy k-means: stop a part when no mean of it moves this far
    int fuzzy_iterations = 1000;  ///< fuzzy k-means: iterations at most
    /// Simulated annealing's schedule, proposal, budget and seed (its sigma is the one above).
    AnnealingOptions annealing;
    int threads = 0;  ///< 0 = all OpenMP offers; results identical for any value
    /// Called after each iteration with (iteration, a short status such as "12 changed").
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
