#include "samplemap/io/log_reader.h"

#include "io/log_format.h"
#include "io/scan_checks.h"
#include "samplemap/io/input_error.h"

namespace samplemap {

ScanLog read_log(const std::string& path, const LogReadOptions& options) {
    return parse_log(read_input_file(path, options.max_input_bytes), path, options);
}

ScanLog parse_log(const std::string& bytes, const std::string& path,
                  const LogReadOptions& options) {
    const DetectedFormat detected = detect_format(bytes);
    switch (detected.format) {
        case LogFormat::Carmen: {
            ScanLog log = parse_carmen(bytes, path, options.carmen);
            require_aligned(log, options.accept_odometry);
            return log;
        }
        case LogFormat::MrptArchive:
            throw InputError::at(path, "an MRPT file (its first object is a " +
                                           printable_excerpt(detected.first_class) +
                                           "); reading MRPT rawlogs and simplemaps needs "
                                           "samplemap's MRPT library (samplemap::samplemap)");
        case LogFormat::Unknown:
            break;
    }
    throw InputError::at(path, "not a CARMEN log, MRPT rawlog or MRPT simplemap");
}

}  // namespace samplemap
