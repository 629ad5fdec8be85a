#include "samplemap/mrpt/occupancy_grid.h"

#include <mrpt/io/CMemoryStream.h>
#include <mrpt/serialization/CArchive.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "geometry/bounding_box.h"
#include "io/gzip.h"
#include "samplemap/freespace/space_queries.h"

namespace samplemap::mrpt_adapter {

mrpt::maps::COccupancyGridMap2D occupancy_grid(const std::vector<Eigen::Vector2d>& points,
                                               const FreeSpace& free_space, double resolution) {
    if (!(resolution > 0) || !std::isfinite(resolution))
        throw std::invalid_argument("an occupancy grid needs a finite, positive resolution");
    // The extent: the free space's grid and the points.
    BoundingBox box = bounding_box(points);
    const GridFrame& frame = free_space.frame();
    if (free_space.cells().x() > 0) {
        const Eigen::Vector2d lo =
            frame.origin + free_space.first_cell().cast<double>() * frame.resolution;
        const Eigen::Vector2d hi = lo + free_space.cells().cast<double>() * frame.resolution;
        box.lo = points.empty() ? lo : box.lo.cwiseMin(lo);
        box.hi = points.empty() ? hi : box.hi.cwiseMax(hi);
    }
    const Eigen::Vector2d lo = (box.lo / resolution).array().floor() * resolution;
    const Eigen::Vector2d cells = ((box.hi - lo) / resolution).array().floor() + 1;
    if (cells.x() * cells.y() > static_cast<double>(FreeSpace::kMaxCells))
        throw std::length_error("an occupancy grid of " + std::to_string(resolution) +
                                " m over the map would exceed 2^28 cells");
    const int nx = static_cast<int>(cells.x()), ny = static_cast<int>(cells.y());
    mrpt::maps::COccupancyGridMap2D grid;
    grid.setSize(static_cast<float>(lo.x()), static_cast<float>(lo.x() + nx * resolution),
                 static_cast<float>(lo.y()), static_cast<float>(lo.y() + ny * resolution),
                 static_cast<float>(resolution), 0.5f);
    const SpaceQueries queries(points, free_space);
    // A cell holding a map point is occupied whatever the occupied radius.
    const double occupied = std::max(free_space.occupied_radius(), resolution * std::sqrt(0.5));
    const int gx = static_cast<int>(grid.getSizeX()), gy = static_cast<int>(grid.getSizeY());
    for (int y = 0; y < gy; ++y)
        for (int x = 0; x < gx; ++x) {
            const Eigen::Vector2d centre(grid.idx2x(x), grid.idx2y(y));
            if (queries.state(centre) == SpaceState::Free)
                grid.setCell(x, y, 1.0f);
            else if (queries.distance_to_nearest_point(centre) <= occupied)
                grid.setCell(x, y, 0.0f);
        }
    return grid;
}

std::string gridmap_file_bytes(const mrpt::maps::COccupancyGridMap2D& grid) {
    mrpt::io::CMemoryStream stream;
    mrpt::serialization::archiveFrom(stream) << grid;
    const std::string archive(static_cast<const char*>(stream.getRawBufferData()),
                              static_cast<std::size_t>(stream.getTotalBytesCount()));
    // Level 1: the default of CFileGZOutputStream, with which MRPT's tools save grids.
    return gzip_compress(archive, 1);
}

}  // namespace samplemap::mrpt_adapter
