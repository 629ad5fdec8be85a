// Our reader of MRPT rawlogs and simplemaps on arbitrary bytes (seeded with real archives):
// a log of checked scans, or InputError. MRPT 2.5's own deserialisers can crash on some
// corrupt archives; such a crash inside MRPT is reported, not hidden.
#include <cstdlib>

#include "fuzz_input.h"
#include "samplemap/io/input_error.h"
#include "samplemap/io/scan_checks.h"
#include "samplemap/mrpt/log_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    samplemap::mrpt_adapter::ReadOptions options;
    options.accept_odometry = true;
    try {
        const samplemap::ScanLog log = samplemap::mrpt_adapter::parse_log(
            samplemap::fuzz::bytes_of(data, size), "fuzz", options);
        for (const samplemap::Scan& scan : log.scans)
            if (!samplemap::scan_problem(scan).empty()) std::abort();
    } catch (const samplemap::InputError&) {
    }
    return 0;
}
