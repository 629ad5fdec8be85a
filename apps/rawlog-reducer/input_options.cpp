#include "input_options.h"

#include "samplemap/mrpt/log_reader.h"

namespace rawlog_reducer {

const char* const kInputOptionsHelp =
    "  --max-range M       longest range that becomes a sample, metres (default 10)\n"
    "  --accept-odometry   accept an MRPT rawlog whose poses are raw odometry (not aligned)\n";

OptionSpec with_input_options(OptionSpec spec) {
    spec.flags.insert("--accept-odometry");
    spec.values.insert("--max-range");
    return spec;
}

LoadedInput load_input(const std::string& path, const CommandLine& cli) {
    LoadedInput input;
    input.ranges.max_range = cli.number("--max-range", input.ranges.max_range);
    if (!(input.ranges.max_range > 0)) throw UsageError("--max-range must be positive");
    samplemap::mrpt_adapter::ReadOptions read_options;
    read_options.accept_odometry = cli.flag("--accept-odometry");
    input.log = samplemap::mrpt_adapter::read_log(path, read_options);
    input.samples = samplemap::project(input.log, input.ranges);
    return input;
}

}  // namespace rawlog_reducer
