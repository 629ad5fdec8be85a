#include "reducers/occupancy_grid_sampling.h"

#include <algorithm>
#include <stdexcept>

#include "geometry/cell_bucketing.h"
#include "geometry/ray_casting.h"
#include "reducers/grid_sampling.h"

namespace samplemap {
namespace {

// Bytes per tallied cell: its key and slot in the index, its hits and misses.
constexpr double kTalliedCellBytes =
    sizeof(std::pair<std::uint64_t, std::size_t>) + 2 * sizeof(std::uint32_t);

// Which cells are tallied: a bitmap over their bounding box (keyed as in cell_bucketing.h)
// rejects the (many) free cells a beam crosses at the cost of one bit each; a sorted key list
// finds a tallied cell's slot. Over a box too large for the bitmap (beyond 2^30 bits, where it
// stops paying for itself, or beyond what the memory budget leaves: cells far apart, a fine
// resolution) the key list alone answers, so memory follows the cells, not the extent.
class CellIndex {
  public:
    CellIndex(const std::vector<Eigen::Vector2i>& cells, const MemoryBudget& memory,
              double bytes_held) {
        if (cells.empty()) return;
        Eigen::Vector2i lo = cells.front(), hi = cells.front();
        for (const auto& c : cells) {
            lo = lo.cwiseMin(c);
            hi = hi.cwiseMax(c);
        }
        range_ = CellRange::spanning(lo, hi);
        const bool bitmap =
            range_.size() <= kMaxBitmapBits && memory.allows(bytes_held + range_.size() / 8.0);
        if (bitmap) bits_.assign((range_.size() + 63) / 64, 0);
        keys_.reserve(cells.size());
        for (std::size_t i = 0; i < cells.size(); ++i) {
            const std::uint64_t k = range_.key(cells[i]);
            if (bitmap) bits_[k / 64] |= std::uint64_t{1} << (k % 64);
            keys_.push_back({k, i});
        }
        std::sort(keys_.begin(), keys_.end());
    }

    /// Slot of the cell in the constructor's list, or -1 when it is not tallied.
    std::int64_t find(const Eigen::Vector2i& c) const {
        if (keys_.empty() || !range_.contains(c)) return -1;
        const std::uint64_t k = range_.key(c);
        if (!bits_.empty() && !(bits_[k / 64] >> (k % 64) & 1)) return -1;
        const auto it =
            std::lower_bound(keys_.begin(), keys_.end(), std::make_pair(k, std::size_t{0}));
        if (it == keys_.end() || it->first != k) return -1;
        return static_cast<std::int64_t>(it->second);
    }

  private:
    static constexpr std::uint64_t kMaxBitmapBits = std::uint64_t{1} << 30;  // 128 MiB
    CellRange range_;
    std::vector<std::uint64_t> bits_;  // empty when the box is too large for a bitmap
    std::vector<std::pair<std::uint64_t, std::size_t>> keys_;
};

}  // namespace

CellCounts count_hits_and_misses(const ScanLog& log, const std::vector<Eigen::Vector2i>& cells,
                                 const GridFrame& frame, const ProjectionOptions& ranges,
                                 const MemoryBudget& memory, double bytes_held) {
    if (!(frame.resolution > 0)) throw std::invalid_argument("grid resolution must be positive");
    const double tallies = bytes_held + kTalliedCellBytes * static_cast<double>(cells.size());
    memory.require(tallies,
                   "the hit and miss tallies of " + std::to_string(cells.size()) + " cells");
    const CellIndex index(cells, memory, tallies);
    CellCounts counts;
    counts.hits.assign(cells.size(), 0);
    counts.misses.assign(cells.size(), 0);
    const auto miss = [&](const Eigen::Vector2i& c) {
        const std::int64_t slot = index.find(c);
        if (slot >= 0) ++counts.misses[static_cast<std::size_t>(slot)];
    };
    cast_beams(log, frame, ranges, miss, [&](const Eigen::Vector2i& c) {
        const std::int64_t slot = index.find(c);
        if (slot >= 0) ++counts.hits[static_cast<std::size_t>(slot)];
    });
    return counts;
}

Model occupancy_grid_sampling(const ScanLog& log, const SampleSet& samples,
                              const OccupancyGridSamplingOptions& options) {
    const CellGroups groups = group_by_cell(samples.points, options.frame, options.memory);
    // The groups stay alive while the cells are tallied.
    const double groups_bytes =
        sizeof(SampleIndex) * static_cast<double>(groups.members.size()) +
        (sizeof(Eigen::Vector2i) + sizeof(std::uint32_t)) * static_cast<double>(groups.size());
    const CellCounts counts = count_hits_and_misses(log, groups.cells, options.frame,
                                                    options.ranges, options.memory, groups_bytes);
    std::vector<std::size_t> occupied;
    for (std::size_t c = 0; c < groups.size(); ++c)
        if (is_occupied(counts.hits[c], counts.misses[c], options.threshold)) occupied.push_back(c);
    return cell_representatives(samples.points, groups, occupied);
}

}  // namespace samplemap
