#include "samplemap/scan_likelihood.h"

#include <cmath>
#include <stdexcept>

#include "samplemap/bounding_box.h"

namespace samplemap {

namespace {

const ScanLikelihoodOptions& checked(const ScanLikelihoodOptions& options) {
    if (!(options.sigma > 0) || !std::isfinite(options.sigma))
        throw std::invalid_argument("scan likelihood: sigma must be positive");
    if (!(options.cutoff > 0) || !std::isfinite(options.cutoff))
        throw std::invalid_argument("scan likelihood: cutoff must be positive");
    if (!(options.outlier_weight > 0 && options.outlier_weight <= 1))
        throw std::invalid_argument("scan likelihood: outlier_weight must lie in (0, 1]");
    return options;
}

}  // namespace

ScanLikelihood::ScanLikelihood(const std::vector<Eigen::Vector2d>& map_points,
                               const ScanLikelihoodOptions& options)
    : options_(checked(options)), grid_(map_points, options.cutoff * options.sigma) {
    if (map_points.empty()) return;
    const double margin = options.cutoff * options.sigma;
    const Eigen::Vector2d extent =
        bounding_box(map_points).extent() + Eigen::Vector2d::Constant(2 * margin);
    area_ = extent.x() * extent.y();
    const double k = static_cast<double>(map_points.size());
    component_scale_ =
        (1 - options.outlier_weight) / (k * 2 * M_PI * options.sigma * options.sigma);
    outlier_density_ = options.outlier_weight / area_;
}

double ScanLikelihood::log_density(const Eigen::Vector2d& x) const {
    const double inverse_two_var = 1 / (2 * options_.sigma * options_.sigma);
    double sum = 0;
    grid_.for_each_within(x, options_.cutoff * options_.sigma,
                          [&](std::size_t, double d2) { sum += std::exp(-d2 * inverse_two_var); });
    return std::log(component_scale_ * sum + outlier_density_);
}

double ScanLikelihood::log_likelihood(const std::vector<Eigen::Vector2d>& end_points,
                                      const Pose2& robot_pose) const {
    if (grid_.empty()) return 0;
    const double c = std::cos(robot_pose.theta), s = std::sin(robot_pose.theta);
    double total = 0;
    for (const Eigen::Vector2d& z : end_points) {
        const Eigen::Vector2d x(robot_pose.x + c * z.x() - s * z.y(),
                                robot_pose.y + s * z.x() + c * z.y());
        total += log_density(x);
    }
    return total;
}

}  // namespace samplemap
