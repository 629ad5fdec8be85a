#include "samplemap/evaluation/squared_error.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "geometry/bounding_box.h"
#include "geometry/point_grid.h"

namespace samplemap {
namespace {

/// Cell size for nearest-neighbour queries into the model: about kPointsPerCell model points
/// per cell if they spread evenly over their bounding box. Map points lie along walls, so the
/// occupied cells hold more and many cells stay empty. Measured on intel (k = 500 and 6,970):
/// the time stays within 10% from 0.25 to 2 points per cell.
constexpr double kPointsPerCell = 1.0;

}  // namespace

double squared_error(const std::vector<Eigen::Vector2d>& data,
                     const std::vector<Eigen::Vector2d>& model) {
    if (model.empty()) throw std::invalid_argument("squared_error: the model is empty");
    const PointGrid grid(model, cell_size_for(model, kPointsPerCell));
    double total = 0.0;
    for (const Eigen::Vector2d& x : data) {
        if (!x.allFinite()) throw std::invalid_argument("squared_error: a point is not finite");
        total += grid.nearest(x).squared_distance;
    }
    return total;
}

double bic_e(double squared_error, std::size_t k, std::size_t n, double alpha) {
    if (n == 0) throw std::invalid_argument("bic_e: the data set is empty");
    return alpha * squared_error + static_cast<double>(k) * std::log(static_cast<double>(n));
}

}  // namespace samplemap
