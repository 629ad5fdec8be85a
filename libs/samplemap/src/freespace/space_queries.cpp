#include "samplemap/freespace/space_queries.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "geometry/bounding_box.h"
#include "geometry/point_grid.h"
#include "random_draws.h"

namespace samplemap {

const char* space_state_name(SpaceState state) {
    switch (state) {
        case SpaceState::Free:
            return "free";
        case SpaceState::Occupied:
            return "occupied";
        case SpaceState::Unknown:
            return "unknown";
    }
    return "";
}

SpaceQueries::SpaceQueries(const std::vector<Eigen::Vector2d>& map_points, FreeSpace free_space)
    : grid_(std::make_unique<PointGrid>(map_points, cell_size_for(map_points, 2.0))),
      free_space_(std::move(free_space)) {}

SpaceQueries::~SpaceQueries() = default;
SpaceQueries::SpaceQueries(SpaceQueries&&) noexcept = default;
SpaceQueries& SpaceQueries::operator=(SpaceQueries&&) noexcept = default;

SpaceState SpaceQueries::state(const Eigen::Vector2d& p) const {
    if (free_space_.is_free(p)) return SpaceState::Free;
    return distance_to_nearest_point(p) <= free_space_.occupied_radius() ? SpaceState::Occupied
                                                                         : SpaceState::Unknown;
}

double SpaceQueries::distance_to_nearest_point(const Eigen::Vector2d& p) const {
    return std::sqrt(grid_->nearest(p).squared_distance);
}

std::vector<std::uint64_t> SpaceQueries::clear_free_cells(double clearance) const {
    if (!(clearance >= 0.0) || !std::isfinite(clearance))
        throw std::invalid_argument("a clearance must be a finite distance of at least 0");
    const GridFrame& frame = free_space_.frame();
    std::vector<std::uint64_t> clear;
    for (std::uint64_t i = 0; i < free_space_.free_cells(); ++i) {
        const Eigen::Vector2i c = free_space_.free_cell(i) + free_space_.first_cell();
        const Eigen::Vector2d centre =
            frame.origin + (c.cast<double>() + Eigen::Vector2d(0.5, 0.5)) * frame.resolution;
        // No clearance keeps every free cell without asking the point index.
        if (clearance == 0.0 || distance_to_nearest_point(centre) >= clearance) clear.push_back(i);
    }
    return clear;
}

std::vector<Pose2> SpaceQueries::draw_free_poses(std::size_t n, std::uint64_t seed,
                                                 double clearance) const {
    std::vector<Pose2> poses;
    if (n == 0) return poses;
    const std::vector<std::uint64_t> cells = clear_free_cells(clearance);
    if (cells.empty()) throw std::invalid_argument("the map has no free space to draw poses from");
    Random random(seed);
    const GridFrame& frame = free_space_.frame();
    poses.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
        const Eigen::Vector2i c =
            free_space_.free_cell(cells[random.below(cells.size())]) + free_space_.first_cell();
        const double x = frame.origin.x() + (c.x() + random.unit()) * frame.resolution;
        const double y = frame.origin.y() + (c.y() + random.unit()) * frame.resolution;
        poses.push_back({x, y, -M_PI + 2 * M_PI * random.unit()});
    }
    return poses;
}

}  // namespace samplemap
