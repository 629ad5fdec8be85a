// The sub-commands of rawlog-reducer. Each takes the arguments after its name and returns the
// process exit code; bad input surfaces as samplemap::InputError, bad usage as UsageError.
#pragma once

#include <string>
#include <vector>

namespace rawlog_reducer {

struct Command {
    const char* name;
    const char* summary;
    int (*run)(const std::vector<std::string>& args);
};

extern const Command kInfoCommand;
extern const Command kReduceCommand;
extern const Command kSizeCommand;

}  // namespace rawlog_reducer
