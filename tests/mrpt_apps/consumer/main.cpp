// Reads a log with the installed library and prints its sample count.
#include <cstdio>

#include "samplemap/geometry/projection.h"
#include "samplemap/mrpt/log_reader.h"

int main(int argc, char** argv) {
    if (argc != 2) return 2;
    const auto log = samplemap::mrpt_adapter::read_log(argv[1]);
    std::printf("%zu\n", samplemap::project(log).size());
    return 0;
}
