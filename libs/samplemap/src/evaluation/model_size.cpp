#include "samplemap/evaluation/model_size.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "reducers/farthest_point_sampling.h"
#include "samplemap/defaults.h"
#include "samplemap/evaluation/squared_error.h"

namespace samplemap {

ErrorCurve farthest_point_error_curve(const std::vector<Eigen::Vector2d>& points,
                                      std::size_t max_size, std::uint64_t seed) {
    FarthestPointOptions o;
    o.size = max_size;
    o.seed = seed;
    o.record_squared_error = true;
    FarthestPointResult r = farthest_point_sampling(points, o);
    return {std::move(r.order), std::move(r.squared_error)};
}

std::size_t bic_optimal_size(const ErrorCurve& curve, double alpha, std::size_t n) {
    if (curve.squared_error.empty())
        throw std::invalid_argument("bic_optimal_size: the error curve is empty");
    // k = 1 stands even when every BIC_E overflows (a huge alpha), so k* is a size on the curve.
    std::size_t best = 1;
    double best_bic = bic_e(curve.squared_error[0], 1, n, alpha);
    for (std::size_t m = 1; m < curve.squared_error.size(); ++m) {
        const double bic = bic_e(curve.squared_error[m], m + 1, n, alpha);
        if (bic < best_bic) {
            best_bic = bic;
            best = m + 1;
        }
    }
    return best;
}

std::size_t auto_map_size(const std::vector<Eigen::Vector2d>& points, std::uint64_t seed) {
    if (points.empty()) throw std::invalid_argument("auto_map_size: no samples");
    const std::size_t n = points.size();
    const double alpha = defaults::auto_size_alpha;
    FarthestPointOptions o;
    o.size = std::max<std::size_t>(
        1, static_cast<std::size_t>(defaults::auto_size_max_share * static_cast<double>(n)));
    o.seed = seed;
    o.record_squared_error = true;
    // E >= 0, so BIC_E(m) >= m ln n for every m: once (k + 1) ln n reaches the lowest BIC_E so
    // far, no larger model can beat it, and the curve can stop there with the same k*.
    double lowest = std::numeric_limits<double>::infinity();
    o.stop = [&](const std::vector<double>& curve) {
        const std::size_t k = curve.size();
        lowest = std::min(lowest, bic_e(curve.back(), k, n, alpha));
        return bic_e(0.0, k + 1, n, alpha) >= lowest;
    };
    FarthestPointResult r = farthest_point_sampling(points, o);
    return bic_optimal_size({std::move(r.order), std::move(r.squared_error)}, alpha, n);
}

}  // namespace samplemap
