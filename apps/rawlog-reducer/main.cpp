// rawlog-reducer: learns sample-based maps from aligned 2-D laser logs.
//
// Exit status: 0 done, 1 bad input or output (one line naming the file; also an input too
// large for the memory there is), 2 bad usage (one line naming the flag: also an option the
// data or the machine cannot meet, such as a memory budget too small for the data or too large
// for the machine's memory), 3 an internal error.
#include <cstdio>
#include <exception>
#include <new>
#include <string>

#include "app_options.h"
#include "commands.h"
#include "io/output_files.h"
#include "samplemap/io/input_error.h"
#include "samplemap/learning/learning_options.h"
#include "samplemap/version.h"

namespace {

int usage_error(const CLI::App& app, const std::string& what) {
    std::string command = "rawlog-reducer";
    for (const CLI::App* sub : app.get_subcommands())
        command += " " + sub->get_name();
    std::fprintf(stderr, "%s: %s (see %s --help)\n", command.c_str(), what.c_str(),
                 command.c_str());
    return 2;
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app(
        "Learns sample-based maps (subsets of a robot's laser end-points) from aligned 2-D laser "
        "logs: CARMEN .log/.clf, MRPT .rawlog and .simplemap, gzipped or not.",
        "rawlog-reducer");
    app.set_version_flag("--version", std::string("rawlog-reducer ") + SAMPLEMAP_VERSION_STRING);
    app.require_subcommand(1);
    app.footer("rawlog-reducer COMMAND --help shows a command's options.");
    rawlog_reducer::add_info_command(app);
    rawlog_reducer::add_reduce_command(app);
    rawlog_reducer::add_size_command(app);
    rawlog_reducer::add_memory_command(app);
    rawlog_reducer::add_evaluate_command(app);
    rawlog_reducer::add_experiment_command(app);
    rawlog_reducer::add_score_poses_command(app);
    try {
        app.parse(argc, argv);  // runs the chosen command's callback
        return 0;
    } catch (const CLI::Success& e) {  // --help, --version
        return app.exit(e);
    } catch (const CLI::ExtrasError& e) {
        // CLI11 says "The following arguments were not expected: X Y", but 2.1 lists them in
        // reverse ("0.1 --radiuss" for --radiuss 0.1): name them as they were given.
        std::string extras;
        for (const std::string& arg : app.remaining(true))
            extras += (extras.empty() ? "" : " ") + arg;
        if (extras.empty()) {
            const std::string what = e.what();
            extras = what.substr(what.find(": ") + 2);
        }
        return usage_error(app, "unknown option or extra argument: " + extras);
    } catch (const CLI::ParseError& e) {
        if (argc < 2) {
            std::fputs(app.help().c_str(), stderr);
            return 2;
        }
        return usage_error(app, e.what());
    } catch (const rawlog_reducer::UsageError& e) {
        return usage_error(app, e.what());
    } catch (const samplemap::OptionError& e) {
        return usage_error(app, rawlog_reducer::flag_of(e.key()) + ": " + e.problem());
    } catch (const samplemap::MemoryBudgetError& e) {
        return usage_error(
            app, rawlog_reducer::flag_of("memory_budget_mb") + ": " + e.what() + "; raise it");
    } catch (const std::bad_alloc&) {
        // Reading an input that does not fit is an InputError (InputFlags::read); what runs
        // out later was admitted by the budgets.
        return usage_error(app,
                           "out of memory: this machine has less than --memory-budget-mb "
                           "and --max-input-mb allow; lower them");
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
