#include "geometry/point_grid.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace samplemap {
namespace {

/// Relative size of the rounding tolerance in slack(): far above the few ulps that the cell
/// arithmetic and the distance computation can lose, far below anything geometric.
constexpr double kRelativeSlack = 1e-12;

}  // namespace

PointGrid::PointGrid(const std::vector<Eigen::Vector2d>& points, double cell_size) {
    if (!(std::isfinite(cell_size) && cell_size > 0.0))
        throw std::invalid_argument("PointGrid: cell size must be finite and positive");
    if (points.size() >= std::numeric_limits<std::uint32_t>::max())
        throw std::length_error("PointGrid: too many points");

    Eigen::Vector2d lo = Eigen::Vector2d::Zero(), hi = Eigen::Vector2d::Zero();
    if (!points.empty()) lo = hi = points.front();
    for (const Eigen::Vector2d& p : points) {
        if (!p.allFinite()) throw std::invalid_argument("PointGrid: point is not finite");
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
    }
    const Eigen::Vector2d extent = hi - lo;
    if (!extent.allFinite()) throw std::invalid_argument("PointGrid: coordinates too large");

    // Memory cap: start no finer than extent / cap along either axis (so the cell counts stay
    // finite), then grow until the product fits.
    const double cap = static_cast<double>(std::max(kMinCellCap, kCellsPerPoint * points.size()));
    double s = std::max(cell_size, extent.maxCoeff() / cap);
    for (;;) {
        const double cells =
            CellGrid::cells_along(extent.x(), s) * CellGrid::cells_along(extent.y(), s);
        if (cells <= cap) break;
        s *= std::max(1.01, std::sqrt(cells / cap));
    }
    cells_ = CellGrid(lo, s, static_cast<int>(CellGrid::cells_along(extent.x(), s)),
                      static_cast<int>(CellGrid::cells_along(extent.y(), s)));
    scale_ = lo.cwiseAbs().maxCoeff() + hi.cwiseAbs().maxCoeff() + s;

    // Stable, so each cell lists its points by increasing index.
    BucketTable table = BucketTable::of_points(cells_, points);
    cell_start_ = std::move(table.start);
    index_ = std::move(table.items);
    xs_.resize(points.size());
    ys_.resize(points.size());
    for (std::size_t k = 0; k < points.size(); ++k) {
        xs_[k] = points[index_[k]].x();
        ys_[k] = points[index_[k]].y();
    }
}

double PointGrid::slack(const Eigen::Vector2d& q, double reach) const {
    return kRelativeSlack * (scale_ + std::abs(q.x()) + std::abs(q.y()) + reach);
}

CellBox PointGrid::cells_within(const Eigen::Vector2d& q, double radius) const {
    if (!(radius >= 0.0)) return {0, -1, 0, -1};
    return cells_.cells_within(q, radius + slack(q, radius));
}

namespace {

/// Whether a beats b: nearer, or as near with the lower index.
bool closer(const PointGrid::Neighbour& a, const PointGrid::Neighbour& b) {
    return a.squared_distance < b.squared_distance ||
           (a.squared_distance == b.squared_distance && a.index < b.index);
}

/// The nearest point seen so far.
struct BestOne {
    PointGrid::Neighbour first;
    void offer(const PointGrid::Neighbour& n) {
        if (closer(n, first)) first = n;
    }
    double worst() const { return first.squared_distance; }
};

/// The two nearest points seen so far, nearest first.
struct BestTwo {
    PointGrid::Neighbour first, second;
    void offer(const PointGrid::Neighbour& n) {
        if (closer(n, first)) {
            second = first;
            first = n;
        } else if (closer(n, second)) {
            second = n;
        }
    }
    double worst() const { return second.squared_distance; }
};

}  // namespace

template <class Best>
void PointGrid::scan_row(const Eigen::Vector2d& q, int y, int x0, int x1, Best& best) const {
    const std::uint32_t end = cell_start_[cells_.key(x1, y) + 1];
    for (std::uint32_t k = cell_start_[cells_.key(x0, y)]; k < end; ++k) {
        const double dx = xs_[k] - q.x(), dy = ys_[k] - q.y();
        const double d2 = dx * dx + dy * dy;
        if (d2 <= best.worst()) best.offer({index_[k], d2});
    }
}

PointGrid::Neighbour PointGrid::nearest(const Eigen::Vector2d& q) const {
    BestOne best;
    if (!empty() && q.allFinite()) search_rings(q, best);
    return best.first;
}

std::pair<PointGrid::Neighbour, PointGrid::Neighbour> PointGrid::nearest_two(
    const Eigen::Vector2d& q) const {
    BestTwo best;
    if (!empty() && q.allFinite()) search_rings(q, best);
    return {best.first, best.second};
}

template <class Best>
void PointGrid::search_rings(const Eigen::Vector2d& q, Best& best) const {
    // Rings of cells around q's cell, clamped into the grid when q lies outside, until the
    // nearest unvisited cell is farther than the best point. Equality keeps searching, so that
    // ties resolve to the lowest index whatever the cell layout.
    const Eigen::Vector2i c = cells_.cell_of(q);
    const int nx = cells_.nx(), ny = cells_.ny();
    const OutsideBound outside(cells_, q, slack(q, 0.0));
    for (int r = 0;; ++r) {
        for_each_ring_run(c.x(), c.y(), r, nx, ny,
                          [&](int y, int x0, int x1) { scan_row(q, y, x0, x1, best); });
        const double bound = outside.squared(ring_box(c.x(), c.y(), r, nx, ny));
        // Once everything is visited the bound is +inf (and best.worst() may be too).
        if (bound > best.worst() || std::isinf(bound)) return;
    }
}

std::size_t PointGrid::heap_bytes() const {
    return cell_start_.capacity() * sizeof(std::uint32_t) +
           (xs_.capacity() + ys_.capacity()) * sizeof(double) +
           index_.capacity() * sizeof(std::uint32_t);
}

}  // namespace samplemap
