#include "evaluation/mixture_neighbourhood.h"

#include <stdexcept>
#include <string>

namespace samplemap::detail {
namespace {

/// Per-sample error the automatic cutoff allows, nats.
constexpr double kAutoTolerance = 1e-12;
constexpr double kPi = 3.14159265358979323846;

// Tuning of the fast evaluation, in units of the cutoff radius cσ, measured on the problem of
// bench/likelihood_bench.cpp (intel, n = 155,648, k = 6,970, σ = 0.05 m): the time stays
// within 5% for cells of 0.35-1 cσ and first looks of 1.05-1.2 cσ.
/// Radius of the first look around each sample. If the nearest model point lies within it
/// with its whole cutoff disc, one grid query answers the sample; else a second one follows.
constexpr double kFirstLook = 1.1;
/// Cell size of the grid over the model.
constexpr double kCellSize = 0.5;
/// Largest bound D on d* over a box, in units of cσ, for which gather() takes the box whole.
/// Beyond, one sample's disc is a thin ring and the box's a wide one: samples go one by one.
constexpr double kBoxReach = 1.0;
/// Relative widening of the radius gather() takes, far above the rounding of the distances,
/// so that no term the kernel could credit is missed; the extra points weigh nothing.
constexpr double kWiden = 1e-6;
/// Widening relative to the magnitude of the coordinates, for the rounding of their differences.
constexpr double kCoordinateSlack = 1e-12;

std::invalid_argument bad_input(const char* who, const char* what) {
    return std::invalid_argument(std::string(who) + ": " + what);
}

}  // namespace

double inverse_two_variance(double sigma, const char* who) {
    const double inv = 1.0 / (2.0 * sigma * sigma);
    if (!(sigma > 0.0 && std::isfinite(inv) && inv > 0.0))
        throw bad_input(who, "sigma must be positive and finite");
    return inv;
}

void check_points(const std::vector<Eigen::Vector2d>& data,
                  const std::vector<Eigen::Vector2d>& model, const char* who) {
    if (model.empty()) throw bad_input(who, "the model is empty");
    const auto finite = [](const Eigen::Vector2d& p) { return p.allFinite(); };
    if (!std::all_of(data.begin(), data.end(), finite) ||
        !std::all_of(model.begin(), model.end(), finite))
        throw bad_input(who, "a point is not finite");
}

double resolve_cutoff(double cutoff, std::size_t k, const char* who) {
    if (!(std::isfinite(cutoff) && cutoff >= 0.0))
        throw bad_input(who, "cutoff must be finite and non-negative");
    if (cutoff > 0.0) return cutoff;
    return std::sqrt(2.0 * std::log(static_cast<double>(k) / std::expm1(kAutoTolerance)));
}

double log_normaliser(double sigma, std::size_t k) {
    return -std::log(2.0 * kPi * sigma * sigma) - std::log(static_cast<double>(k));
}

// The grid's cell cap keeps a tiny cσ from costing memory; the cell size only must not be zero.
MixtureNeighbourhood::MixtureNeighbourhood(const std::vector<Eigen::Vector2d>& model, double sigma,
                                           double cutoff)
    : reach_(cutoff * sigma),
      reach2_(reach_ * reach_),
      first_look_(kFirstLook * reach_),
      first_look2_(first_look_ * first_look_),
      inv_two_variance_(1.0 / (2.0 * sigma * sigma)),
      grid_(model, std::max(kCellSize * reach_, std::numeric_limits<double>::min())) {}

bool MixtureNeighbourhood::gather(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi,
                                  BoxCandidates& box) const {
    const Eigen::Vector2d centre = 0.5 * (lo + hi), half = 0.5 * (hi - lo);
    const double h = half.norm();
    // For x in the box, d*(x) <= |x − centre| + d*(centre) <= h + d*(centre).
    const double bound = std::sqrt(grid_.nearest(centre).squared_distance) + h;
    if (h > 0.0 && !(bound <= kBoxReach * reach_)) return false;
    const double radius = std::sqrt(bound * bound + reach2_) * (1 + kWiden) +
                          kCoordinateSlack * (std::abs(centre.x()) + std::abs(centre.y()));
    const double radius2 = radius * radius;
    box.index.clear();
    box.x.clear();
    box.y.clear();
    grid_.for_each_candidate_point(centre, radius + h, [&](std::size_t j, double x, double y) {
        // The squared distance from (x, y) to the box.
        const double dx = std::max({lo.x() - x, x - hi.x(), 0.0}),
                     dy = std::max({lo.y() - y, y - hi.y(), 0.0});
        if (!(dx * dx + dy * dy <= radius2)) return;
        box.index.push_back(static_cast<std::uint32_t>(j));
        box.x.push_back(x);
        box.y.push_back(y);
    });
    box.count = box.index.size();
    const std::size_t padded = (box.count + kSumLanes - 1) / kSumLanes * kSumLanes;
    box.x.resize(padded, std::numeric_limits<double>::infinity());
    box.y.resize(padded, std::numeric_limits<double>::infinity());
    box.weight.resize(padded);
    for (std::vector<double>* credit : {&box.credit_w, &box.credit_x, &box.credit_y})
        credit->assign(padded, 0.0);
    return true;
}

}  // namespace samplemap::detail
