#include "reducers/incremental_clustering.h"

#include "geometry/bounding_box.h"
#include "geometry/cell_bucketing.h"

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

// Unassigned samples bucketed by cell (the shared table of cell_bucketing.h); each cell keeps
// its live members at the front of its slot range, so removing one is a swap within the cell
// (no per-sample bookkeeping, whose scattered accesses cost more than the distances).
class LiveGrid {
  public:
    LiveGrid(const std::vector<Eigen::Vector2d>& points, double cell, const MemoryBudget& memory) {
        const BoundingBox box = bounding_box(points);
        const Eigen::Vector2d extent = box.hi - box.lo;
        // Never more cells than ~4 per sample: a tiny radius over a large extent gets coarser
        // cells (still correct, only slower). Counted as the grid has them, at least one per
        // axis, so that samples on a line also get a grid along it that fits.
        const double n = static_cast<double>(points.size());
        while (CellGrid::cells_along(extent.x(), cell) * CellGrid::cells_along(extent.y(), cell) >
               4.0 * n + 64.0)
            cell *= 2.0;
        grid_ = CellGrid(box.lo, cell, static_cast<int>(CellGrid::cells_along(extent.x(), cell)),
                         static_cast<int>(CellGrid::cells_along(extent.y(), cell)));
        bx_ = (grid_.nx() + kBlock - 1) / kBlock;
        by_ = (grid_.ny() + kBlock - 1) / kBlock;
        // Per sample: its slot, its coordinates, its cell key while bucketing, its cluster and
        // at most one seed; per cell: its start and live count; per block: its live count.
        const double per_sample = 4 * sizeof(std::uint32_t) + sizeof(Eigen::Vector2d);
        memory.require(per_sample * n +
                           2 * sizeof(std::uint32_t) * static_cast<double>(grid_.cell_count()) +
                           sizeof(std::uint32_t) * static_cast<double>(bx_) * by_,
                       "the cell grid of " + std::to_string(points.size()) + " samples");

        BucketTable table = BucketTable::of_points(grid_, points);
        start_ = std::move(table.start);
        slots_ = std::move(table.items);
        live_.resize(grid_.cell_count());
        block_live_.assign(static_cast<std::size_t>(bx_) * by_, 0);
        for (int y = 0; y < grid_.ny(); ++y)
            for (int x = 0; x < grid_.nx(); ++x) {
                const std::size_t c = grid_.key(x, y);
                live_[c] = start_[c + 1] - start_[c];
                block_live_[block_of(x, y)] += live_[c];
            }
        slot_xy_.resize(points.size());
        for (std::size_t slot = 0; slot < points.size(); ++slot)
            slot_xy_[slot] = points[slots_[slot]];
    }

    /// Removes every live sample within `radius` (inclusive) of q, calling absorb(i) for each;
    /// then returns the live sample nearest q (as nearest() does). The scan that absorbs also
    /// looks a radius further out, which usually proves the nearest without a search.
    template <class F>
    SampleIndex absorb_then_nearest(const Eigen::Vector2d& q, double radius, F&& absorb) {
        const double r2 = radius * radius;
        const CellBox near = grid_.cells_within(q, 2 * radius);
        double best_d2 = std::numeric_limits<double>::infinity();
        SampleIndex best = kUnassigned;
        for (int y = near.y0; y <= near.y1; ++y)
            for (int x = near.x0; x <= near.x1; ++x) {
                const std::size_t c = grid_.key(x, y);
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
        return best_d2 <= outside(q).squared(near) ? best : nearest(q);
    }

    /// The live sample nearest q (lowest index among equally near), or kUnassigned if none.
    /// Searches rings of blocks outwards until no closer sample can exist.
    SampleIndex nearest(const Eigen::Vector2d& q) const {
        const Eigen::Vector2i qc = grid_.cell_of(q);
        const int nx = grid_.nx(), ny = grid_.ny();
        double best_d2 = std::numeric_limits<double>::infinity();
        SampleIndex best = kUnassigned;
        // Usually the nearest unassigned sample lies just outside the cluster just absorbed:
        // a few rings of cells find it. Once rings 0..t are scanned, any other sample lies
        // outside their square.
        const OutsideBound beyond = outside(q);
        for (int ring = 0; ring <= kCellRings; ++ring) {
            for_each_ring_run(qc.x(), qc.y(), ring, nx, ny, [&](int y, int x0, int x1) {
                for (int x = x0; x <= x1; ++x)
                    scan_cell(grid_.key(x, y), q, best_d2, best);
            });
            if (best_d2 <= beyond.squared(ring_box(qc.x(), qc.y(), ring, nx, ny))) return best;
        }
        const Eigen::Vector2i qb(qc.x() / kBlock, qc.y() / kBlock);
        // Otherwise rings of blocks, skipping empty ones, until no closer sample can exist:
        // every block of ring t is at least (t − 1) block sides away from q.
        const double block_side = kBlock * grid_.cell_size();
        const int max_ring = std::max({qb.x(), qb.y(), bx_ - 1 - qb.x(), by_ - 1 - qb.y()});
        for (int ring = 0; ring <= max_ring; ++ring) {
            const double bound = (ring - 1) * block_side;
            if (ring > 1 && bound * bound > best_d2) break;
            for_each_ring_run(qb.x(), qb.y(), ring, bx_, by_, [&](int y, int x0, int x1) {
                for (int x = x0; x <= x1; ++x)
                    scan_block(x, y, q, best_d2, best);
            });
        }
        return best;
    }

  private:
    std::size_t block_of(int x, int y) const {
        return static_cast<std::size_t>(y / kBlock) * bx_ + x / kBlock;
    }
    // Bounds the distance to cells not yet scanned, with a margin for rounding in the cell
    // arithmetic.
    OutsideBound outside(const Eigen::Vector2d& q) const {
        return OutsideBound(grid_, q, 1e-9 * grid_.cell_size());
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
        for (int y = byi * kBlock; y < std::min(grid_.ny(), (byi + 1) * kBlock); ++y)
            for (int x = bxi * kBlock; x < std::min(grid_.nx(), (bxi + 1) * kBlock); ++x)
                scan_cell(grid_.key(x, y), q, best_d2, best);
    }

    CellGrid grid_;
    int bx_ = 1, by_ = 1;
    std::vector<std::uint32_t> start_, live_, block_live_;
    std::vector<SampleIndex> slots_;
    std::vector<Eigen::Vector2d> slot_xy_;  // the samples' coordinates, in slot order
};

}  // namespace

IncrementalClusteringResult incremental_clustering(const std::vector<Eigen::Vector2d>& points,
                                                   const IncrementalClusteringOptions& options) {
    if (!(options.radius > 0))
        throw std::invalid_argument("incremental clustering: radius must be positive");
    const std::size_t n = points.size();
    if (options.first >= static_cast<std::int64_t>(n))
        throw std::invalid_argument("incremental clustering: first seed out of range");
    IncrementalClusteringResult result;
    result.cluster_of.assign(n, kUnassigned);
    if (n == 0) return result;

    // Cells of 2·r_max: fewest instructions in callgrind on the Radish logs (1.5–3 are within
    // a few per cent).
    LiveGrid grid(points, 2.0 * options.radius, options.memory);
    SampleIndex seed = options.first >= 0
                           ? static_cast<SampleIndex>(options.first)
                           : static_cast<SampleIndex>(std::mt19937_64(options.seed)() % n);
    while (seed != kUnassigned) {
        const auto cluster = static_cast<std::uint32_t>(result.seeds.size());
        result.seeds.push_back(seed);
        seed = grid.absorb_then_nearest(points[seed], options.radius,
                                        [&](SampleIndex i) { result.cluster_of[i] = cluster; });
    }
    return result;
}

}  // namespace samplemap
