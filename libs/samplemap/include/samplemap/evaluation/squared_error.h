// The sum of squared error of a model (thesis Sec. 2.1.2, Eq. 2.8) and the size criterion built
// on it (Sec. 2.2).
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

namespace samplemap {

/// E(D|X) = Σ_i |x_i − x_i*|², x_i* the model point nearest to x_i (Eqs. 2.8, 2.9), in m².
/// Exact (nearest neighbours from a PointGrid over the model). Throws std::invalid_argument for
/// an empty model and a non-finite point; an empty data set has E = 0.
double squared_error(const std::vector<Eigen::Vector2d>& data,
                     const std::vector<Eigen::Vector2d>& model);

/// BIC_E = α·E + k·ln n (Sec. 2.2; the natural log, as in Schwarz's criterion, where the thesis
/// writes log): the smaller, the better the trade-off between the error E of a k-point model
/// and its size, for n data points. α, in 1/m², weighs the error against the size (Fig. 2.7
/// uses 50, 100 and 200). Throws std::invalid_argument for n = 0.
double bic_e(double squared_error, std::size_t k, std::size_t n, double alpha);

}  // namespace samplemap
