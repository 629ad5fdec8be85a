// credit_sample() in AVX-512 lanes, eight doubles wide. Compiled with -mavx512f and without
// contraction into fused multiply-adds (as every path): see box_kernel.h.
// GCC 12 warns of an uninitialised operand inside its own AVX-512 intrinsics (a false alarm).
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

#include <immintrin.h>

#include "evaluation/box_kernel.h"

namespace samplemap::detail {
namespace {

struct Avx512Lanes {
    using D = __m512d;
    using I = __m512i;
    static constexpr std::size_t kWidth = 8;
    static D set1(double v) { return _mm512_set1_pd(v); }
    static D load(const double* p) { return _mm512_loadu_pd(p); }
    static void store(double* p, D v) { _mm512_storeu_pd(p, v); }
    static D add(D a, D b) { return _mm512_add_pd(a, b); }
    static D sub(D a, D b) { return _mm512_sub_pd(a, b); }
    static D mul(D a, D b) { return _mm512_mul_pd(a, b); }
    static D max(D a, D b) { return _mm512_max_pd(a, b); }
    static D min(D a, D b) { return _mm512_min_pd(a, b); }
    static D keep_at_least(D v, D least) {
        return _mm512_maskz_mov_pd(_mm512_cmp_pd_mask(v, least, _CMP_GE_OQ), v);
    }
    static I set1_64(std::uint64_t v) { return _mm512_set1_epi64(static_cast<long long>(v)); }
    static I bits(D v) { return _mm512_castpd_si512(v); }
    static D from_bits(I b) { return _mm512_castsi512_pd(b); }
    static I add64(I a, I b) { return _mm512_add_epi64(a, b); }
    static I sub64(I a, I b) { return _mm512_sub_epi64(a, b); }
    static I and64(I a, I b) { return _mm512_and_si512(a, b); }
    template <int kShift>
    static I shl64(I a) {
        return _mm512_slli_epi64(a, kShift);
    }
    /// The 16 entries in two registers (hoisted out of the loops), picked by a permutation.
    static I gather(const std::uint64_t* table, I i) {
        static_assert(ExpConstants::kSize == 16, "the table must fill two registers");
        return _mm512_permutex2var_epi64(_mm512_loadu_si512(table), i,
                                         _mm512_loadu_si512(table + 8));
    }
};

}  // namespace

SampleSum box_kernel_avx512(const BoxKernelArgs& args, double qx, double qy) {
    return credit_sample<Avx512Lanes>(args, qx, qy);
}

}  // namespace samplemap::detail
