// Samples grouped by the square grid cell they fall in: the "generate grid for D" step shared
// by grid sampling (Alg. 3.1) and occupancy grid sampling (Alg. 3.2).
#pragma once

#include <vector>

#include "samplemap/defaults.h"
#include "samplemap/geometry/memory_budget.h"
#include "samplemap/types.h"

namespace samplemap {

struct GridFrame {
    double resolution = defaults::resolution;          ///< cell side, metres
    Eigen::Vector2d origin = Eigen::Vector2d::Zero();  ///< a cell corner; cells tile from it

    /// Cell (i, j) covers origin + [i·r, (i+1)·r) × [j·r, (j+1)·r).
    Eigen::Vector2i cell_of(const Eigen::Vector2d& p) const {
        const Eigen::Vector2d q = (p - origin) / resolution;
        return {static_cast<int>(std::floor(q.x())), static_cast<int>(std::floor(q.y()))};
    }
};

/// Non-empty cells in row-major order (by j, then i), each with its samples in index order.
struct CellGroups {
    std::vector<Eigen::Vector2i> cells;
    std::vector<std::uint32_t> offsets;  ///< cell c holds members[offsets[c] .. offsets[c+1])
    std::vector<SampleIndex> members;

    std::size_t size() const { return cells.size(); }
};

/// Throws std::invalid_argument for a non-positive resolution or one so fine for the data's
/// extent that cell indices would overflow, and MemoryBudgetError when the working memory
/// (group_by_cell_bytes) exceeds `memory`.
CellGroups group_by_cell(const std::vector<Eigen::Vector2d>& points, const GridFrame& frame,
                         const MemoryBudget& memory = {});

/// The bytes group_by_cell() holds at its peak for n points whose bounding box spans `cells`
/// cells: 24 per point (cell keys, the order, the groups), and a counting table over the box
/// when it is dense enough for one.
double group_by_cell_bytes(std::size_t n, double cells);

/// The member closest to the members' centre of mass (Eq. 3.1); the lowest index on ties.
SampleIndex nearest_to_centroid(const std::vector<Eigen::Vector2d>& points,
                                const SampleIndex* first, const SampleIndex* last);

}  // namespace samplemap
