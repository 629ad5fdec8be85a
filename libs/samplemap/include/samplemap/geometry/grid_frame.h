// The square grid the cell-based reducers lay over the samples (Alg. 3.1, 3.2): its cell size
// and where it is anchored.
#pragma once

#include <Eigen/Core>
#include <cmath>

#include "samplemap/defaults.h"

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

}  // namespace samplemap
