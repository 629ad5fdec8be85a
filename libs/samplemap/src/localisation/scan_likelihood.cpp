#include "samplemap/localisation/scan_likelihood.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "samplemap/geometry/bounding_box.h"
#include "thread_count.h"

namespace samplemap {

namespace {

const ScanLikelihoodOptions& checked(const ScanLikelihoodOptions& options) {
    const std::string problem = options.problem();
    if (!problem.empty()) throw std::invalid_argument("scan likelihood: " + problem);
    return options;
}

}  // namespace

std::string ScanLikelihoodOptions::problem() const {
    const auto between = [](double v, double lo, double hi) { return v >= lo && v <= hi; };
    if (!between(sigma, kMinSigma, kMaxSigma)) return "sigma: must lie between 0.0001 and 1000 m";
    if (!between(cutoff, kMinCutoff, kMaxCutoff)) return "cutoff: must lie between 1 and 10";
    if (!(outlier_weight > 0 && outlier_weight <= 1)) return "outlier_weight: must be > 0 and <= 1";
    if (lattice_step != 0 && !between(lattice_step, kMinLatticeStep, kMaxLatticeStep))
        return "lattice_step: must be 0 (exact) or lie between 0.01 and 2";
    return "";
}

ScanLikelihood::ScanLikelihood(const std::vector<Eigen::Vector2d>& map_points,
                               const ScanLikelihoodOptions& options, const MemoryBudget& memory)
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
    if (options.lattice_step > 0) build_lattice(map_points, lo, hi, memory);
}

void ScanLikelihood::build_lattice(const std::vector<Eigen::Vector2d>& map_points,
                                   const Eigen::Vector2d& lo, const Eigen::Vector2d& hi,
                                   const MemoryBudget& memory) {
    const double step = options_.lattice_step * options_.sigma;
    const double nodes_x = std::floor((hi.x() - lo.x()) / step) + 2;  // in double: no overflow
    const double nodes_y = std::floor((hi.y() - lo.y()) / step) + 2;
    const double tiles = std::ceil(nodes_x / kTile) * std::ceil(nodes_y / kTile);
    const double index_bytes = sizeof(std::uint32_t) * tiles;
    if (!(tiles <= static_cast<double>(kMaxLatticeTiles)) || !memory.allows(index_bytes))
        return;  // evaluate exactly
    lattice_step_ = step;
    lattice_origin_ = lo;
    nx_ = static_cast<int>(nodes_x);
    ny_ = static_cast<int>(nodes_y);
    tiles_x_ = (nx_ + kTile - 1) / kTile;
    const int tiles_y = (ny_ + kTile - 1) / kTile;

    // A tile is stored when a node of it may lie within the cutoff of a map point; every other
    // node holds exactly the floor.
    tile_offset_.assign(static_cast<std::size_t>(tiles_x_) * tiles_y, kFloorTile);
    const double reach = options_.cutoff * options_.sigma;
    for (const Eigen::Vector2d& p : map_points) {
        const Eigen::Vector2d a = (p - lo).array() - reach, b = (p - lo).array() + reach;
        const int i0 = std::max(0, static_cast<int>(std::floor(a.x() / step)) / kTile);
        const int j0 = std::max(0, static_cast<int>(std::floor(a.y() / step)) / kTile);
        const int i1 = std::min(tiles_x_ - 1, static_cast<int>(std::ceil(b.x() / step)) / kTile);
        const int j1 = std::min(tiles_y - 1, static_cast<int>(std::ceil(b.y() / step)) / kTile);
        for (int j = j0; j <= j1; ++j)
            for (int i = i0; i <= i1; ++i)
                tile_offset_[static_cast<std::size_t>(j) * tiles_x_ + i] = 0;
    }
    std::vector<std::size_t> stored;
    for (std::size_t t = 0; t < tile_offset_.size(); ++t)
        if (tile_offset_[t] != kFloorTile) {
            tile_offset_[t] = static_cast<std::uint32_t>(stored.size());
            stored.push_back(t);
        }
    const std::size_t nodes = stored.size() * kTile * kTile;
    if (nodes > kMaxLatticeNodes ||
        !memory.allows(index_bytes + sizeof(float) * static_cast<double>(nodes))) {
        // evaluate exactly
        tile_offset_.clear();
        return;
    }
    lattice_.resize(nodes);
#pragma omp parallel for schedule(dynamic) num_threads(thread_count(options_.threads))
    for (std::size_t n = 0; n < stored.size(); ++n) {
        const int ti = static_cast<int>(stored[n] % tiles_x_) * kTile;
        const int tj = static_cast<int>(stored[n] / tiles_x_) * kTile;
        float* tile = &lattice_[n * kTile * kTile];
        for (int j = 0; j < kTile; ++j)
            for (int i = 0; i < kTile; ++i)
                tile[j * kTile + i] =
                    static_cast<float>(density(lo + step * Eigen::Vector2d(ti + i, tj + j)));
    }
}

double ScanLikelihood::node(int i, int j) const {
    const std::uint32_t t =
        tile_offset_[static_cast<std::size_t>(j / kTile) * tiles_x_ + i / kTile];
    if (t == kFloorTile) return outlier_density_;
    return lattice_[static_cast<std::size_t>(t) * kTile * kTile + (j % kTile) * kTile + i % kTile];
}

double ScanLikelihood::log_density(const Eigen::Vector2d& x) const {
    if (!has_lattice()) return exact_log_density(x);
    const Eigen::Vector2d q = (x - lattice_origin_) / lattice_step_;
    if (!(q.x() >= 0 && q.y() >= 0 && q.x() < nx_ - 1 && q.y() < ny_ - 1))
        return std::log(outlier_density_);  // also NaN: no map point is near
    const int i = static_cast<int>(q.x()), j = static_cast<int>(q.y());
    const double u = q.x() - i, v = q.y() - j;
    return std::log((1 - v) * ((1 - u) * node(i, j) + u * node(i + 1, j)) +
                    v * ((1 - u) * node(i, j + 1) + u * node(i + 1, j + 1)));
}

std::size_t ScanLikelihood::lattice_bytes() const {
    return lattice_.size() * sizeof(float) + tile_offset_.size() * sizeof(std::uint32_t);
}

std::size_t ScanLikelihood::memory_bytes() const {
    return sizeof(*this) + grid_.heap_bytes() + lattice_.capacity() * sizeof(float) +
           tile_offset_.capacity() * sizeof(std::uint32_t);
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
