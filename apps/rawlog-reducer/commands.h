// The sub-commands of rawlog-reducer, each added to the application with its flags and a
// callback that runs it. Bad input surfaces as samplemap::InputError, bad usage as UsageError,
// or as samplemap::OptionError or MemoryBudgetError from the learning options.
#pragma once

#include <CLI/CLI.hpp>

namespace rawlog_reducer {

void add_evaluate_command(CLI::App& app);
void add_experiment_command(CLI::App& app);
void add_info_command(CLI::App& app);
void add_memory_command(CLI::App& app);
void add_reduce_command(CLI::App& app);
void add_score_poses_command(CLI::App& app);
void add_size_command(CLI::App& app);

}  // namespace rawlog_reducer
