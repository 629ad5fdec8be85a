// The one translation of LearningOptions into the options of each stage of learn(): which key
// reaches which stage, and under which name, is decided here only. learn(), the app and the
// benchmarks take their stage options from these functions and then set only what no key
// states (progress callbacks, a benchmark's own iteration count).
#pragma once

#include <cstddef>
#include <optional>

#include "samplemap/evaluation/likelihood.h"
#include "samplemap/freespace/free_space.h"
#include "samplemap/geometry/projection.h"
#include "samplemap/learning/learning_options.h"
#include "samplemap/optimisers/fuzzy_kmeans.h"
#include "samplemap/optimisers/kmeans.h"
#include "samplemap/optimisers/optimise.h"
#include "samplemap/optimisers/simulated_annealing.h"
#include "samplemap/reducers/reduce.h"

namespace samplemap {

/// memory_budget_mb: the one budget of every grid, lattice and decoding (memory_budget.h).
MemoryBudget memory_budget(const LearningOptions& options);

/// Which readings become samples (Eq. 2.1): 0 < d <= max_range.
ProjectionOptions projection_options(const LearningOptions& options);

/// The wanted map size: `size` resolved against the data's `samples` ("K", "P%" of them, or
/// "auto": auto_map_size() of them, evaluation/model_size.h); nullopt when no size is given.
/// Throws OptionError naming size when it asks for more than the samples, or auto for none.
std::optional<std::size_t> target_size(const LearningOptions& options,
                                       const std::vector<Eigen::Vector2d>& samples);

/// The reducer's options: the method of `reducer`, resolution and origin, radius, threshold,
/// seed, max_range, memory_budget_mb, and size resolved by target_size() against `samples`.
/// Throws std::invalid_argument for reducer none, which has no reducer to configure.
ReduceOptions reduce_options(const LearningOptions& options,
                             const std::vector<Eigen::Vector2d>& samples);

/// threads.
KMeansOptions kmeans_options(const LearningOptions& options);

/// sigma, epsilon, fuzzy_iterations (as iterations) and threads.
FuzzyKMeansOptions fuzzy_kmeans_options(const LearningOptions& options);

/// sigma, the sa_ keys without their prefix (cooling, steps, final_temperature, acceptance,
/// proposal, iterations, seconds), seed and memory_budget_mb.
AnnealingOptions annealing_options(const LearningOptions& options);

/// sigma and threads: the log-likelihood learn() and the optimisers report.
LikelihoodOptions likelihood_options(const LearningOptions& options);

/// free_space_resolution (as resolution), max_range and memory_budget_mb; nullopt when
/// free_space is off.
std::optional<FreeSpaceOptions> free_space_options(const LearningOptions& options);

/// The three optimisers' options above and the reported likelihood's.
OptimiseOptions optimise_options(const LearningOptions& options);

}  // namespace samplemap
