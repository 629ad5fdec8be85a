// Lane types for the kernels of box_kernel.h in the library's own instruction set: one double at
// a time (portable) and two (SSE2, part of every x86-64). The wider ones live in TUs of their own
// (box_kernel_avx2.cpp, box_kernel_avx512.cpp).
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace samplemap::detail {

struct ScalarLanes {
    using D = double;
    using I = std::uint64_t;
    static constexpr std::size_t kWidth = 1;
    static D set1(double v) { return v; }
    static D load(const double* p) { return *p; }
    static void store(double* p, D v) { *p = v; }
    static D add(D a, D b) { return a + b; }
    static D sub(D a, D b) { return a - b; }
    static D mul(D a, D b) { return a * b; }
    static D max(D a, D b) { return a > b ? a : b; }
    static D min(D a, D b) { return a < b ? a : b; }
    static D keep_at_least(D v, D least) { return v >= least ? v : 0.0; }
    static I set1_64(std::uint64_t v) { return v; }
    static I bits(D v) {
        I b;
        std::memcpy(&b, &v, sizeof b);
        return b;
    }
    static D from_bits(I b) {
        D v;
        std::memcpy(&v, &b, sizeof v);
        return v;
    }
    static I add64(I a, I b) { return a + b; }
    static I sub64(I a, I b) { return a - b; }
    static I and64(I a, I b) { return a & b; }
    template <int kShift>
    static I shl64(I a) {
        return a << kShift;
    }
    static I gather(const std::uint64_t* table, I i) { return table[i]; }
};

#if defined(__SSE2__)
struct Sse2Lanes {
    using D = __m128d;
    using I = __m128i;
    static constexpr std::size_t kWidth = 2;
    static D set1(double v) { return _mm_set1_pd(v); }
    static D load(const double* p) { return _mm_loadu_pd(p); }
    static void store(double* p, D v) { _mm_storeu_pd(p, v); }
    static D add(D a, D b) { return _mm_add_pd(a, b); }
    static D sub(D a, D b) { return _mm_sub_pd(a, b); }
    static D mul(D a, D b) { return _mm_mul_pd(a, b); }
    static D max(D a, D b) { return _mm_max_pd(a, b); }
    static D min(D a, D b) { return _mm_min_pd(a, b); }
    static D keep_at_least(D v, D least) { return _mm_and_pd(v, _mm_cmpge_pd(v, least)); }
    static I set1_64(std::uint64_t v) { return _mm_set1_epi64x(static_cast<long long>(v)); }
    static I bits(D v) { return _mm_castpd_si128(v); }
    static D from_bits(I b) { return _mm_castsi128_pd(b); }
    static I add64(I a, I b) { return _mm_add_epi64(a, b); }
    static I sub64(I a, I b) { return _mm_sub_epi64(a, b); }
    static I and64(I a, I b) { return _mm_and_si128(a, b); }
    template <int kShift>
    static I shl64(I a) {
        return _mm_slli_epi64(a, kShift);
    }
    static I gather(const std::uint64_t* table, I i) {
        const auto i0 = static_cast<std::size_t>(_mm_cvtsi128_si64(i));
        const auto i1 = static_cast<std::size_t>(_mm_cvtsi128_si64(_mm_unpackhi_epi64(i, i)));
        return _mm_set_epi64x(static_cast<long long>(table[i1]), static_cast<long long>(table[i0]));
    }
};
/// The widest lanes of the library's own instruction set.
using NativeLanes = Sse2Lanes;
#else
using NativeLanes = ScalarLanes;
#endif

}  // namespace samplemap::detail
