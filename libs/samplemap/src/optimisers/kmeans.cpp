#include "samplemap/optimisers/kmeans.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "geometry/bounding_box.h"
#include "geometry/point_grid.h"
#include "thread_count.h"

namespace samplemap {
namespace {

// Bounds are kept slightly loose so that rounding in their updates can never make a bound
// skip a sample whose nearest mean changed (the result must equal the plain loop's).
constexpr double kLoosen = 1e-12;

}  // namespace

KMeansResult kmeans(const std::vector<Eigen::Vector2d>& data, std::vector<Eigen::Vector2d> means,
                    const KMeansOptions& options) {
    if (means.empty()) throw std::invalid_argument("k-means: the model is empty");
    const std::size_t n = data.size(), k = means.size();
    KMeansResult result;
    result.assignment.assign(n, 0);
    std::vector<double> upper(n), lower(n);  // to the assigned mean; to any other mean
    const int threads = thread_count(options.threads);

    // Eq. 4.16 for every sample, via the two nearest means.
    const auto assign_all = [&](const PointGrid& grid) {
#pragma omp parallel for schedule(static) num_threads(threads)
        for (std::size_t i = 0; i < n; ++i) {
            const auto [first, second] = grid.nearest_two(data[i]);
            result.assignment[i] = static_cast<std::uint32_t>(first.index);
            upper[i] = std::sqrt(first.squared_distance);
            lower[i] = std::sqrt(second.squared_distance);
        }
    };
    assign_all(PointGrid(means, cell_size_for(means, 2.0)));

    std::vector<Eigen::Vector2d> sums(k);
    std::vector<std::size_t> counts(k);
    std::vector<double> moved(k), half_gap(k);
    while (result.iterations < options.iterations) {
        // Eq. 4.17, summed in sample order so that it matches the plain loop to the bit.
        std::fill(sums.begin(), sums.end(), Eigen::Vector2d::Zero());
        std::fill(counts.begin(), counts.end(), 0);
        for (std::size_t i = 0; i < n; ++i) {
            sums[result.assignment[i]] += data[i];
            ++counts[result.assignment[i]];
        }
        double max_moved = 0.0, second_moved = 0.0;
        std::size_t max_mover = k;
        for (std::size_t j = 0; j < k; ++j) {
            const Eigen::Vector2d updated =
                counts[j] > 0 ? Eigen::Vector2d(sums[j] / static_cast<double>(counts[j]))
                              : means[j];
            moved[j] = (updated - means[j]).norm() * (1 + kLoosen);
            means[j] = updated;
            if (moved[j] > max_moved) {
                second_moved = max_moved;
                max_moved = moved[j];
                max_mover = j;
            } else {
                second_moved = std::max(second_moved, moved[j]);
            }
        }
        ++result.iterations;
        if (max_moved == 0.0) break;  // the assignment that made these means is stable

        const PointGrid grid(means, cell_size_for(means, 2.0));
        for (std::size_t j = 0; j < k; ++j)  // a sample nearer than this to its mean stays
            half_gap[j] =
                0.5 * std::sqrt(grid.nearest_two(means[j]).second.squared_distance) * (1 - kLoosen);
        std::size_t changed = 0;
#pragma omp parallel for schedule(static) reduction(+ : changed) num_threads(threads)
        for (std::size_t i = 0; i < n; ++i) {
            const std::uint32_t a = result.assignment[i];
            // Hamerly's bounds after the means moved: the assigned mean moved moved[a]; any
            // other moved at most the largest movement of the others.
            upper[i] = (upper[i] + moved[a]) * (1 + kLoosen);
            lower[i] = (lower[i] - (a == max_mover ? second_moved : max_moved)) * (1 - kLoosen);
            const double bound = std::max(half_gap[a], lower[i]);
            if (upper[i] < bound) continue;
            upper[i] = (data[i] - means[a]).norm() * (1 + kLoosen);
            if (upper[i] < bound) continue;
            const auto [first, second] = grid.nearest_two(data[i]);
            if (first.index != a) ++changed;
            result.assignment[i] = static_cast<std::uint32_t>(first.index);
            upper[i] = std::sqrt(first.squared_distance) * (1 + kLoosen);
            lower[i] = std::sqrt(second.squared_distance) * (1 - kLoosen);
        }
        if (options.progress) options.progress(result.iterations, changed);
        if (changed == 0) break;
    }
    result.means = std::move(means);
    return result;
}

}  // namespace samplemap
