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
    /// A log whose poses are the robot's raw odometry (ScanLog::poses_are_odometry: an MRPT
    /// rawlog, a raw CARMEN log) is not aligned, and a map built from it is smeared. It is
    /// refused unless this is set.
    bool accept_odometry = false;
};

/// Reads a CARMEN log (.log/.clf); gzip and the format are recognised from the content
/// (detect_format()). Throws InputError with one line naming the file for anything it cannot
/// use, an MRPT file included (the line says that reading it needs samplemap's MRPT library),
/// and a raw CARMEN log unless LogReadOptions::accept_odometry.
ScanLog read_log(const std::string& path, const LogReadOptions& options = {});

/// read_log() of a file's bytes (gunzipped), read by the caller; `path` names it in errors.
ScanLog parse_log(const std::string& bytes, const std::string& path,
                  const LogReadOptions& options = {});

}  // namespace samplemap
