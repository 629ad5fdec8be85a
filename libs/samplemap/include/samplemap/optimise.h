// One entry point for the iterative optimisers of Chapter 4, chained after any reducer.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "samplemap/types.h"

namespace samplemap {

enum class Optimiser { KMeans, Fuzzy };

/// "kmeans", "fuzzy" (the names the command line uses); nullopt for anything else.
std::optional<Optimiser> parse_optimiser(const std::string& name);
const char* optimiser_name(Optimiser optimiser);

struct OptimiseOptions {
    double sigma = 0.05;    ///< σ of the mixture (Eq. 2.7): fuzzy k-means' model, and the
                            ///< likelihood that is reported
    double epsilon = 0.01;  ///< fuzzy k-means: stop when no mean moves this far (metres)
    int threads = 0;        ///< 0 = all hardware threads; results identical for any value
    /// Called after each iteration with (iteration, a short status such as "12 changed").
    std::function<void(int, const std::string&)> progress;
};

struct OptimiseReport {
    int iterations = 0;
    double log_likelihood_before = 0.0;  ///< of the model it started from
    double log_likelihood_after = 0.0;   ///< of the returned model, after snapping
};

/// Runs one optimiser from `model` and snaps its means back to distinct samples, so the
/// result is again a model of the same size. The likelihoods use the fast evaluation.
Model optimise(const std::vector<Eigen::Vector2d>& samples, const Model& model, Optimiser optimiser,
               const OptimiseOptions& options, OptimiseReport& report);

}  // namespace samplemap
