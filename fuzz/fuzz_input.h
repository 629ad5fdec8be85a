// What every fuzz target shares: the input as bytes, and the one outcome a reader may have
// besides success, a samplemap::InputError (anything else escaping is a finding).
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "geometry/bounding_box.h"
#include "geometry/point_grid.h"
#include "io/scan_checks.h"

namespace samplemap::fuzz {

inline std::string bytes_of(const std::uint8_t* data, std::size_t size) {
    return std::string(reinterpret_cast<const char*>(data), size);
}

/// Aborts unless every point a map reader accepted lies within the readers' coordinate bound
/// and the points can be indexed as `evaluate` indexes them (a throw here is a finding too).
inline void check_map_points(const std::vector<Eigen::Vector2d>& points) {
    for (const Eigen::Vector2d& p : points)
        if (!point_problem(p.x(), p.y()).empty()) std::abort();
    if (!points.empty()) PointGrid(points, cell_size_for(points, 4));
}

}  // namespace samplemap::fuzz
