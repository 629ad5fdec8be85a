// The truncated mixture sum behind the fast log-likelihood (likelihood.cpp) and the E-step of
// fuzzy k-means (fuzzy_kmeans.cpp), internal to the library. Both evaluate, per sample x, the
// sum over the model points μ_j of e^(−|x − μ_j|²/2σ²) (Eq. 2.7, Eq. 4.20) from the points
// within √(d*² + (cσ)²) of x only, d* the distance to the nearest, anchored at the nearest term;
// sharing one implementation gives both the same terms and so the same error bound.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

#include "evaluation/box_kernel.h"
#include "evaluation/lanes.h"
#include "geometry/point_grid.h"

namespace samplemap::detail {

/// e^t for t <= 0, within 3 ulp of std::exp (tests/unit/exp_of_non_positive_test.cpp) and faster
/// than it, in the innermost loop of the fast evaluation. t = (j + f)·ln 2 / 16
/// with integer j and |f| <= 1/2; e^t = 2^(j / 16) · e^(f·ln 2 / 16), the first factor a table
/// entry scaled by a power of two, the second a Taylor polynomial of degree 7 (truncation below
/// 1e-17 for |f·ln 2 / 16| <= 0.0217). A table of 16 entries fits two AVX-512 registers, so the
/// widest kernel looks it up by a permutation instead of a gather from memory (box_kernel.h).
/// Arguments below −700 are taken as −700: such a term, at
/// most e^−700 ≈ 1e-304, cannot change a sum that is >= 1.
class ExpOfNonPositive {
  public:
    ExpOfNonPositive() {
        for (int i = 0; i < kSize; ++i) {
            const double entry = std::exp2(static_cast<double>(i) / kSize);
            std::memcpy(&table_[i], &entry, sizeof entry);
        }
    }

    double operator()(double t) const {
        t = std::max(t, kFloor);
        // Adding 1.5·2^52 rounds t·16/ln 2 to the integer j and leaves j in the low bits.
        constexpr double kRound = 0x1.8p52;
        const double shifted = t * (kSize / kLn2) + kRound;
        const double j = shifted - kRound;
        // ln 2 / 16 in two parts (Cody-Waite) so that j·kLn2Hi is exact for |j| < 2^21.
        const double r = (t - j * (kLn2Hi / kSize)) - j * (kLn2Lo / kSize);
        std::uint64_t bits, round_bits;
        std::memcpy(&bits, &shifted, sizeof bits);
        std::memcpy(&round_bits, &kRound, sizeof round_bits);
        const std::uint64_t jj = bits - round_bits;  // j, two's complement
        const std::uint64_t i = jj & (kSize - 1);
        // 2^(j/16) = 2^(i/16) · 2^((j − i)/16): add (j − i)/16 to the entry's exponent.
        const std::uint64_t scale_bits = table_[i] + ((jj - i) << (52 - kLogSize));
        double scale;
        std::memcpy(&scale, &scale_bits, sizeof scale);
        const double r2 = r * r;
        return scale * ((1.0 + r) + r2 * ((1.0 / 2 + r * (1.0 / 6)) +
                                          r2 * ((1.0 / 24 + r * (1.0 / 120)) +
                                                r2 * (1.0 / 720 + r * (1.0 / 5040)))));
    }

    /// values[t] = e^((offset − values[t])·scale) for t < count, each bit for bit as
    /// operator() gives it, several at a time (SSE2, part of every x86-64).
    void apply_in_place(double* values, std::size_t count, double offset, double scale) const {
        using V = NativeLanes;
        const V::D off = V::set1(offset), sc = V::set1(scale), floor = V::set1(kFloor);
        std::size_t t = 0;
        for (; t + V::kWidth <= count; t += V::kWidth)
            V::store(values + t, exp_of_clamped<V>(
                                     table_.data(),
                                     V::max(V::mul(V::sub(off, V::load(values + t)), sc), floor)));
        for (; t < count; ++t)
            values[t] = (*this)((offset - values[t]) * scale);
    }

    /// Bit patterns of 2^(i/16), the table of the kernels in box_kernel.h.
    const std::uint64_t* table() const { return table_.data(); }

  private:
    static constexpr int kLogSize = ExpConstants::kLogSize;
    static constexpr int kSize = ExpConstants::kSize;
    static constexpr double kLn2 = ExpConstants::kLn2;
    static constexpr double kLn2Hi = ExpConstants::kLn2Hi;
    static constexpr double kLn2Lo = ExpConstants::kLn2Lo;
    static constexpr double kFloor = ExpConstants::kFloor;
    std::array<std::uint64_t, kSize> table_;  ///< bit patterns of 2^(i/16)
};

/// The least of values[0, count), +inf if none. Four running minima instead of one, which
/// would wait on each comparison in turn.
inline double minimum(const double* values, std::size_t count) {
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

/// 1/(2σ²), after checking σ. `who` prefixes the message of the std::invalid_argument thrown.
double inverse_two_variance(double sigma, const char* who);

/// Throws std::invalid_argument (message prefixed by `who`) for an empty model or a point of
/// either set that is not finite.
void check_points(const std::vector<Eigen::Vector2d>& data,
                  const std::vector<Eigen::Vector2d>& model, const char* who);

/// c for a k-point model: `cutoff` itself if positive, and for 0 the smallest c with
/// ln(1 + k·e^(−c²/2)) <= 1e-12 nats per sample. Throws std::invalid_argument for a negative or
/// non-finite cutoff.
double resolve_cutoff(double cutoff, std::size_t k, const char* who);

/// ln[1/(2πσ² k)], the normaliser of every sample's mixture density.
double log_normaliser(double sigma, std::size_t k);

/// The terms of one sample's truncated sum, filled by MixtureNeighbourhood::log_sum(): model
/// point index[t] contributes weight[t] = e^(−(d_t² − d*²)/2σ²) <= 1 for t < count, and
/// sum = Σ_t weight[t] >= 1 (the nearest point's term is 1). Sized for the whole model, which
/// bounds the count.
struct MixtureTerms {
    explicit MixtureTerms(std::size_t k) : index(k), weight(k) {}

    std::size_t count = 0;
    double sum = 0.0;
    double nearest = 0.0;  ///< d*², the squared distance to the nearest model point
    std::vector<std::uint32_t> index;
    std::vector<double> weight;  ///< squared distances while gathering, then the weights
};

/// The candidate means of a small box of samples (MixtureNeighbourhood::gather()) in struct of
/// arrays, and the credits its samples have given them (box_kernel.h). Reused from box to box.
struct BoxCandidates {
    std::size_t count = 0;  ///< real candidates; the arrays hold padded() >= count entries
    std::vector<std::uint32_t> index;  ///< model indices, count of them
    std::vector<double> x, y;          ///< coordinates, padded with +inf
    std::vector<double> weight;        ///< the last sample's credited terms, 0 for the others
    /// Per candidate, over the box's samples so far: Σ P(ω|x), Σ P(ω|x)·x, Σ P(ω|x)·y (Eq. 4.21).
    /// Σ P(ω|x) is positive exactly for the candidates a sample credited.
    std::vector<double> credit_w, credit_x, credit_y;

    std::size_t padded() const { return x.size(); }
};

/// A grid over the model with the geometry of the truncation: which model points enter the
/// sum of a sample. Queries are const and may run concurrently (each with its own terms).
class MixtureNeighbourhood {
  public:
    /// model non-empty and finite, σ > 0, c > 0 (as checked and resolved by the functions above).
    MixtureNeighbourhood(const std::vector<Eigen::Vector2d>& model, double sigma, double cutoff);

    /// ln Σ_j e^(−|x − μ_j|²/2σ²) over the model points within √(d*² + (cσ)²) of x (and maybe a
    /// few more, which only make it more exact), computed as −d*²/2σ² + ln(terms.sum). Finite
    /// for any finite x. Sets terms.count, terms.sum and the weights; the indices only if
    /// kKeepTerms (the log-likelihood needs none, and storing them costs time).
    template <bool kKeepTerms>
    double log_sum(const Eigen::Vector2d& x, MixtureTerms& terms) const {
        // Candidates: the model points in the cells around x, a superset of those within the
        // radius asked for. All of them enter the sum: the extra terms only make it more exact,
        // and picking out the ones within the cutoff costs as much as it saves (measured).
        std::uint32_t* const index = terms.index.data();
        double* const near = terms.weight.data();
        std::size_t count = 0;
        const auto keep = [&](std::size_t j, double d2) {
            if constexpr (kKeepTerms) index[count] = static_cast<std::uint32_t>(j);
            near[count++] = d2;
        };
        grid_.for_each_candidate(x, first_look_, keep);
        double nearest = minimum(near, count);
        // The candidates include every model point within first_look, so if the nearest of
        // them lies that close it is d*² itself, and if the cutoff disc fits too, all is here.
        // Else look again around x; far from the model that look spans the whole grid, so only
        // the points within the cutoff are kept (the test also always keeps the nearest, which
        // a radius test on √(d*² + (cσ)²)² might drop by rounding when d* ≫ cσ).
        if (!(nearest + reach2_ <= first_look2_)) {
            if (!(nearest <= first_look2_)) nearest = grid_.nearest(x).squared_distance;
            count = 0;
            grid_.for_each_candidate(x, std::sqrt(nearest + reach2_),
                                     [&](std::size_t j, double d2) {
                                         if (d2 - nearest <= reach2_) keep(j, d2);
                                     });
        }
        // Anchored at the nearest point, whose term is e^0 = 1: the sum is >= 1. The terms first,
        // two at a time, then their sum in order: the same bits as one loop over both, in fewer
        // instructions.
        exp_of_.apply_in_place(near, count, nearest, inv_two_variance_);
        double sum = 0.0;
        for (std::size_t t = 0; t < count; ++t)
            sum += near[t];
        terms.count = count;
        terms.sum = sum;
        terms.nearest = nearest;
        return std::log(sum) - nearest * inv_two_variance_;
    }

    /// cσ, metres: the terms of the points farther than √(d*² + (cσ)²) of x are below e^(−c²/2).
    double reach() const { return reach_; }

    /// Fills `box` with the model points within √(D² + (cσ)²) of the box [lo, hi], D a bound on
    /// d* over it: a superset of the points within √(d*² + (cσ)²) of each sample in it, the
    /// nearest included, in the grid's order. Zeroes the credits. A box of some size whose D
    /// exceeds cσ (far from the model, where one sample's disc is a thin ring) is refused:
    /// returns false, box unspecified; a single point (lo == hi) is always taken.
    bool gather(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, BoxCandidates& box) const;

    struct Credited {
        double log_sum;  ///< −d*²/2σ² + ln Σ of the credited terms
        double nearest;  ///< d*²
    };

    /// Sample x against the gathered box (box_kernel.h's credit_sample()): its credited terms,
    /// those of at least min_weight, in box.weight, and their posteriors added to the box's
    /// credits. x must lie in the box gathered. `kernel` is chosen_box_kernel() but in tests
    /// comparing them.
    Credited credit(const Eigen::Vector2d& x, double min_weight, BoxCandidates& box,
                    BoxKernel kernel) const {
        const BoxKernelArgs args{box.x.data(),       box.y.data(),        box.padded(),
                                 exp_of_.table(),    inv_two_variance_,   min_weight,
                                 box.weight.data(),  box.credit_w.data(), box.credit_x.data(),
                                 box.credit_y.data()};
        const SampleSum s = kernel(args, x.x(), x.y());
        return {std::log(s.sum) - s.nearest * inv_two_variance_, s.nearest};
    }

  private:
    double reach_;             ///< cσ
    double reach2_;            ///< (cσ)²
    double first_look_;        ///< radius of the first grid query
    double first_look2_;       ///< its square
    double inv_two_variance_;  ///< 1/(2σ²)
    PointGrid grid_;
    ExpOfNonPositive exp_of_;
};

}  // namespace samplemap::detail
