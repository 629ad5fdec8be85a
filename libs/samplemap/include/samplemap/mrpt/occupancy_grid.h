// An MRPT occupancy grid on demand from a sample-based map and its free space, for what needs a
// grid (PlannerSimple2D, a particle filter's uniform start over free space).
#pragma once

#include <mrpt/maps/COccupancyGridMap2D.h>

#include <string>
#include <vector>

#include "samplemap/freespace/free_space.h"

namespace samplemap::mrpt_adapter {

/// A COccupancyGridMap2D at `resolution` over the free space's grid and the points' box, its
/// cells aligned on multiples of the resolution: a cell whose centre is free
/// (SpaceQueries::state) is free (MRPT's cell value 1), one within the occupied radius, or
/// half a cell diagonal, of a map point occupied (0), the others unknown (0.5). Throws
/// std::invalid_argument for a resolution that is not finite and positive and std::length_error
/// for more than FreeSpace::kMaxCells cells.
mrpt::maps::COccupancyGridMap2D occupancy_grid(const std::vector<Eigen::Vector2d>& points,
                                               const FreeSpace& free_space, double resolution);

/// The grid as MRPT's apps read a .gridmap.gz: the object in an MRPT archive, gzipped.
std::string gridmap_file_bytes(const mrpt::maps::COccupancyGridMap2D& grid);

}  // namespace samplemap::mrpt_adapter
