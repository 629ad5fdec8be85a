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
    const auto longest =
        static_cast<std::size_t>(defaults::auto_size_max_share * static_cast<double>(n));
    const ErrorCurve curve =
        farthest_point_error_curve(points, std::max<std::size_t>(1, longest), seed);
    return bic_optimal_size(curve, defaults::auto_size_alpha, n);
}

}  // namespace samplemap
