// How many OpenMP threads a parallel loop uses (internal to the library).
#pragma once

#include <omp.h>

namespace samplemap {

/// `requested` if positive, else all the threads OpenMP offers.
inline int thread_count(int requested) {
    return requested > 0 ? requested : omp_get_max_threads();
}

}  // namespace samplemap
