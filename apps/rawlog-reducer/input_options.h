// The input options every sub-command shares: which log, which range filter, odometry or not.
#pragma once

#include <string>

#include "command_line.h"
#include "samplemap/geometry/projection.h"
#include "samplemap/types.h"

namespace rawlog_reducer {

/// Adds --max-range and --accept-odometry to a sub-command's options.
OptionSpec with_input_options(OptionSpec spec);

/// The help lines for those options.
extern const char* const kInputOptionsHelp;

struct LoadedInput {
    samplemap::ScanLog log;
    samplemap::ProjectionOptions ranges;
    samplemap::SampleSet samples;
};

/// Reads the log at `path` and projects it with the command line's range filter. Throws
/// InputError for bad input, UsageError for bad option values.
LoadedInput load_input(const std::string& path, const CommandLine& cli);

}  // namespace rawlog_reducer
