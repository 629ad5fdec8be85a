// How many OpenMP threads a parallel loop uses (internal to the library).
#pragma once

#include <omp.h>

#include <algorithm>

namespace samplemap {

/// Threads per processor a loop starts at most: more never speed a loop up, and each costs a
/// stack, so that `threads=1024` on a small machine would end the program inside libgomp
/// ("Thread creation failed") where no error can be caught.
constexpr int kThreadsPerProcessor = 4;

/// `requested` if positive, else all the threads OpenMP offers; at most kThreadsPerProcessor
/// per processor. Results never depend on it.
inline int thread_count(int requested) {
    const int most = kThreadsPerProcessor * std::max(1, omp_get_num_procs());
    return std::min(requested > 0 ? requested : omp_get_max_threads(), most);
}

}  // namespace samplemap
