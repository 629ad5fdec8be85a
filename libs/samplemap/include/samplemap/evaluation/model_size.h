// Estimating the size of the model (thesis Sec. 2.2, Fig. 2.7): BIC_E over k along one
// incremental farthest-point run.
#pragma once

#include <cstdint>
#include <vector>

#include "samplemap/types.h"

namespace samplemap {

struct ErrorCurve {
    Model order;                        ///< farthest-point order of the samples
    std::vector<double> squared_error;  ///< E(k) for k = 1 … order.size(), m²
};

/// E(k) for every k up to max_size from one farthest-point run (the incremental models of
/// Fig. 2.7), first sample drawn with `seed`.
ErrorCurve farthest_point_error_curve(const std::vector<Eigen::Vector2d>& points,
                                      std::size_t max_size, std::uint64_t seed = 0);

/// The k minimising BIC_E(k) = α·E(k) + k·ln n on the curve (the smallest such k on ties; 1
/// when every BIC_E overflows). Throws std::invalid_argument for an empty curve.
std::size_t bic_optimal_size(const ErrorCurve& curve, double alpha, std::size_t n);

/// size=auto: bic_optimal_size() with defaults::auto_size_alpha on the farthest-point curve of
/// `points` up to defaults::auto_size_max_share of them (at least 1), first sample drawn with
/// `seed`. Throws std::invalid_argument for no points.
std::size_t auto_map_size(const std::vector<Eigen::Vector2d>& points, std::uint64_t seed);

}  // namespace samplemap
