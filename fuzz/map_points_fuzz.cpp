// The readers of other tools' point maps on arbitrary bytes, as .ply, .pcd and .txt: finite
// points or InputError.
#include <cstdlib>

#include "fuzz_input.h"
#include "samplemap/io/input_error.h"
#include "samplemap/io/point_file_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size == 0) return 0;
    const char* names[] = {"fuzz.ply", "fuzz.pcd", "fuzz.txt"};
    const std::string bytes = samplemap::fuzz::bytes_of(data + 1, size - 1);
    try {
        for (const Eigen::Vector2d& p : samplemap::parse_point_file(bytes, names[data[0] % 3]))
            if (!p.allFinite()) std::abort();
    } catch (const samplemap::InputError&) {
    }
    return 0;
}
