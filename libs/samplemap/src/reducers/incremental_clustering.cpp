#include "samplemap/reducers/incremental_clustering.h"

#include "samplemap/geometry/bounding_box.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

namespace samplemap {
namespace {

constexpr int kBlock = 8;      // cells per block side, for skipping empty space in nearest search
constexpr int kCellRings = 3;  // rings of cells searched before falling back to blocks
constexpr std::uint32_t kUnassigned = std::numeric_limits<std::uint32_t>::max();

// Unassigned samples bucketed by cell; each cell keeps its live members at the front of its
// slot range, so removing one is a swap within the cell (no per-sample bookkeeping, whose
// scattered accesses cost more than the distances).
class LiveGrid {
  public:
    LiveGrid(const std::vector<Eigen::Vector2d>& points, double cell) {
        const BoundingBox box = bounding_box(points);
        lo_ = box.lo;
        hi_ = box.hi;
        // Never more cells than ~4 per sample: a tiny radius over a large extent gets coarser
        // cells (still correct, only slower).
        const double n = static_cast<double>(points.size());
        cell_ = cell;
        while (((hi_ - lo_) / cell_).array().floor().cwiseMax(0.0).prod() > 4.0 * n + 64.0)
            cell_ *= 2.0;
        nx_ = static_cast<int>(std::floor((hi_.x() - lo_.x()) / cell_)) + 1;
        ny_ = static_cast<int>(std::floor((hi_.y() - lo_.y()) / cell_)) + 1;
        bx_ = (nx_ + kBlock - 1) / kBlock;
        by_ = (ny_ + kBlock - 1) / kBlock;

        const std::size_t cells = static_cast<std::size_t>(nx_) * ny_;
        start_.assign(cells + 1, 0);
        std::vector<std::uint32_t> cell_of(points.size());
        block_live_.assign(static_cast<std::size_t>(bx_) * by_, 0);
        for (std::size_t i = 0; i < points.size(); ++i) {
            const Eigen::Vector2i c = cell_of_point(points[i]);
            cell_of[i] = static_cast<std::uint32_t>(c.y() * nx_ + c.x());
            ++start_[cell_of[i] + 1];
            ++block_live_[block_of(c.x(), c.y())];
        }
        for (std::size_t c = 0; c < cells; ++c)
            start_[c + 1] += start_[c];
        live_.assign(cells, 0);
        slots_.resize(points.size());
        slot_xy_.resize(points.size());
        for (std::size_t i = 0; i < points.size(); ++i) {  // in index order within each cell
            const std::uint32_t c = cell_of[i];
            const std::uint32_t slot = start_[c] + live_[c]++;
            slots_[slot] = static_cast<SampleIndex>(i);
            slot_xy_[slot] = points[i];
        }
    }

    /// Removes every live sample within `radius` (inclusive) of q, calling absorb(i) for each;
    /// then returns the live sample nearest q (as nearest() does). The scan that absorbs also
    /// looks a radius further out, which usually proves the nearest without a search.
    template <class F>
    SampleIndex absorb_then_nearest(const Eigen::Vector2d& q, double radius, F&& absorb) {
        const double r2 = radius * radius;
        const Eigen::Vector2i a = cell_of_point(q.array() - 2 * radius);
        const Eigen::Vector2i b = cell_of_point(q.array() + 2 * radius);
        double best_d2 = std::numeric_limits<double>::infinity();
        SampleIndex best = kUnassigned;
        for (int y = a.y(); y <= b.y(); ++y)
            for (int x = a.x(); x <= b.x(); ++x) {
                const std::size_t c = static_cast<std::size_t>(y) * nx_ + x;
                // Walk backwards: a removal swaps the last live slot, already visited, in.
                for (std::uint32_t k = live_[c]; k-- > 0;) {
                    const std::uint32_t slot = start_[c] + k;
                    const double d2 = (slot_xy_[slot] - q).squaredNorm();
                    const SampleIndex i = slots_[slot];
                    if (d2 <= r2) {
                        absorb(i);
                        const std::uint32_t last = start_[c] + --live_[c];
                        std::swap(slots_[slot], slots_[last]);
                        std::swap(slot_xy_[slot], slot_xy_[last]);
                        --block_live_[block_of(x, y)];
                    } else if (d2 < best_d2 || (d2 == best_d2 && i < best)) {
                        best_d2 = d2;
                        best = i;
                    }
                }
            }
        const double outside = distance_to_outside(q, a, b);
        return best_d2 <= outside * outside ? best : nearest(q);
    }

    /// The live sample nearest q (lowest index among equally near), or kUnassigned if none.
    /// Searches rings of blocks outwards until no closer sample can exist.
    SampleIndex nearest(const Eigen::Vector2d& q) const {
        const Eigen::Vector2i qc = cell_of_point(q);
        double best_d2 = std::numeric_limits<double>::infinity();
        SampleIndex best = kUnassigned;
        // Usually the nearest unassigned sample lies just outside the cluster just absorbed:
        // a few rings of cells find it. Once rings 0..t are scanned, any other sample lies
        // outside their square, so at least `outside` away.
        for (int ring = 0; ring <= kCellRings; ++ring) {
            for_each_cell_of_ring(qc, ring, nx_, ny_, [&](int x, int y) {
                scan_cell(static_cast<std::size_t>(y) * nx_ + x, q, best_d2, best);
            });
            const double outside = distance_to_outside(q, qc.array() - ring, qc.array() + ring);
            if (best_d2 <= outside * outside) return best;
        }
        const Eigen::Vector2i qb(qc.x() / kBlock, qc.y() / kBlock);
        // Otherwise rings of blocks, skipping empty ones, until no closer sample can exist:
        // every block of ring t is at least (t − 1) block sides away from q.
        const double block_side = kBlock * cell_;
        const int max_ring = std::max({qb.x(), qb.y(), bx_ - 1 - qb.x(), by_ - 1 - qb.y()});
        for (int ring = 0; ring <= max_ring; ++ring) {
            const double bound = (ring - 1) * block_side;
            if (ring > 1 && bound * bound > best_d2) break;
            for_each_cell_of_ring(qb, ring, bx_, by_,
                                  [&](int x, int y) { scan_block(x, y, q, best_d2, best); });
        }
        return best;
    }

  private:
    std::size_t block_of(int x, int y) const {
        return static_cast<std::size_t>(y / kBlock) * bx_ + x / kBlock;
    }
    Eigen::Vector2i cell_of_point(const Eigen::Vector2d& p) const {
        const Eigen::Vector2d c = ((p - lo_) / cell_).array().floor();
        return {static_cast<int>(std::clamp(c.x(), 0.0, nx_ - 1.0)),
                static_cast<int>(std::clamp(c.y(), 0.0, ny_ - 1.0))};
    }
    // Distance from q to the nearest point of the grid outside the cells [a, b] (infinite
    // where the rectangle already reaches the border).
    double distance_to_outside(const Eigen::Vector2d& q, const Eigen::Vector2i& a,
                               const Eigen::Vector2i& b) const {
        double d = std::numeric_limits<double>::infinity();
        if (a.x() > 0) d = std::min(d, q.x() - (lo_.x() + a.x() * cell_));
        if (b.x() < nx_ - 1) d = std::min(d, lo_.x() + (b.x() + 1) * cell_ - q.x());
        if (a.y() > 0) d = std::min(d, q.y() - (lo_.y() + a.y() * cell_));
        if (b.y() < ny_ - 1) d = std::min(d, lo_.y() + (b.y() + 1) * cell_ - q.y());
        return std::max(d - 1e-9 * cell_, 0.0);  // margin for rounding in cell_of_point
    }

    // Calls f(x, y) for the cells (or blocks) at Chebyshev distance `ring` from c, clipped.
    template <class F>
    static void for_each_cell_of_ring(const Eigen::Vector2i& c, int ring, int nx, int ny, F&& f) {
        for (int y = std::max(0, c.y() - ring); y <= std::min(ny - 1, c.y() + ring); ++y) {
            const bool full_row = ring == 0 || y == c.y() - ring || y == c.y() + ring;
            if (full_row) {
                for (int x = std::max(0, c.x() - ring); x <= std::min(nx - 1, c.x() + ring); ++x)
                    f(x, y);
            } else {
                if (c.x() - ring >= 0) f(c.x() - ring, y);
                if (c.x() + ring < nx) f(c.x() + ring, y);
            }
        }
    }
    void scan_cell(std::size_t c, const Eigen::Vector2d& q, double& best_d2,
                   SampleIndex& best) const {
        for (std::uint32_t k = 0; k < live_[c]; ++k) {
            const SampleIndex i = slots_[start_[c] + k];
            const double d2 = (slot_xy_[start_[c] + k] - q).squaredNorm();
            if (d2 < best_d2 || (d2 == best_d2 && i < best)) {
                best_d2 = d2;
                best = i;
            }
        }
    }
    void scan_block(int bxi, int byi, const Eigen::Vector2d& q, double& best_d2,
                    SampleIndex& best) const {
        if (block_live_[static_cast<std::size_t>(byi) * bx_ + bxi] == 0) return;
        for (int y = byi * kBlock; y < std::min(ny_, (byi + 1) * kBlock); ++y)
            for (int x = bxi * kBlock; x < std::min(nx_, (bxi + 1) * kBlock); ++x)
                scan_cell(static_cast<std::size_t>(y) * nx_ + x, q, best_d2, best);
    }

    Eigen::Vector2d lo_, hi_;
    double cell_ = 1.0;
    int nx_ = 1, ny_ = 1, bx_ = 1, by_ = 1;
    std::vector<std::uint32_t> start_, live_, block_live_;
    std::vector<SampleIndex> slots_;
    std::vector<Eigen::Vector2d> slot_xy_;  // the samples' coordinates, in slot order
};

}  // namespace

IncrementalClusteringResult incremental_clustering(const std::vector<Eigen::Vector2d>& points,
                                                   const IncrementalClusteringOptions& options) {
    if (!(options.max_radius > 0))
        throw std::invalid_argument("incremental clustering: radius must be positive");
    const std::size_t n = points.size();
    if (options.first >= static_cast<std::int64_t>(n))
        throw std::invalid_argument("incremental clustering: first seed out of range");
    IncrementalClusteringResult result;
    result.cluster_of.assign(n, kUnassigned);
    if (n == 0) return result;

    // Cells of 2·r_max: fewest instructions in callgrind on the Radish logs (1.5–3 are within
    // a few per cent).
    LiveGrid grid(points, 2.0 * options.max_radius);
    SampleIndex seed = options.first >= 0
                           ? static_cast<SampleIndex>(options.first)
                           : static_cast<SampleIndex>(std::mt19937_64(options.seed)() % n);
    while (seed != kUnassigned) {
        const auto cluster = static_cast<std::uint32_t>(result.seeds.size());
        result.seeds.push_back(seed);
        seed = grid.absorb_then_nearest(points[seed], options.max_radius,
                                        [&](SampleIndex i) { result.cluster_of[i] = cluster; });
    }
    return result;
}

}  // namespace samplemap
