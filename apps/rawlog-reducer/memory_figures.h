// The memory of sample-based maps and occupancy grids (thesis Sec. 5.5, Fig. 5.15), measured
// and charted the same way by the memory and the experiment commands.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "evaluation/memory.h"
#include "occupancy_grids.h"
#include "samplemap/output/figure.h"

namespace rawlog_reducer {

constexpr double kMegabyte = 1e6;

/// A sample-based map: `path` names it in charts (its file name is shown).
struct MapMemory {
    std::string path;
    std::size_t points = 0;
    std::uintmax_t file_bytes = 0;
    std::size_t localisation_bytes = 0, lattice_bytes = 0;
    /// The points as CSampleBasedMap holds them in MRPT: doubles and CPointsMap's float arrays.
    std::size_t mrpt_map_bytes = 0;
    std::size_t free_space_bytes = 0;  ///< FreeSpace::memory_bytes(); 0 for a map without one
    double bytes() const { return static_cast<double>(points * samplemap::kDoublePointBytes); }
};

/// The grids of one resolution: the thesis's counting grid over the samples' box, MRPT's and
/// OctoMap's with every scan inserted.
struct GridMemory {
    double resolution = 0.0;
    samplemap::GridCells counting;
    MrptGridMemory mrpt;
    OctreeMemory octree;
    double mrpt_seconds = 0.0, octree_seconds = 0.0;
    double counting_bytes() const {
        return static_cast<double>(counting.count() * samplemap::kCountingCellBytes);
    }
};

/// Where the grids can get cells: the samples' box and max_range around every sensor (beams
/// without a hit clear that far).
samplemap::BoundingBox reach_box(const samplemap::ScanLog& log, samplemap::BoundingBox box,
                                 double max_range);

/// Empty when every grid can be measured at `resolution` over `reach` (reach_box()); else
/// what is wrong: more than kMaxGridCells cells, or a reach wider than OctoMap's keys span at
/// that resolution (2^16 voxels a side, centred on the scans).
std::string grid_resolution_problem(const samplemap::BoundingBox& reach, double resolution);

/// Builds MRPT's and OctoMap's grids of `log` at grid.resolution (MRPT's sized to `box` first)
/// and records their memory and build times in `grid`.
void measure_grids(const samplemap::ScanLog& log, const samplemap::BoundingBox& box,
                   double max_range, GridMemory& grid);

/// Fig. 5.15: memory against map size k, the sample-based map's line from k = 1 to n, each
/// map as a marker and each counting grid as a level.
std::string size_chart(const std::vector<GridMemory>& grids, const std::vector<MapMemory>& maps,
                       std::size_t n, samplemap::FigureFormat format);

}  // namespace rawlog_reducer
