// Occupancy grid sampling with the counting model (thesis Sec. 3.1.1, Alg. 3.2, Eq. 3.2).
#pragma once

#include <vector>

#include "geometry/cell_groups.h"
#include "samplemap/defaults.h"
#include "samplemap/geometry/memory_budget.h"
#include "samplemap/geometry/projection.h"
#include "samplemap/types.h"

namespace samplemap {

struct OccupancyGridSamplingOptions {
    GridFrame frame;
    /// ψ: cells with p = hits / (hits + misses) >= ψ are kept.
    double threshold = defaults::threshold;
    ProjectionOptions ranges;  ///< the range filter the samples were projected with
    MemoryBudget memory;       ///< for the cell grid, the tallies and the cell bitmap
};

/// Counting-model tallies for a set of cells.
struct CellCounts {
    std::vector<std::uint32_t> hits, misses;
};

/// Eq. 3.2's rule: a cell some beam ended in is occupied when p = hits / (hits + misses) reaches
/// ψ; a cell no beam ended in never is.
inline bool is_occupied(std::uint32_t hits, std::uint32_t misses, double threshold) {
    return hits > 0 &&
           static_cast<double>(hits) / (static_cast<double>(hits) + misses) >= threshold;
}

/// Casts every beam of the log from its sensor's position: each cell it traverses gets a miss,
/// the cell of its end-point a hit. A beam longer than ranges.max_range, or with no return,
/// adds misses along its first max_range metres and no hit; beams of at most min_range add
/// nothing. Only the given cells are tallied (in the given order), which keeps memory at
/// O(cells) plus one bit per cell of their bounding box, whatever the resolution (the bitmap is
/// left out when `memory` cannot hold it on top of `bytes_held`, the caller's own). Throws
/// MemoryBudgetError when the tallies themselves exceed it.
CellCounts count_hits_and_misses(const ScanLog& log, const std::vector<Eigen::Vector2i>& cells,
                                 const GridFrame& frame, const ProjectionOptions& ranges,
                                 const MemoryBudget& memory = {}, double bytes_held = 0.0);

/// Alg. 3.2: among the cells holding samples, those whose occupancy p (Eq. 3.2) reaches the
/// threshold give their sample nearest the centre of mass, as in grid sampling. `samples`
/// must be project(log, options.ranges). Returns sample indices in ascending order.
Model occupancy_grid_sampling(const ScanLog& log, const SampleSet& samples,
                              const OccupancyGridSamplingOptions& options);

}  // namespace samplemap
