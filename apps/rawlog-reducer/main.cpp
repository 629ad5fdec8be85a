// rawlog-reducer: learns sample-based maps from aligned 2-D laser logs.
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>
#include <vector>

#include "command_line.h"
#include "commands.h"
#include "samplemap/io/input_error.h"
#include "samplemap/io/output_files.h"

namespace {

using rawlog_reducer::Command;

const Command* const kCommands[] = {&rawlog_reducer::kInfoCommand, &rawlog_reducer::kReduceCommand,
                                    &rawlog_reducer::kSizeCommand};

void print_usage(std::FILE* out) {
    std::fputs(
        "usage: rawlog-reducer COMMAND [options]\n\n"
        "Learns sample-based maps (subsets of a robot's laser end-points) from aligned 2-D\n"
        "laser logs: CARMEN .log/.clf, MRPT .rawlog and .simplemap, gzipped or not.\n\n"
        "commands:\n",
        out);
    for (const Command* c : kCommands)
        std::fprintf(out, "  %-10s %s\n", c->name, c->summary);
    std::fputs("\nrawlog-reducer COMMAND --help shows a command's options.\n", out);
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 2) {
        print_usage(stderr);
        return 2;
    }
    const std::string name = argv[1];
    if (name == "-h" || name == "--help" || name == "help") {
        print_usage(stdout);
        return 0;
    }
    for (const Command* command : kCommands) {
        if (name != command->name) continue;
        try {
            return command->run(std::vector<std::string>(argv + 2, argv + argc));
        } catch (const rawlog_reducer::UsageError& e) {
            std::fprintf(stderr, "rawlog-reducer %s: %s (see rawlog-reducer %s --help)\n",
                         command->name, e.what(), command->name);
            return 2;
        } catch (const samplemap::InputError& e) {
            std::fprintf(stderr, "rawlog-reducer: error: %s\n", e.what());
            return 1;
        } catch (const samplemap::OutputError& e) {
            std::fprintf(stderr, "rawlog-reducer: error: %s\n", e.what());
            return 1;
        } catch (const std::exception& e) {
            std::fprintf(stderr, "rawlog-reducer: internal error: %s\n", e.what());
            return 3;
        }
    }
    std::fprintf(stderr, "rawlog-reducer: unknown command '%s' (see rawlog-reducer --help)\n",
                 name.c_str());
    return 2;
}
