// The CARMEN text parser on arbitrary bytes: it parses or throws InputError, and every scan it
// returns passes the reader's checks.
#include <cstdlib>

#include "fuzz_input.h"
#include "io/scan_checks.h"
#include "samplemap/io/carmen_reader.h"
#include "samplemap/io/input_error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text = samplemap::fuzz::bytes_of(data, size);
    try {
        const samplemap::ScanLog log = samplemap::parse_carmen(text, "fuzz.log");
        for (const samplemap::Scan& scan : log.scans)
            if (!samplemap::scan_problem(scan).empty()) std::abort();
    } catch (const samplemap::InputError&) {
    }
    return 0;
}
