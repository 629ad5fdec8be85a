// Uniform square cells over the plane and items bucketed by cell: the one piece of cell
// arithmetic behind every spatial index of the library (PointGrid, the annealer's model grid,
// incremental clustering, farthest-point sampling, grid and occupancy grid sampling), so that
// they agree on which cell a point falls in and how a neighbourhood of cells is walked.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

namespace samplemap {

/// An inclusive range of cells; empty when x0 > x1 or y0 > y1.
struct CellBox {
    int x0, x1, y0, y1;
};

/// nx × ny square cells of side s from `origin`: cell (x, y) covers
/// origin + [x·s, (x+1)·s) × [y·s, (y+1)·s), and has the row-major key y·nx + x. Coordinates
/// are taken to cells by multiplying with 1/s, the same for bucketing and for queries, so a
/// point and a query around it agree on cells to the last bit.
class CellGrid {
  public:
    CellGrid() = default;
    CellGrid(const Eigen::Vector2d& origin, double cell_size, int nx, int ny)
        : origin_(origin),
          cell_size_(cell_size),
          inv_cell_size_(1.0 / cell_size),
          nx_(nx),
          ny_(ny) {}

    /// Cells needed to cover an extent that starts at a cell boundary.
    static double cells_along(double extent, double cell_size) {
        return std::floor(extent / cell_size) + 1.0;
    }
    /// The cell of coordinate u (in cells from the origin) on an axis of n cells, clamped to
    /// [0, n); NaN maps to 0.
    static int clamp_cell(double u, int n) {
        if (!(u >= 0.0)) return 0;
        if (u >= n - 1) return n - 1;
        return static_cast<int>(u);
    }

    const Eigen::Vector2d& origin() const { return origin_; }
    double cell_size() const { return cell_size_; }
    int nx() const { return nx_; }
    int ny() const { return ny_; }
    std::size_t cell_count() const { return static_cast<std::size_t>(nx_) * ny_; }

    std::size_t key(int x, int y) const { return static_cast<std::size_t>(y) * nx_ + x; }
    /// The cell p falls in, clamped into the grid.
    Eigen::Vector2i cell_of(const Eigen::Vector2d& p) const {
        const Eigen::Vector2d u = (p - origin_) * inv_cell_size_;
        return {clamp_cell(u.x(), nx_), clamp_cell(u.y(), ny_)};
    }
    std::size_t key_of(const Eigen::Vector2d& p) const {
        const Eigen::Vector2i c = cell_of(p);
        return key(c.x(), c.y());
    }

    /// The cells that meet the square of half-side `reach` >= 0 around q, clipped to the grid;
    /// empty if it misses the grid or q is NaN.
    CellBox cells_within(const Eigen::Vector2d& q, double reach) const {
        constexpr CellBox kNoCells{0, -1, 0, -1};
        // Floors in double first: q may be far enough away that the cell numbers overflow an
        // int.
        const Eigen::Vector2d lo = ((q.array() - reach).matrix() - origin_) * inv_cell_size_;
        const Eigen::Vector2d hi = ((q.array() + reach).matrix() - origin_) * inv_cell_size_;
        const double x0 = std::floor(lo.x()), x1 = std::floor(hi.x());
        const double y0 = std::floor(lo.y()), y1 = std::floor(hi.y());
        // Written so that NaN lands in the empty case.
        if (!(x0 <= nx_ - 1 && x1 >= 0.0 && y0 <= ny_ - 1 && y1 >= 0.0)) return kNoCells;
        return {x0 < 0.0 ? 0 : static_cast<int>(x0), x1 > nx_ - 1 ? nx_ - 1 : static_cast<int>(x1),
                y0 < 0.0 ? 0 : static_cast<int>(y0), y1 > ny_ - 1 ? ny_ - 1 : static_cast<int>(y1)};
    }

  private:
    Eigen::Vector2d origin_ = Eigen::Vector2d::Zero();
    double cell_size_ = 1.0, inv_cell_size_ = 1.0;
    int nx_ = 1, ny_ = 1;
};

/// The cells (or blocks of cells) of an nx × ny grid at Chebyshev distance at most r from
/// (cx, cy), clipped to the grid.
inline CellBox ring_box(int cx, int cy, int r, int nx, int ny) {
    return {std::max(cx - r, 0), std::min(cx + r, nx - 1), std::max(cy - r, 0),
            std::min(cy + r, ny - 1)};
}

/// Calls f(y, x0, x1) for the runs of cells at Chebyshev distance exactly r from (cx, cy) in
/// an nx × ny grid, clipped to it: the lower row, the upper row, then the two side columns
/// row by row. Ring 0 is the cell itself. A row's run is one stretch of memory in a row-major
/// bucket table, which is why rings come as runs.
template <class F>
void for_each_ring_run(int cx, int cy, int r, int nx, int ny, F&& f) {
    const int x0 = std::max(cx - r, 0), x1 = std::min(cx + r, nx - 1);
    if (cy - r >= 0) f(cy - r, x0, x1);
    if (r == 0) return;
    if (cy + r < ny) f(cy + r, x0, x1);
    // The side columns, when inside the grid (else a tall grid would cost r per ring).
    if (cx - r < 0 && cx + r >= nx) return;
    for (int y = std::max(cy - r + 1, 0); y <= std::min(cy + r - 1, ny - 1); ++y) {
        if (cx - r >= 0) f(y, cx - r, cx - r);
        if (cx + r < nx) f(y, cx + r, cx + r);
    }
}

/// A lower bound on the squared distance from q to any point of the grid's cells outside a
/// box of cells: what lets a ring search stop. q may lie outside the grid. `tol` (metres)
/// absorbs the rounding of the cell arithmetic, so that the bound stays a lower bound.
class OutsideBound {
  public:
    OutsideBound(const CellGrid& grid, const Eigen::Vector2d& q, double tol)
        : grid_(grid), q_(q), tol_(tol) {
        const double s = grid.cell_size();
        const Eigen::Vector2d& o = grid.origin();
        // Distance from q to the grid's extent along each axis, zero inside it.
        const auto gap = [](double c, double lo, double hi) {
            return std::max({0.0, lo - c, c - hi});
        };
        const double gx = gap(q.x(), o.x() - tol, o.x() + grid.nx() * s + tol);
        const double gy = gap(q.y(), o.y() - tol, o.y() + grid.ny() * s + tol);
        gx2_ = gx * gx;
        gy2_ = gy * gy;
    }

    /// Every unvisited cell lies in one of four blocks: left or right of the box (spanning the
    /// grid's height), or below or above it (spanning the box's columns). +inf when the box
    /// covers the grid.
    double squared(const CellBox& box) const {
        constexpr double kInf = std::numeric_limits<double>::infinity();
        const double s = grid_.cell_size();
        const Eigen::Vector2d& o = grid_.origin();
        const auto beyond = [](double d) { return d > 0.0 ? d * d : 0.0; };
        const double left = box.x0 > 0 ? beyond(q_.x() - (o.x() + box.x0 * s) - tol_) : kInf;
        const double right =
            box.x1 + 1 < grid_.nx() ? beyond(o.x() + (box.x1 + 1) * s - tol_ - q_.x()) : kInf;
        const double below = box.y0 > 0 ? beyond(q_.y() - (o.y() + box.y0 * s) - tol_) : kInf;
        const double above =
            box.y1 + 1 < grid_.ny() ? beyond(o.y() + (box.y1 + 1) * s - tol_ - q_.y()) : kInf;
        return std::min(std::min(left, right) + gy2_, std::min(below, above) + gx2_);
    }

  private:
    const CellGrid& grid_;
    Eigen::Vector2d q_;
    double tol_, gx2_ = 0.0, gy2_ = 0.0;
};

/// Items bucketed by cell in CSR layout: cell c holds items[start[c] .. start[c + 1]), by
/// increasing item number (a stable counting sort, O(items + cells)).
struct BucketTable {
    std::vector<std::uint32_t> start;  ///< cells + 1 offsets into items
    std::vector<std::uint32_t> items;

    /// key[i] < cells is the cell of item i; fewer than 2^32 items.
    template <class Key>
    static BucketTable by_key(const std::vector<Key>& key, std::size_t cells) {
        BucketTable table;
        table.start.assign(cells + 1, 0);
        for (const Key k : key)
            ++table.start[static_cast<std::size_t>(k) + 1];
        for (std::size_t c = 0; c < cells; ++c)
            table.start[c + 1] += table.start[c];
        std::vector<std::uint32_t> next(table.start.begin(), table.start.end() - 1);
        table.items.resize(key.size());
        for (std::size_t i = 0; i < key.size(); ++i)
            table.items[next[static_cast<std::size_t>(key[i])]++] = static_cast<std::uint32_t>(i);
        return table;
    }

    /// The points bucketed by the cell of `grid` they fall in (clamped into it).
    static BucketTable of_points(const CellGrid& grid, const std::vector<Eigen::Vector2d>& points) {
        std::vector<std::uint32_t> key(points.size());
        for (std::size_t i = 0; i < points.size(); ++i)
            key[i] = static_cast<std::uint32_t>(grid.key_of(points[i]));
        return by_key(key, grid.cell_count());
    }

    std::size_t cell_count() const { return start.size() - 1; }
};

/// A rectangle of integer cells from `lo`, `width` × `height`, numbered row-major: the dense
/// keys of cells that are not tied to a bounded grid of points (grid and occupancy grid
/// sampling, Alg. 3.1 and 3.2).
struct CellRange {
    Eigen::Vector2i lo = Eigen::Vector2i::Zero();
    std::uint64_t width = 0, height = 0;

    /// The cells from lo to hi, inclusive; hi >= lo.
    static CellRange spanning(const Eigen::Vector2i& lo, const Eigen::Vector2i& hi) {
        return {lo, static_cast<std::uint64_t>(hi.x() - lo.x()) + 1,
                static_cast<std::uint64_t>(hi.y() - lo.y()) + 1};
    }
    std::uint64_t size() const { return width * height; }
    /// One unsigned comparison an axis: a cell below lo wraps around to a huge offset.
    bool contains(const Eigen::Vector2i& c) const {
        return offset(c.x(), lo.x()) < width && offset(c.y(), lo.y()) < height;
    }
    /// c must be contained.
    std::uint64_t key(const Eigen::Vector2i& c) const {
        return offset(c.y(), lo.y()) * width + offset(c.x(), lo.x());
    }
    Eigen::Vector2i cell(std::uint64_t key) const {
        return lo + Eigen::Vector2i(static_cast<int>(key % width), static_cast<int>(key / width));
    }

  private:
    static std::uint64_t offset(int c, int from) {
        return static_cast<std::uint64_t>(std::int64_t{c} - from);
    }
};

}  // namespace samplemap
