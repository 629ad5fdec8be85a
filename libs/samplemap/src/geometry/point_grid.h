// A uniform bucket grid over a fixed set of 2-D points: exact nearest-neighbour and radius
// queries, the search structure behind the evaluation (Ch. 2), the reducers and the optimisers.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include "geometry/cell_bucketing.h"

namespace samplemap {

/// Dense grid of square cells in CSR layout: the points are copied into cell order (row-major
/// cells, and within a cell by increasing index), and cell c holds the points
/// [cell_start[c], cell_start[c + 1]). A row of adjacent cells is therefore one contiguous run
/// of memory, which is what the queries scan.
///
/// The grid owns a copy of the points, so it does not depend on the vector it was built from;
/// queries are const and may run concurrently.
/// The cell size is a performance knob only: every query answers exactly, whatever it is.
/// To bound memory when a few far-away points stretch the bounding box, the grid never has
/// more than max(kMinCellCap, kCellsPerPoint · n) cells; it grows the cell size until it fits.
class PointGrid {
  public:
    static constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();
    static constexpr std::size_t kMinCellCap = std::size_t{1} << 16;
    static constexpr std::size_t kCellsPerPoint = 8;

    struct Neighbour {
        std::size_t index = kNone;  ///< index into the points the grid was built from
        double squared_distance = std::numeric_limits<double>::infinity();
    };

    /// Throws std::invalid_argument if cell_size is not finite and positive or a point is not
    /// finite, std::length_error for 2^32 points or more. An empty set is allowed.
    PointGrid(const std::vector<Eigen::Vector2d>& points, double cell_size);

    std::size_t size() const { return index_.size(); }
    bool empty() const { return index_.empty(); }
    /// The cell size in use: the requested one, or larger if the cell cap required it.
    double cell_size() const { return cells_.cell_size(); }
    std::size_t cell_count() const { return cells_.cell_count(); }
    /// Heap bytes the grid holds: its offsets, coordinates and indices (capacity, not size).
    std::size_t heap_bytes() const;

    /// The point nearest to q, exact; of equidistant points the one with the lowest index.
    /// q may lie anywhere, also far outside the points' bounding box. On an empty grid returns
    /// {kNone, +inf}.
    Neighbour nearest(const Eigen::Vector2d& q) const;

    /// The two points nearest to q, nearest first, with the same tie rule; the second is
    /// {kNone, +inf} when the grid holds fewer than two points.
    std::pair<Neighbour, Neighbour> nearest_two(const Eigen::Vector2d& q) const;

    /// Calls f(index, squared_distance) for every point with squared distance <= radius², in
    /// cell order (not index order). A negative or NaN radius matches nothing.
    template <class F>
    void for_each_within(const Eigen::Vector2d& q, double radius, F&& f) const {
        const double r2 = radius * radius;
        for_each_candidate(q, radius, [&](std::size_t index, double d2) {
            if (d2 <= r2) f(index, d2);
        });
    }

    /// Calls f(index, squared_distance) for every point in the cells that can hold points
    /// within radius of q: a superset of for_each_within(), in cell order, without its
    /// per-point test, for callers that filter by themselves or can use the extra points.
    template <class F>
    void for_each_candidate(const Eigen::Vector2d& q, double radius, F&& f) const {
        for_each_candidate_point(q, radius, [&](std::size_t index, double x, double y) {
            const double dx = x - q.x(), dy = y - q.y();
            f(index, dx * dx + dy * dy);
        });
    }

    /// Calls f(index, x, y) for the points of for_each_candidate(), in the same order, with
    /// their coordinates instead of their distance.
    template <class F>
    void for_each_candidate_point(const Eigen::Vector2d& q, double radius, F&& f) const {
        const CellBox box = cells_within(q, radius);
        for (int y = box.y0; y <= box.y1; ++y) {
            const std::uint32_t end = cell_start_[cells_.key(box.x1, y) + 1];
            for (std::uint32_t k = cell_start_[cells_.key(box.x0, y)]; k < end; ++k)
                f(static_cast<std::size_t>(index_[k]), xs_[k], ys_[k]);
        }
    }

  private:
    /// The cells that can hold a point within radius of q, clipped to the grid.
    CellBox cells_within(const Eigen::Vector2d& q, double radius) const;
    /// Tolerance, in metres, for rounding in the cell arithmetic around q and `reach` metres
    /// beyond: cell ranges are widened by it so that no point is missed for the last bit.
    double slack(const Eigen::Vector2d& q, double reach) const;
    /// Offers the points of cells [x0, x1] of row y to `best` (see search_rings).
    template <class Best>
    void scan_row(const Eigen::Vector2d& q, int y, int x0, int x1, Best& best) const;
    /// Rings of cells around q until no unvisited point can beat best.worst().
    template <class Best>
    void search_rings(const Eigen::Vector2d& q, Best& best) const;

    CellGrid cells_;      ///< from the lower-left corner of the points' bounding box
    double scale_ = 0.0;  ///< magnitude of the grid's coordinates, for slack()
    std::vector<std::uint32_t> cell_start_;  ///< nx·ny + 1 offsets into xs_, ys_, index_
    std::vector<double> xs_, ys_;            ///< the points' coordinates, in cell order
    std::vector<std::uint32_t> index_;       ///< their indices in the input, in cell order
};

}  // namespace samplemap
