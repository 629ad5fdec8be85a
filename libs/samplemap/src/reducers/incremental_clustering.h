// Incremental clustering (thesis Sec. 3.2, Alg. 3.3).
#pragma once

#include <cstdint>
#include <vector>

#include "samplemap/defaults.h"
#include "samplemap/geometry/memory_budget.h"
#include "samplemap/types.h"

namespace samplemap {

struct IncrementalClusteringOptions {
    double radius = defaults::radius;  ///< r_max, metres: a sample joins a seed's cluster within it
    /// The first seed; when absent, one drawn uniformly with `seed` (Alg. 3.3, line 2).
    std::int64_t first = -1;
    std::uint64_t seed = 0;
    MemoryBudget memory;  ///< for the bucket grid
};

struct IncrementalClusteringResult {
    Model seeds;                            ///< the map: cluster seeds, in creation order
    std::vector<std::uint32_t> cluster_of;  ///< per sample, the position of its seed in `seeds`
};

/// Alg. 3.3: a seed absorbs every unassigned sample within r_max (inclusive); the next seed is
/// the unassigned sample nearest the previous seed (the lowest index among equally near ones),
/// until every sample is assigned. A bucket grid of side 2·r_max with a coarser level of blocks
/// keeps both searches local. Throws std::invalid_argument for a non-positive radius or an
/// out-of-range first seed, MemoryBudgetError when the grid exceeds options.memory.
IncrementalClusteringResult incremental_clustering(const std::vector<Eigen::Vector2d>& points,
                                                   const IncrementalClusteringOptions& options);

}  // namespace samplemap
