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

}  // namespace samplemap::detail
