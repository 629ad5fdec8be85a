// Cell keys of a world-anchored square grid: cell (i, j) covers [i·r, (i+1)·r) × [j·r, (j+1)·r).
#pragma once

#include <cmath>
#include <cstdint>

#include <Eigen/Core>

namespace samplemap {

/// The integer cell coordinates of a point (floor, so negative coordinates work).
inline Eigen::Vector2i grid_cell(const Eigen::Vector2d& p, double resolution) {
    return {static_cast<int>(std::floor(p.x() / resolution)),
            static_cast<int>(std::floor(p.y() / resolution))};
}

/// One 64-bit key per cell, for sorting or hashing cells.
inline std::uint64_t grid_key(const Eigen::Vector2d& p, double resolution) {
    const Eigen::Vector2i c = grid_cell(p, resolution);
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(c.x())) << 32) |
           static_cast<std::uint32_t>(c.y());
}

}  // namespace samplemap
