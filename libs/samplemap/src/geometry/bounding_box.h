// The extent of a point set, and a grid cell size matched to its density: the sizing rule the
// spatial indices share.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Core>

namespace samplemap {

struct BoundingBox {
    Eigen::Vector2d lo = Eigen::Vector2d::Zero(), hi = Eigen::Vector2d::Zero();
    Eigen::Vector2d extent() const { return hi - lo; }
};

/// The smallest axis-aligned box holding the points (all zero for an empty set).
inline BoundingBox bounding_box(const std::vector<Eigen::Vector2d>& points) {
    BoundingBox box;
    if (points.empty()) return box;
    box.lo = box.hi = points.front();
    for (const Eigen::Vector2d& p : points) {
        box.lo = box.lo.cwiseMin(p);
        box.hi = box.hi.cwiseMax(p);
    }
    return box;
}

/// The side of square cells that would hold about `per_cell` points each if the points spread
/// evenly over their bounding box — or along its diagonal, when they are (nearly) collinear
/// and the box has little area. Positive and finite for any non-empty set.
inline double cell_size_for(const std::vector<Eigen::Vector2d>& points, double per_cell) {
    const Eigen::Vector2d extent = bounding_box(points).extent();
    const double n = static_cast<double>(std::max<std::size_t>(points.size(), 1));
    const double over_area = std::sqrt(per_cell * extent.x() * extent.y() / n);
    const double along_diagonal = per_cell * extent.norm() / n;
    const double s = std::max(over_area, along_diagonal);
    return s > 0.0 && std::isfinite(s) ? s : 1.0;
}

}  // namespace samplemap
