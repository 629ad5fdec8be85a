// One sample's truncated mixture sum and posteriors against the candidate means of its box of
// samples (MixtureNeighbourhood::gather()), the inner loop of fuzzy k-means' E-step (Eq. 4.20,
// 4.21), written once over a lane type V and compiled for SSE2 and, in TUs of their own, AVX2
// and AVX-512, chosen at run time. Every lane does the same operations in the same order and the
// sum is kept in kSumLanes running sums whatever the width, so every path gives the same bits:
// results do not depend on the machine. This header includes nothing that instantiates a shared
// template, so a TU compiled with wider instructions cannot lend them to the rest of the library.
#pragma once

#include <cstddef>
#include <cstdint>

namespace samplemap::detail {

/// e^t for t <= 0 by a table of 2^(i/16) and a Taylor polynomial (see ExpOfNonPositive).
struct ExpConstants {
    static constexpr int kLogSize = 4;
    static constexpr int kSize = 1 << kLogSize;
    static constexpr double kLn2 = 0.69314718055994530942;
    static constexpr double kLn2Hi = 6.93147180369123816490e-01;  // 32 significant bits
    static constexpr double kLn2Lo = 1.90821492927058770002e-10;
    static constexpr double kFloor = -700.0;  ///< arguments below are taken as this
};

/// e^t per lane for t already clamped to >= kFloor, the operations of ExpOfNonPositive's
/// scalar form (which documents them), lane by lane.
template <class V>
inline typename V::D exp_of_clamped(const std::uint64_t* table, typename V::D t) {
    using C = ExpConstants;
    const typename V::D round = V::set1(0x1.8p52);
    const typename V::D shifted = V::add(V::mul(t, V::set1(C::kSize / C::kLn2)), round);
    const typename V::D j = V::sub(shifted, round);
    const typename V::D r = V::sub(V::sub(t, V::mul(j, V::set1(C::kLn2Hi / C::kSize))),
                                   V::mul(j, V::set1(C::kLn2Lo / C::kSize)));
    const typename V::I jj = V::sub64(V::bits(shifted), V::bits(round));
    const typename V::I i = V::and64(jj, V::set1_64(C::kSize - 1));
    const typename V::I scale =
        V::add64(V::gather(table, i), V::template shl64<52 - C::kLogSize>(V::sub64(jj, i)));
    const typename V::D r2 = V::mul(r, r);
    const typename V::D high =
        V::add(V::add(V::set1(1.0 / 24), V::mul(r, V::set1(1.0 / 120))),
               V::mul(r2, V::add(V::set1(1.0 / 720), V::mul(r, V::set1(1.0 / 5040)))));
    const typename V::D poly = V::add(
        V::add(V::set1(1.0), r),
        V::mul(r2,
               V::add(V::add(V::set1(1.0 / 2), V::mul(r, V::set1(1.0 / 6))), V::mul(r2, high))));
    return V::mul(V::from_bits(scale), poly);
}

/// Running sums per sample: term t goes to sum t mod kSumLanes, and the sums are added in a
/// fixed tree (sum_lanes()), the same for every lane width dividing it.
constexpr std::size_t kSumLanes = 8;

inline double sum_lanes(const double* lane) {
    return ((lane[0] + lane[1]) + (lane[2] + lane[3])) +
           ((lane[4] + lane[5]) + (lane[6] + lane[7]));
}

/// A box's candidate means and the credits of its samples so far, struct of arrays. Every array
/// holds `padded` entries, a multiple of kSumLanes; the entries past the real candidates are at
/// +inf, where their term is below any credited one.
struct BoxKernelArgs {
    const double* x;
    const double* y;
    std::size_t padded;
    const std::uint64_t* exp_table;  ///< bit patterns of 2^(i/16)
    double inv_two_variance;         ///< 1/(2σ²)
    double min_weight;               ///< e^(−c²/2): the least term credited and summed
    double* weight;  ///< out: per candidate its term e^(−(d² − d*²)/2σ²) if credited, else 0
    double* credit_w;  ///< in/out: per candidate Σ P(ω|x) over the box's samples
    double* credit_x;  ///< Σ P(ω|x)·x
    double* credit_y;  ///< Σ P(ω|x)·y
};

struct SampleSum {
    double sum;      ///< Σ of the credited terms, >= 1 (the nearest one's is 1)
    double nearest;  ///< d*², the squared distance to the nearest candidate
};

/// Sample (qx, qy) against the box's candidates: d*², the terms of at least min_weight (relative
/// to the nearest), their sum, and each one's posterior (term / sum, Eq. 4.20) added to its
/// candidate's credits. The candidates must include every mean within √(d*² + (cσ)²).
template <class V>
inline SampleSum credit_sample(const BoxKernelArgs& a, double qx, double qy) {
    constexpr std::size_t kWidth = V::kWidth, kAccumulators = kSumLanes / kWidth;
    static_assert(kSumLanes % kWidth == 0, "the lane width must divide kSumLanes");
    // Locals, so that the stores through the arrays do not make the compiler reload a's fields.
    const std::size_t padded = a.padded;
    const double* __restrict const cx = a.x;
    const double* __restrict const cy = a.y;
    double* __restrict const weight = a.weight;
    double* __restrict const credit_w = a.credit_w;
    double* __restrict const credit_x = a.credit_x;
    double* __restrict const credit_y = a.credit_y;
    const std::uint64_t* __restrict const table = a.exp_table;

    const typename V::D x = V::set1(qx), y = V::set1(qy);
    typename V::D nearest = V::set1(__builtin_inf());
    for (std::size_t t = 0; t < padded; t += kWidth) {
        const typename V::D dx = V::sub(V::load(cx + t), x), dy = V::sub(V::load(cy + t), y);
        const typename V::D d2 = V::add(V::mul(dx, dx), V::mul(dy, dy));
        V::store(weight + t, d2);
        nearest = V::min(nearest, d2);
    }
    double lane[kSumLanes];
    V::store(lane, nearest);
    double d_star2 = lane[0];
    for (std::size_t l = 1; l < kWidth; ++l)
        d_star2 = lane[l] < d_star2 ? lane[l] : d_star2;

    const typename V::D offset = V::set1(d_star2), scale = V::set1(a.inv_two_variance),
                        floor = V::set1(ExpConstants::kFloor), least = V::set1(a.min_weight);
    typename V::D sum[kAccumulators];
    for (std::size_t s = 0; s < kAccumulators; ++s)
        sum[s] = V::set1(0.0);
    for (std::size_t t = 0; t < padded; t += kSumLanes)
        for (std::size_t s = 0; s < kAccumulators; ++s) {
            double* const w = weight + t + s * kWidth;
            const typename V::D e =
                exp_of_clamped<V>(table, V::max(V::mul(V::sub(offset, V::load(w)), scale), floor));
            const typename V::D credited = V::keep_at_least(e, least);
            V::store(w, credited);
            sum[s] = V::add(sum[s], credited);
        }
    for (std::size_t s = 0; s < kAccumulators; ++s)
        V::store(lane + s * kWidth, sum[s]);
    const double total = sum_lanes(lane);

    // The terms share the factor that the anchoring took out, so their ratio to their sum is
    // the posterior; a term not credited adds 0 to every credit.
    const typename V::D inverse = V::set1(1.0 / total);
    for (std::size_t t = 0; t < padded; t += kWidth) {
        const typename V::D p = V::mul(V::load(weight + t), inverse);
        V::store(credit_w + t, V::add(V::load(credit_w + t), p));
        V::store(credit_x + t, V::add(V::load(credit_x + t), V::mul(p, x)));
        V::store(credit_y + t, V::add(V::load(credit_y + t), V::mul(p, y)));
    }
    return {total, d_star2};
}

/// credit_sample() for one instruction set.
using BoxKernel = SampleSum (*)(const BoxKernelArgs&, double qx, double qy);

/// The kernels this build has, widest last, with their names; the first is portable (SSE2 on
/// x86-64, one lane elsewhere). All give the same bits.
struct NamedBoxKernel {
    const char* name;
    BoxKernel kernel;
    bool supported;  ///< whether this CPU runs it
};
std::size_t box_kernel_count();
NamedBoxKernel box_kernel(std::size_t which);

/// The widest kernel this CPU runs, or the one the environment variable SAMPLEMAP_BOX_KERNEL
/// names (sse2, avx2, avx512) if this CPU runs it: to time them against each other.
BoxKernel chosen_box_kernel();

}  // namespace samplemap::detail
