// A log's occupied area measured two ways on one grid: the cells holding an end-point (the
// thesis's Appendix A, dataset_stats()) and the cells the counting model (Sec. 3.1.1, Eq. 3.2)
// calls occupied, as an occupancy grid learned from the same scans would.
#pragma once

#include <cstddef>
#include <vector>

#include "samplemap/geometry/memory_budget.h"
#include "samplemap/types.h"

namespace samplemap {

struct OccupiedArea {
    double cell_size = 0.05;
    std::size_t end_point_cells = 0;  ///< cells holding at least one sample
    /// Per threshold ψ asked for, in its order: the end-point cells whose
    /// p = hits / (hits + misses) reaches ψ. A border cell one scan's jittered wall adds is
    /// crossed by the other scans' beams and falls below; a wall cell is hit far more often.
    std::vector<std::size_t> counted_cells;

    double end_point_area() const { return area(end_point_cells); }
    double counted_area(std::size_t threshold) const { return area(counted_cells.at(threshold)); }

  private:
    double area(std::size_t cells) const {
        return static_cast<double>(cells) * cell_size * cell_size;
    }
};

/// Both measures over the log's samples (project()'s default ranges, 0 < d <= 10 m) on
/// cell_size cells anchored at the origin; the counts are cast as occupancy grid sampling
/// casts them (count_hits_and_misses()), so ψ = 0.5 counts the cells ogs keeps at that
/// resolution. Throws MemoryBudgetError beyond `memory`.
OccupiedArea occupied_area(const ScanLog& log, double cell_size,
                           const std::vector<double>& thresholds, const MemoryBudget& memory = {});

}  // namespace samplemap
