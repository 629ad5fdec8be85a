// Grid-based sampling (thesis Sec. 3.1, Alg. 3.1).
#pragma once

#include "geometry/cell_groups.h"
#include "samplemap/types.h"

namespace samplemap {

/// Per non-empty cell of the grid, the sample nearest the cell's centre of mass (Eq. 3.1), so
/// the map holds only real measurements. Returns sample indices in ascending order. The grid is
/// anchored at frame.origin (default the world origin, cells at multiples of the resolution).
/// Throws as group_by_cell() does.
Model grid_sampling(const std::vector<Eigen::Vector2d>& points, const GridFrame& frame,
                    const MemoryBudget& memory = {});

/// Representatives of the given groups' cells whose index is listed in `cells` (ascending
/// sample order); grid sampling keeps all cells, occupancy grid sampling the occupied ones.
Model cell_representatives(const std::vector<Eigen::Vector2d>& points, const CellGroups& groups,
                           const std::vector<std::size_t>& cells);

}  // namespace samplemap
