#include "samplemap/scan_likelihood.h"

#include <cmath>
#include <stdexcept>

#include "samplemap/bounding_box.h"
#include "thread_count.h"

namespace samplemap {

namespace {

const ScanLikelihoodOptions& checked(const ScanLikelihoodOptions& options) {
    if (!(options.sigma > 0) || !std::isfinite(options.sigma))
        throw std::invalid_argument("scan likelihood: sigma must be positive");
    if (!(options.cutoff > 0) || !std::isfinite(options.cutoff))
        throw std::invalid_argument("scan likelihood: cutoff must be positive");
    if (!(options.outlier_weight > 0 && options.outlier_weight <= 1))
        throw std::invalid_argument("scan likelihood: outlier_weight must lie in (0, 1]");
    if (!(options.lattice_step >= 0) || !std::isfinite(options.lattice_step))
        throw std::invalid_argument("scan likelihood: lattice_step must not be negative");
    return options;
}

}  // namespace

ScanLikelihood::ScanLikelihood(const std::vector<Eigen::Vector2d>& map_points,
                               const ScanLikelihoodOptions& options)
    : options_(checked(options)), grid_(map_points, options.cutoff * options.sigma) {
    if (map_points.empty()) return;
    const double margin = options.cutoff * options.sigma;
    const BoundingBox box = bounding_box(map_points);
    const Eigen::Vector2d lo = box.lo.array() - margin, hi = box.hi.array() + margin;
    area_ = (hi - lo).prod();
    const double k = static_cast<double>(map_points.size());
    cut_ = options.cutoff * options.cutoff / 2;
    exp_cut_ = std::exp(-cut_);
    // ∫ K over the disc r <= cσ (substitute u = r²/2σ²), so each component integrates to one.
    const double kernel_mass =
        2 * M_PI * options.sigma * options.sigma * (1 - exp_cut_ * (1 + cut_ + cut_ * cut_ / 2));
    component_scale_ = (1 - options.outlier_weight) / (k * kernel_mass);
    outlier_density_ = options.outlier_weight / area_;
    if (options.lattice_step > 0) build_lattice(lo, hi);
}

void ScanLikelihood::build_lattice(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) {
    double step = options_.lattice_step * options_.sigma;
    const auto nodes = [&](double extent) { return static_cast<std::size_t>(extent / step) + 2; };
    while (nodes(hi.x() - lo.x()) * nodes(hi.y() - lo.y()) > kMaxLatticeNodes)
        step *= 1.25;
    lattice_step_ = step;
    lattice_origin_ = lo;
    nx_ = static_cast<int>(nodes(hi.x() - lo.x()));
    ny_ = static_cast<int>(nodes(hi.y() - lo.y()));
    lattice_.resize(static_cast<std::size_t>(nx_) * ny_);
#pragma omp parallel for schedule(dynamic) num_threads(thread_count(options_.threads))
    for (int j = 0; j < ny_; ++j)
        for (int i = 0; i < nx_; ++i)
            lattice_[static_cast<std::size_t>(j) * nx_ + i] =
                static_cast<float>(density(lo + step * Eigen::Vector2d(i, j)));
}

double ScanLikelihood::log_density(const Eigen::Vector2d& x) const {
    if (lattice_.empty()) return exact_log_density(x);
    const Eigen::Vector2d q = (x - lattice_origin_) / lattice_step_;
    if (!(q.x() >= 0 && q.y() >= 0 && q.x() < nx_ - 1 && q.y() < ny_ - 1))
        return std::log(outlier_density_);  // also NaN: no map point is near
    const int i = static_cast<int>(q.x()), j = static_cast<int>(q.y());
    const double u = q.x() - i, v = q.y() - j;
    const float* row = &lattice_[static_cast<std::size_t>(j) * nx_ + i];
    return std::log((1 - v) * ((1 - u) * row[0] + u * row[1]) +
                    v * ((1 - u) * row[nx_] + u * row[nx_ + 1]));
}

double ScanLikelihood::exact_log_density(const Eigen::Vector2d& x) const {
    return std::log(density(x));
}

double ScanLikelihood::density(const Eigen::Vector2d& x) const {
    const double inverse_two_var = 1 / (2 * options_.sigma * options_.sigma);
    double sum = 0;
    grid_.for_each_within(x, options_.cutoff * options_.sigma, [&](std::size_t, double d2) {
        const double u = d2 * inverse_two_var;
        sum += std::exp(-u) - exp_cut_ * (1 + cut_ - u);
    });
    return component_scale_ * sum + outlier_density_;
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
