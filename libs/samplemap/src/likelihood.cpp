#include "samplemap/likelihood.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <stdexcept>

#include "samplemap/point_grid.h"

namespace samplemap {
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

/// e^t for t <= 0, within 2 ulp of std::exp and measured 30% faster than it here: half of
/// the fast evaluation's time goes to these. t = (j + f)·ln 2 / 256 with integer j and
/// |f| <= 1/2; e^t = 2^(j / 256) · e^(f·ln 2 / 256), the first factor a table entry scaled by
/// a power of two, the second a Taylor polynomial of degree 4 (truncation below 1e-16 for
/// |f·ln 2 / 256| <= 0.00136). Arguments below −700 are taken as −700: such a term, at most
/// e^−700 ≈ 1e-304, cannot change a sum that is >= 1.
class ExpOfNonPositive {
  public:
    ExpOfNonPositive() {
        for (int i = 0; i < kSize; ++i) {
            const double entry = std::exp2(static_cast<double>(i) / kSize);
            std::memcpy(&table_[i], &entry, sizeof entry);
        }
    }

    double operator()(double t) const {
        t = std::max(t, -700.0);
        // Adding 1.5·2^52 rounds t·256/ln 2 to the integer j and leaves j in the low bits.
        constexpr double kRound = 0x1.8p52;
        const double shifted = t * (kSize / kLn2) + kRound;
        const double j = shifted - kRound;
        // ln 2 / 256 in two parts (Cody-Waite) so that j·kLn2Hi is exact for |j| < 2^21.
        const double r = (t - j * (kLn2Hi / kSize)) - j * (kLn2Lo / kSize);
        std::uint64_t bits, round_bits;
        std::memcpy(&bits, &shifted, sizeof bits);
        std::memcpy(&round_bits, &kRound, sizeof round_bits);
        const std::uint64_t jj = bits - round_bits;  // j, two's complement
        const std::uint64_t i = jj & (kSize - 1);
        // 2^(j/256) = 2^(i/256) · 2^((j − i)/256): add (j − i)/256 to the entry's exponent.
        const std::uint64_t scale_bits = table_[i] + ((jj - i) << (52 - kLogSize));
        double scale;
        std::memcpy(&scale, &scale_bits, sizeof scale);
        const double r2 = r * r;
        return scale * ((1.0 + r) + r2 * ((1.0 / 2 + r * (1.0 / 6)) + r2 * (1.0 / 24)));
    }

  private:
    static constexpr int kLogSize = 8;
    static constexpr int kSize = 1 << kLogSize;
    static constexpr double kLn2 = 0.69314718055994530942;
    static constexpr double kLn2Hi = 6.93147180369123816490e-01;  // 32 significant bits
    static constexpr double kLn2Lo = 1.90821492927058770002e-10;
    std::array<std::uint64_t, kSize> table_;  ///< bit patterns of 2^(i/256)
};

/// The least of values[0, count), +inf if none. Four running minima instead of one, which
/// would wait on each comparison in turn (measured: 4% of the fast evaluation).
double minimum(const double* values, std::size_t count) {
    double lane[4];
    std::fill(lane, lane + 4, std::numeric_limits<double>::infinity());
    std::size_t i = 0;
    for (; i + 4 <= count; i += 4)
        for (int l = 0; l < 4; ++l)
            lane[l] = std::min(lane[l], values[i + l]);
    for (; i < count; ++i)
        lane[0] = std::min(lane[0], values[i]);
    return std::min(std::min(lane[0], lane[1]), std::min(lane[2], lane[3]));
}

/// 1/(2σ²), after checking σ.
double inverse_two_variance(double sigma) {
    const double inv = 1.0 / (2.0 * sigma * sigma);
    if (!(sigma > 0.0 && std::isfinite(inv) && inv > 0.0))
        throw std::invalid_argument("likelihood: sigma must be positive and finite");
    return inv;
}

void check_points(const std::vector<Eigen::Vector2d>& data,
                  const std::vector<Eigen::Vector2d>& model) {
    if (model.empty()) throw std::invalid_argument("likelihood: the model is empty");
    const auto finite = [](const Eigen::Vector2d& p) { return p.allFinite(); };
    if (!std::all_of(data.begin(), data.end(), finite) ||
        !std::all_of(model.begin(), model.end(), finite))
        throw std::invalid_argument("likelihood: a point is not finite");
}

/// ln[1/(2πσ² k)], the normaliser of every sample's mixture density.
double log_normaliser(double sigma, std::size_t k) {
    return -std::log(2.0 * kPi * sigma * sigma) - std::log(static_cast<double>(k));
}

/// Smallest c with ln(1 + k·e^(−c²/2)) <= tolerance.
double automatic_cutoff(std::size_t k, double tolerance) {
    return std::sqrt(2.0 * std::log(static_cast<double>(k) / std::expm1(tolerance)));
}

}  // namespace

double log_likelihood_exact(const std::vector<Eigen::Vector2d>& data,
                            const std::vector<Eigen::Vector2d>& model, double sigma) {
    const double inv = inverse_two_variance(sigma);
    check_points(data, model);
    double total = 0.0;
    for (const Eigen::Vector2d& x : data) {
        double nearest = std::numeric_limits<double>::infinity();
        for (const Eigen::Vector2d& mu : model)
            nearest = std::min(nearest, (x - mu).squaredNorm());
        double sum = 0.0;
        for (const Eigen::Vector2d& mu : model)
            sum += std::exp(-((x - mu).squaredNorm() - nearest) * inv);
        total += std::log(sum) - nearest * inv;
    }
    return total + static_cast<double>(data.size()) * log_normaliser(sigma, model.size());
}

LogLikelihood log_likelihood(const std::vector<Eigen::Vector2d>& data,
                             const std::vector<Eigen::Vector2d>& model,
                             const LikelihoodOptions& options) {
    const double inv = inverse_two_variance(options.sigma);
    check_points(data, model);
    if (!(std::isfinite(options.cutoff) && options.cutoff >= 0.0))
        throw std::invalid_argument("likelihood: cutoff must be finite and non-negative");
    const std::size_t k = model.size();
    const double c = options.cutoff > 0.0 ? options.cutoff : automatic_cutoff(k, kAutoTolerance);
    const double reach = c * options.sigma;  // cσ
    const double reach2 = reach * reach;
    const double first_look = kFirstLook * reach;
    const double first_look2 = first_look * first_look;

    // The grid's cell cap keeps a tiny cσ from costing memory; it only must not be zero.
    const PointGrid grid(model, std::max(kCellSize * reach, std::numeric_limits<double>::min()));
    const ExpOfNonPositive exp_of;
    std::vector<double> near(k);  // squared distances of one sample's candidates
    double total = 0.0;
    for (const Eigen::Vector2d& x : data) {
        // Candidates: the model points in the cells around x, a superset of those within the
        // radius asked for. All of them enter the sum: the extra terms only make it more exact,
        // and picking out the ones within the cutoff costs as much as it saves (measured).
        std::size_t count = 0;
        grid.for_each_candidate(x, first_look, [&](std::size_t, double d2) { near[count++] = d2; });
        double nearest = minimum(near.data(), count);
        // The candidates include every model point within first_look, so if the nearest of
        // them lies that close it is d*² itself, and if the cutoff disc fits too, all is here.
        // Else look again around x; far from the model that look spans the whole grid, so only
        // the points within the cutoff are kept (the test also always keeps the nearest, which
        // a radius test on √(d*² + (cσ)²)² might drop by rounding when d* ≫ cσ).
        if (!(nearest + reach2 <= first_look2)) {
            if (!(nearest <= first_look2)) nearest = grid.nearest(x).squared_distance;
            count = 0;
            grid.for_each_candidate(x, std::sqrt(nearest + reach2), [&](std::size_t, double d2) {
                if (d2 - nearest <= reach2) near[count++] = d2;
            });
        }
        // Anchored at the nearest point, whose term is e^0 = 1: the sum is >= 1.
        double sum = 0.0;
        for (std::size_t i = 0; i < count; ++i)
            sum += exp_of((nearest - near[i]) * inv);
        total += std::log(sum) - nearest * inv;
    }

    const double n = static_cast<double>(data.size());
    LogLikelihood result;
    result.value = total + n * log_normaliser(options.sigma, k);
    result.error_bound = n * std::log1p(static_cast<double>(k) * std::exp(-0.5 * c * c));
    result.cutoff = c;
    return result;
}

}  // namespace samplemap
