// credit_sample() in AVX2 lanes, four doubles wide. Compiled with -mavx2 and without FMA (as
// every path, so that products are rounded before they are added): see box_kernel.h.
#include <immintrin.h>

#include "evaluation/box_kernel.h"

namespace samplemap::detail {
namespace {

struct Avx2Lanes {
    using D = __m256d;
    using I = __m256i;
    static constexpr std::size_t kWidth = 4;
    static D set1(double v) { return _mm256_set1_pd(v); }
    static D load(const double* p) { return _mm256_loadu_pd(p); }
    static void store(double* p, D v) { _mm256_storeu_pd(p, v); }
    static D add(D a, D b) { return _mm256_add_pd(a, b); }
    static D sub(D a, D b) { return _mm256_sub_pd(a, b); }
    static D mul(D a, D b) { return _mm256_mul_pd(a, b); }
    static D max(D a, D b) { return _mm256_max_pd(a, b); }
    static D min(D a, D b) { return _mm256_min_pd(a, b); }
    static D keep_at_least(D v, D least) {
        return _mm256_and_pd(v, _mm256_cmp_pd(v, least, _CMP_GE_OQ));
    }
    static I set1_64(std::uint64_t v) { return _mm256_set1_epi64x(static_cast<long long>(v)); }
    static I bits(D v) { return _mm256_castpd_si256(v); }
    static D from_bits(I b) { return _mm256_castsi256_pd(b); }
    static I add64(I a, I b) { return _mm256_add_epi64(a, b); }
    static I sub64(I a, I b) { return _mm256_sub_epi64(a, b); }
    static I and64(I a, I b) { return _mm256_and_si256(a, b); }
    template <int kShift>
    static I shl64(I a) {
        return _mm256_slli_epi64(a, kShift);
    }
    static I gather(const std::uint64_t* table, I i) {
        return _mm256_i64gather_epi64(reinterpret_cast<const long long*>(table), i, 8);
    }
};

}  // namespace

SampleSum box_kernel_avx2(const BoxKernelArgs& args, double qx, double qy) {
    return credit_sample<Avx2Lanes>(args, qx, qy);
}

}  // namespace samplemap::detail
