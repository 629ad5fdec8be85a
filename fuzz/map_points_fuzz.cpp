// A map reader on arbitrary bytes, built once per format (SAMPLEMAP_FUZZ_MAP_NAME names the
// file: .ply, .pcd, .txt): points within the coordinate bound every reader shares, which the
// index `evaluate` builds on them accepts, or InputError.
#include <cstdlib>

#include "fuzz_input.h"
#include "samplemap/io/input_error.h"
#include "samplemap/io/point_file_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    try {
        const std::vector<Eigen::Vector2d> points = samplemap::parse_point_file(
            samplemap::fuzz::bytes_of(data, size), SAMPLEMAP_FUZZ_MAP_NAME);
        samplemap::fuzz::check_map_points(points);
    } catch (const samplemap::InputError&) {
    }
    return 0;
}
