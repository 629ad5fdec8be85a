#include "samplemap/evaluation/model_size.h"

#include <cmath>
#include <limits>

#include "samplemap/reducers/farthest_point_sampling.h"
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
    std::size_t best = 0;
    double best_bic = std::numeric_limits<double>::infinity();
    for (std::size_t m = 0; m < curve.squared_error.size(); ++m) {
        const double bic = bic_e(curve.squared_error[m], m + 1, n, alpha);
        if (bic < best_bic) {
            best_bic = bic;
            best = m + 1;
        }
    }
    return best;
}

}  // namespace samplemap
