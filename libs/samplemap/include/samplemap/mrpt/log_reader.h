// Reading any supported log into aligned scans: CARMEN text logs and MRPT's files.
#pragma once

#include <string>

#include "samplemap/io/carmen_reader.h"
#include "samplemap/io/file_reader.h"
#include "samplemap/types.h"

namespace samplemap::mrpt_adapter {

struct ReadOptions {
    CarmenOptions carmen;
    /// MRPT rawlogs only carry odometry, so their scans are not aligned and a map built from
    /// them is smeared. They are refused unless this is set.
    bool accept_odometry = false;
    /// The most bytes the file may hold, before and after gunzip.
    std::size_t max_input_bytes = kDefaultMaxInputBytes;
};

/// Reads a CARMEN log (.log/.clf), an MRPT rawlog (any of its three layouts) or an MRPT
/// simplemap (.simplemap, .simplemap.gz); gzip and the format are recognised from the content.
/// Throws InputError with one line naming the file for anything it cannot use.
ScanLog read_log(const std::string& path, const ReadOptions& options = {});

/// read_log() of a file's bytes (gunzipped), read by the caller; `path` names it in errors.
ScanLog parse_log(const std::string& bytes, const std::string& path,
                  const ReadOptions& options = {});

}  // namespace samplemap::mrpt_adapter
