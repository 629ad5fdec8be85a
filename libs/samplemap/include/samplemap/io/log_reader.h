// Reading a log into aligned scans without MRPT: CARMEN text logs, plain or gzipped. MRPT's
// files (rawlogs, simplemaps) are recognised and refused here; samplemap::mrpt_adapter's
// read_log() reads them as well.
#pragma once

#include <cstddef>
#include <string>

#include "samplemap/io/carmen_reader.h"
#include "samplemap/io/file_reader.h"
#include "samplemap/types.h"

namespace samplemap {

struct LogReadOptions {
    CarmenOptions carmen;
    /// The most bytes the file may hold, before and after gunzip.
    std::size_t max_input_bytes = kDefaultMaxInputBytes;
};

/// Reads a CARMEN log (.log/.clf); gzip and the format are recognised from the content
/// (detect_format()). Throws InputError with one line naming the file for anything it cannot
/// use, an MRPT file included (the line says that reading it needs samplemap's MRPT library).
ScanLog read_log(const std::string& path, const LogReadOptions& options = {});

/// read_log() of a file's bytes (gunzipped), read by the caller; `path` names it in errors.
ScanLog parse_log(const std::string& bytes, const std::string& path,
                  const LogReadOptions& options = {});

}  // namespace samplemap
