#include "samplemap/geometry/point_grid.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace samplemap {
namespace {

/// Relative size of the rounding tolerance in slack(): far above the few ulps that the cell
/// arithmetic and the distance computation can lose, far below anything geometric.
constexpr double kRelativeSlack = 1e-12;

/// Cells needed to cover an extent starting at a cell boundary.
double cells_along(double extent, double cell_size) {
    return std::floor(extent / cell_size) + 1.0;
}

/// The cell of coordinate u (in cells from the origin), clamped to [0, n); NaN maps to 0.
int clamp_cell(double u, int n) {
    if (!(u >= 0.0)) return 0;
    if (u >= n - 1) return n - 1;
    return static_cast<int>(u);
}

/// Axis distance from c to the interval [lo, hi]; zero inside.
double gap(double c, double lo, double hi) {
    return std::max({0.0, lo - c, c - hi});
}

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
        const double cells = cells_along(extent.x(), s) * cells_along(extent.y(), s);
        if (cells <= cap) break;
        s *= std::max(1.01, std::sqrt(cells / cap));
    }
    cell_size_ = s;
    inv_cell_size_ = 1.0 / s;
    origin_ = lo;
    scale_ = lo.cwiseAbs().maxCoeff() + hi.cwiseAbs().maxCoeff() + s;
    nx_ = static_cast<int>(cells_along(extent.x(), s));
    ny_ = static_cast<int>(cells_along(extent.y(), s));

    // Counting sort by cell; stable, so each cell lists its points by increasing index.
    std::vector<std::uint32_t> cell_of(points.size());
    cell_start_.assign(cell_count() + 1, 0);
    for (std::size_t i = 0; i < points.size(); ++i) {
        const Eigen::Vector2d u = (points[i] - origin_) * inv_cell_size_;
        const std::size_t c =
            static_cast<std::size_t>(clamp_cell(u.y(), ny_)) * nx_ + clamp_cell(u.x(), nx_);
        cell_of[i] = static_cast<std::uint32_t>(c);
        ++cell_start_[c + 1];
    }
    for (std::size_t c = 0; c < cell_count(); ++c)
        cell_start_[c + 1] += cell_start_[c];
    std::vector<std::uint32_t> next(cell_start_.begin(), cell_start_.end() - 1);
    xs_.resize(points.size());
    ys_.resize(points.size());
    index_.resize(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) {
        const std::uint32_t k = next[cell_of[i]]++;
        xs_[k] = points[i].x();
        ys_[k] = points[i].y();
        index_[k] = static_cast<std::uint32_t>(i);
    }
}

double PointGrid::slack(const Eigen::Vector2d& q, double reach) const {
    return kRelativeSlack * (scale_ + std::abs(q.x()) + std::abs(q.y()) + reach);
}

PointGrid::CellBox PointGrid::cells_within(const Eigen::Vector2d& q, double radius) const {
    constexpr CellBox kNoCells{0, -1, 0, -1};
    if (!(radius >= 0.0)) return kNoCells;
    const double reach = radius + slack(q, radius);
    // Floors in double first: q may be far enough away that the cell numbers overflow an int.
    const Eigen::Vector2d lo = ((q.array() - reach).matrix() - origin_) * inv_cell_size_;
    const Eigen::Vector2d hi = ((q.array() + reach).matrix() - origin_) * inv_cell_size_;
    const double x0 = std::floor(lo.x()), x1 = std::floor(hi.x());
    const double y0 = std::floor(lo.y()), y1 = std::floor(hi.y());
    // Written so that NaN lands in the empty case.
    if (!(x0 <= nx_ - 1 && x1 >= 0.0 && y0 <= ny_ - 1 && y1 >= 0.0)) return kNoCells;
    return {x0 < 0.0 ? 0 : static_cast<int>(x0), x1 > nx_ - 1 ? nx_ - 1 : static_cast<int>(x1),
            y0 < 0.0 ? 0 : static_cast<int>(y0), y1 > ny_ - 1 ? ny_ - 1 : static_cast<int>(y1)};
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
    const std::size_t row = static_cast<std::size_t>(y) * nx_;
    const std::uint32_t end = cell_start_[row + x1 + 1];
    for (std::uint32_t k = cell_start_[row + x0]; k < end; ++k) {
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
    // Rings of cells around q's cell, clamped into the grid when q lies outside. After ring r
    // every unvisited point lies in one of four blocks: left or right of the visited square
    // (spanning the grid's height), or below or above it (spanning the square's columns, which
    // reach the grid's edge on q's side). Once the nearest block is farther than the best
    // point, no unvisited point can be closer. Equality keeps searching, so that ties resolve
    // to the lowest index whatever the cell layout. Blocks are widened by the rounding
    // tolerance so that the bound stays a lower bound.
    const Eigen::Vector2d u = (q - origin_) * inv_cell_size_;
    const int cx = clamp_cell(u.x(), nx_), cy = clamp_cell(u.y(), ny_);
    const double tol = slack(q, 0.0);
    const double s = cell_size_;
    // Distance from q to the grid's extent along each axis, zero inside it.
    const double gx = gap(q.x(), origin_.x() - tol, origin_.x() + nx_ * s + tol);
    const double gy = gap(q.y(), origin_.y() - tol, origin_.y() + ny_ * s + tol);
    constexpr double kInf = std::numeric_limits<double>::infinity();
    for (int r = 0;; ++r) {
        const int x0 = std::max(cx - r, 0), x1 = std::min(cx + r, nx_ - 1);
        if (cy - r >= 0) scan_row(q, cy - r, x0, x1, best);
        if (r > 0 && cy + r < ny_) scan_row(q, cy + r, x0, x1, best);
        // The ring's columns, when inside the grid (else a tall grid would cost r per ring).
        if (r > 0 && (cx - r >= 0 || cx + r < nx_)) {
            for (int y = std::max(cy - r + 1, 0); y <= std::min(cy + r - 1, ny_ - 1); ++y) {
                if (cx - r >= 0) scan_row(q, y, cx - r, cx - r, best);
                if (cx + r < nx_) scan_row(q, y, cx + r, cx + r, best);
            }
        }
        const auto beyond = [](double d) { return d > 0.0 ? d * d : 0.0; };
        const double left = cx - r > 0 ? beyond(q.x() - (origin_.x() + (cx - r) * s) - tol) : kInf;
        const double right =
            cx + r + 1 < nx_ ? beyond(origin_.x() + (cx + r + 1) * s - tol - q.x()) : kInf;
        const double below = cy - r > 0 ? beyond(q.y() - (origin_.y() + (cy - r) * s) - tol) : kInf;
        const double above =
            cy + r + 1 < ny_ ? beyond(origin_.y() + (cy + r + 1) * s - tol - q.y()) : kInf;
        const double bound =
            std::min(std::min(left, right) + gy * gy, std::min(below, above) + gx * gx);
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
