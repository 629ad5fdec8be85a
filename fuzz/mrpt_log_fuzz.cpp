// Our reader of MRPT rawlogs and simplemaps on arbitrary bytes (seeded with real archives):
// a log of checked scans, or InputError. MRPT 2.5's own deserialisers crash or allocate what
// a corrupt size asks on some archives; they run in the reader's child process, so that is an
// InputError too. The budget stays below the fuzzer's malloc limit (its -rss_limit_mb), which
// would otherwise report the child's allocation as the input's. Coverage is counted in this
// process only: MRPT's code, run in the child, adds none.
#include <cstdlib>

#include "fuzz_input.h"
#include "io/scan_checks.h"
#include "samplemap/io/input_error.h"
#include "samplemap/mrpt/log_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    samplemap::mrpt_adapter::ReadOptions options;
    options.accept_odometry = true;
    options.memory = samplemap::MemoryBudget::mebibytes(1024);
    try {
        const samplemap::ScanLog log = samplemap::mrpt_adapter::parse_log(
            samplemap::fuzz::bytes_of(data, size), "fuzz", options);
        for (const samplemap::Scan& scan : log.scans)
            if (!samplemap::scan_problem(scan).empty()) std::abort();
    } catch (const samplemap::InputError&) {
    }
    return 0;
}
