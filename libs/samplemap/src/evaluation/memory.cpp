#include "evaluation/memory.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace samplemap {

GridCells grid_cells(const BoundingBox& box, double resolution) {
    if (!(std::isfinite(resolution) && resolution > 0.0))
        throw std::invalid_argument("grid resolution must be finite and positive");
    const Eigen::Vector2d extent = box.extent();
    const double x = std::floor(extent.x() / resolution) + 1.0;
    const double y = std::floor(extent.y() / resolution) + 1.0;
    if (!(x * y <= static_cast<double>(kMaxGridCells)))
        throw std::length_error("a grid of " + std::to_string(resolution) +
                                " m cells over the data would exceed 2^28 cells");
    return {static_cast<std::uint64_t>(x), static_cast<std::uint64_t>(y)};
}

Crossover smaller_from(const std::vector<double>& resolutions,
                       const std::vector<double>& grid_bytes, double map_bytes) {
    if (resolutions.empty() || resolutions.size() != grid_bytes.size())
        throw std::invalid_argument("smaller_from: one memory figure per resolution");
    if (!(map_bytes > 0.0)) throw std::invalid_argument("smaller_from: map bytes must be > 0");
    for (std::size_t i = 0; i < resolutions.size(); ++i) {
        if (!(resolutions[i] > 0.0 && grid_bytes[i] > 0.0))
            throw std::invalid_argument("smaller_from: resolutions and bytes must be > 0");
        if (i > 0 && !(resolutions[i] > resolutions[i - 1]))
            throw std::invalid_argument("smaller_from: resolutions must ascend");
    }
    if (grid_bytes.front() < map_bytes) return {Crossover::Kind::Always, resolutions.front()};
    for (std::size_t i = 0; i + 1 < resolutions.size(); ++i) {
        if (!(grid_bytes[i + 1] < map_bytes)) continue;
        // Here grid_bytes[i] >= map_bytes > grid_bytes[i + 1], so t lies in [0, 1).
        const double t =
            std::log(map_bytes / grid_bytes[i]) / std::log(grid_bytes[i + 1] / grid_bytes[i]);
        return {Crossover::Kind::Between,
                resolutions[i] * std::pow(resolutions[i + 1] / resolutions[i], t)};
    }
    return {Crossover::Kind::Never, 0.0};
}

}  // namespace samplemap
