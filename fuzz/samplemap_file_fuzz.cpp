// The .samplemap loader on arbitrary bytes: a map whose options pass the option table's limits,
// whose points lie within the readers' coordinate bound and whose free space answers, or
// InputError, and the map it was
// loading into unchanged.
#include <cstdlib>

#include "fuzz_input.h"
#include "samplemap/io/input_error.h"
#include "samplemap/mrpt/CSampleBasedMap.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    samplemap::mrpt_adapter::CSampleBasedMap map;
    map.setPoints({{1.0, 2.0}}, {"before", 1});
    try {
        map.loadFromData(samplemap::fuzz::bytes_of(data, size), "fuzz.samplemap");
        samplemap::validate(map.learningOptions);  // throws (and so aborts) if it slipped in
        if (!map.likelihoodOptions.problem().empty()) std::abort();
        samplemap::fuzz::check_map_points(map.points());
        // A free space that loaded answers its queries: its last free cell is free.
        if (const auto& free_space = map.learningReport().free_space)
            if (free_space->free_cells() > 0 &&
                !free_space->is_free_cell(free_space->free_cell(free_space->free_cells() - 1)))
                std::abort();
    } catch (const samplemap::InputError&) {
        if (map.points().size() != 1 || map.input().name != "before") std::abort();
    }
    return 0;
}
