#include "geometry/cell_groups.h"

#include "geometry/bounding_box.h"
#include "geometry/cell_bucketing.h"

#include <algorithm>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace samplemap {
namespace {

// Counting sort over the dense cell range is O(n + cells); it is used while the bounding box
// has at most this many cells per sample (or a fixed floor), otherwise a comparison sort.
constexpr double kDenseCellsPerSample = 8.0;
constexpr double kDenseCellsFloor = 1 << 20;

bool dense(std::size_t n, double cells) {
    return cells <= std::max(kDenseCellsFloor, kDenseCellsPerSample * static_cast<double>(n));
}

}  // namespace

double group_by_cell_bytes(std::size_t n, double cells) {
    const double per_point = sizeof(std::uint64_t) + sizeof(SampleIndex) + sizeof(Eigen::Vector2i) +
                             sizeof(std::uint32_t);
    const double table = dense(n, cells) ? 2 * sizeof(std::uint32_t) * (cells + 1) : 0.0;
    return per_point * static_cast<double>(n) + table;
}

CellGroups group_by_cell(const std::vector<Eigen::Vector2d>& points, const GridFrame& frame,
                         const MemoryBudget& memory) {
    if (!(frame.resolution > 0)) throw std::invalid_argument("grid resolution must be positive");
    CellGroups groups;
    groups.offsets.push_back(0);
    if (points.empty()) return groups;

    const BoundingBox box = bounding_box(points);
    const Eigen::Vector2d lo_cell = ((box.lo - frame.origin) / frame.resolution).array().floor();
    const Eigen::Vector2d hi_cell = ((box.hi - frame.origin) / frame.resolution).array().floor();
    constexpr double kIntLimit = std::numeric_limits<int>::max() / 2;
    if (lo_cell.cwiseAbs().maxCoeff() > kIntLimit || hi_cell.cwiseAbs().maxCoeff() > kIntLimit)
        throw std::invalid_argument("grid resolution too fine for the extent of the data");

    const CellRange range = CellRange::spanning(lo_cell.cast<int>(), hi_cell.cast<int>());
    const std::size_t n = points.size();
    const double cell_count = static_cast<double>(range.size());
    memory.require(group_by_cell_bytes(n, cell_count),
                   "the cell grid of " + std::to_string(n) + " samples");
    std::vector<std::uint64_t> keys(n);
    for (std::size_t i = 0; i < n; ++i)
        keys[i] = range.key(frame.cell_of(points[i]));

    if (dense(n, cell_count)) {
        groups.members = BucketTable::by_key(keys, range.size()).items;
    } else {
        groups.members.resize(n);
        std::iota(groups.members.begin(), groups.members.end(), 0);
        std::sort(groups.members.begin(), groups.members.end(), [&](SampleIndex a, SampleIndex b) {
            return keys[a] != keys[b] ? keys[a] < keys[b] : a < b;
        });
    }

    for (std::size_t m = 0; m < n; ++m) {
        const std::uint64_t key = keys[groups.members[m]];
        if (m == 0 || key != keys[groups.members[m - 1]]) {
            if (m > 0) groups.offsets.push_back(static_cast<std::uint32_t>(m));
            groups.cells.push_back(range.cell(key));
        }
    }
    groups.offsets.push_back(static_cast<std::uint32_t>(n));
    return groups;
}

SampleIndex nearest_to_centroid(const std::vector<Eigen::Vector2d>& points,
                                const SampleIndex* first, const SampleIndex* last) {
    Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
    for (const SampleIndex* m = first; m != last; ++m)
        centroid += points[*m];
    centroid /= static_cast<double>(last - first);
    SampleIndex best = *first;
    double best_d2 = std::numeric_limits<double>::infinity();
    for (const SampleIndex* m = first; m != last; ++m) {  // members are in index order
        const double d2 = (points[*m] - centroid).squaredNorm();
        if (d2 < best_d2) {
            best_d2 = d2;
            best = *m;
        }
    }
    return best;
}

}  // namespace samplemap
