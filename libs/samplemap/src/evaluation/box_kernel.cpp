#include "evaluation/box_kernel.h"

#include <cstdlib>
#include <cstring>

#include "evaluation/lanes.h"

namespace samplemap::detail {

#if defined(SAMPLEMAP_WIDE_KERNELS)
// Defined in box_kernel_avx2.cpp and box_kernel_avx512.cpp, compiled for those instruction sets.
SampleSum box_kernel_avx2(const BoxKernelArgs& args, double qx, double qy);
SampleSum box_kernel_avx512(const BoxKernelArgs& args, double qx, double qy);
#endif

namespace {

SampleSum box_kernel_native(const BoxKernelArgs& args, double qx, double qy) {
    return credit_sample<NativeLanes>(args, qx, qy);
}

bool always() {
    return true;
}

struct Entry {
    const char* name;
    BoxKernel kernel;
    bool (*supported)();
};

const Entry kKernels[] = {
#if defined(__SSE2__)
    {"sse2", &box_kernel_native, &always},
#else
    {"scalar", &box_kernel_native, &always},
#endif
#if defined(SAMPLEMAP_WIDE_KERNELS)
    {"avx2", &box_kernel_avx2,
     [] {
         __builtin_cpu_init();
         return static_cast<bool>(__builtin_cpu_supports("avx2"));
     }},
    {"avx512", &box_kernel_avx512,
     [] {
         __builtin_cpu_init();
         return static_cast<bool>(__builtin_cpu_supports("avx512f"));
     }},
#endif
};

}  // namespace

std::size_t box_kernel_count() {
    return sizeof kKernels / sizeof kKernels[0];
}

NamedBoxKernel box_kernel(std::size_t which) {
    const Entry& entry = kKernels[which];
    return {entry.name, entry.kernel, entry.supported()};
}

BoxKernel chosen_box_kernel() {
    const char* const asked = std::getenv("SAMPLEMAP_BOX_KERNEL");
    std::size_t best = 0;
    for (std::size_t k = 1; k < box_kernel_count(); ++k)
        if (kKernels[k].supported()) best = k;
    if (asked != nullptr)
        for (std::size_t k = 0; k < box_kernel_count(); ++k)
            if (std::strcmp(asked, kKernels[k].name) == 0 && kKernels[k].supported()) best = k;
    return kKernels[best].kernel;
}

}  // namespace samplemap::detail
