// The occupancy grids the memory comparison measures (thesis Sec. 5.5) besides the thesis's
// counting grid: MRPT's COccupancyGridMap2D and OctoMap's OcTree, each built from every scan
// of a log the way their users build them, and measured as they are.
#pragma once

#include <cstddef>
#include <cstdint>

#include "geometry/bounding_box.h"
#include "samplemap/types.h"

namespace rawlog_reducer {

struct MrptGridMemory {
    std::uint64_t cells_x = 0, cells_y = 0;  ///< getSizeX(), getSizeY() after every insertion
    std::size_t cell_bytes = 0;              ///< cells × sizeof(cellType): the occupancy array
    /// What the map object holds: the object itself (840 B), its cell array (capacity) and its
    /// Voronoi diagram (2 B per cell) and basis map (1 B per cell), which MRPT allocates at
    /// 200 x 200 cells on construction (120 kB) even when they are never built.
    std::size_t bytes = 0;
    /// Its likelihood-field cache (precomputed per cell, in double), as allocated by the first
    /// likelihood MRPT computes with its default options (the likelihood field, cache on).
    std::size_t likelihood_cache_bytes = 0;
    /// Its .gridmap.gz: the map serialised as MRPT archives it, gzipped at level 1, the default
    /// of the CFileGZOutputStream MRPT's tools save grids with (done in memory here).
    std::size_t file_bytes = 0;
};

/// A COccupancyGridMap2D at `resolution`, sized first to `box` (it grows as MRPT sees fit; a
/// box narrower than a cell, such as all samples on a line, is widened to one cell each way,
/// since MRPT needs xmax > xmin in float),
/// with every scan inserted as a CObservation2DRangeScan at its robot pose; beams beyond
/// `max_range` and no-return beams clear their first max_range metres (maxDistanceInsertion,
/// considerInvalidRangesAsFreeSpace), as the counting model does; then the likelihood of the
/// first scan, which allocates the likelihood cache a particle filter uses.
MrptGridMemory mrpt_grid_memory(const samplemap::ScanLog& log, const samplemap::BoundingBox& box,
                                double resolution, double max_range);

/// Voxels a side that an OcTree's 16-bit keys address, less a few for the recentring's rounding
/// and the tally's border: octree_memory() centres the scans, so a reach up to this many
/// voxels wide fits wherever the log lies.
constexpr double kOctreeKeySpan = 65536 - 8;

struct OctreeMemory {
    std::size_t memory_bytes = 0;  ///< OcTree::memoryUsage()
    std::size_t nodes = 0;         ///< OcTree::size()
    std::size_t file_bytes = 0;    ///< its .bt file (writeBinary: maximum likelihood, pruned)
};

/// An OcTree at `resolution` with every scan inserted as a point cloud in the plane z = 0
/// from the sensor's position, the log moved first by a whole number of voxels so that the
/// sensors' box is centred on the origin (OctoMap's keys reach only kOctreeKeySpan / 2 voxels
/// from it, and its memory then does not depend on where the log lies), as insertPointCloud(cloud,
/// origin, maxrange = max_range) inserts it: end-points within max_range are hits, longer and
/// no-return beams clear their first max_range metres. The updates are tallied per voxel first
/// (OctoMap's own ray keys, hit and miss log-odds and clamping) and the tree set from the result,
/// the same tree in a tenth of the time; it needs 8 B per cell of a window reaching max_range
/// around every sensor position for the tally.
OctreeMemory octree_memory(const samplemap::ScanLog& log, double resolution, double max_range);

}  // namespace rawlog_reducer
