#include "samplemap/geometry/cell_groups.h"

#include "samplemap/geometry/bounding_box.h"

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

}  // namespace

CellGroups group_by_cell(const std::vector<Eigen::Vector2d>& points, const GridFrame& frame) {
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

    const Eigen::Vector2i base = lo_cell.cast<int>();
    const double width = hi_cell.x() - lo_cell.x() + 1, height = hi_cell.y() - lo_cell.y() + 1;
    const std::size_t n = points.size();
    std::vector<std::uint64_t> keys(n);  // row-major linear cell index relative to `base`
    for (std::size_t i = 0; i < n; ++i) {
        const Eigen::Vector2i c = frame.cell_of(points[i]) - base;
        keys[i] = static_cast<std::uint64_t>(c.y()) * static_cast<std::uint64_t>(width) +
                  static_cast<std::uint64_t>(c.x());
    }

    groups.members.resize(n);
    const double cell_count = width * height;
    if (cell_count <= std::max(kDenseCellsFloor, kDenseCellsPerSample * static_cast<double>(n))) {
        std::vector<std::uint32_t> start(static_cast<std::size_t>(cell_count) + 1, 0);
        for (std::uint64_t k : keys)
            ++start[k + 1];
        std::partial_sum(start.begin(), start.end(), start.begin());
        std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
        for (std::size_t i = 0; i < n; ++i)
            groups.members[fill[keys[i]]++] = static_cast<SampleIndex>(i);
    } else {
        std::iota(groups.members.begin(), groups.members.end(), 0);
        std::sort(groups.members.begin(), groups.members.end(), [&](SampleIndex a, SampleIndex b) {
            return keys[a] != keys[b] ? keys[a] < keys[b] : a < b;
        });
    }

    for (std::size_t m = 0; m < n; ++m) {
        const std::uint64_t key = keys[groups.members[m]];
        if (m == 0 || key != keys[groups.members[m - 1]]) {
            if (m > 0) groups.offsets.push_back(static_cast<std::uint32_t>(m));
            const auto w = static_cast<std::uint64_t>(width);
            groups.cells.push_back(
                base + Eigen::Vector2i(static_cast<int>(key % w), static_cast<int>(key / w)));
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
