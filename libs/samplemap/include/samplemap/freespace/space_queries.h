// Queries on a sample-based map with its free space: what a point is (free, occupied, unknown),
// how far the nearest map point lies, and poses drawn uniformly over free space (the uniform
// start of a global localisation).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <vector>

#include "samplemap/freespace/free_space.h"
#include "samplemap/types.h"

namespace samplemap {

class PointGrid;

enum class SpaceState : std::uint8_t {
    Unknown,   ///< no beam crossed it and no map point is near
    Free,      ///< in a free cell of the free space
    Occupied,  ///< not free, within the free space's occupied radius of a map point
};

const char* space_state_name(SpaceState state);

class SpaceQueries {
  public:
    /// Copies the points into a spatial index and the free space.
    SpaceQueries(const std::vector<Eigen::Vector2d>& map_points, FreeSpace free_space);
    ~SpaceQueries();
    SpaceQueries(SpaceQueries&&) noexcept;
    SpaceQueries& operator=(SpaceQueries&&) noexcept;

    const FreeSpace& free_space() const { return free_space_; }

    /// Free space first: a point in a free cell is free even beside a map point.
    SpaceState state(const Eigen::Vector2d& p) const;
    /// Distance to the nearest map point; +inf for a map without points.
    double distance_to_nearest_point(const Eigen::Vector2d& p) const;
    /// The free cells (their free_cell() indices, ascending) whose centre lies at least
    /// `clearance` from every map point: where a robot of that radius can stand. A cell that one
    /// beam crossed beside a wall is free but not clear.
    std::vector<std::uint64_t> clear_free_cells(double clearance) const;
    /// `n` poses uniform over the clear free cells' area (a cell of clear_free_cells(clearance)
    /// chosen uniformly, a point uniform in it) with headings uniform in [-pi, pi); the same seed
    /// gives the same poses. Throws std::invalid_argument when no cell is clear (and n > 0).
    std::vector<Pose2> draw_free_poses(std::size_t n, std::uint64_t seed,
                                       double clearance = 0.0) const;

  private:
    std::unique_ptr<PointGrid> grid_;
    FreeSpace free_space_;
};

}  // namespace samplemap
