// What the sub-commands share: usage errors, the input options, the learning pipeline's flags
// (generated from the library's one option table) and JSON printing.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "samplemap/learning/learn.h"
#include "samplemap/mrpt/scan_alignment.h"
#include "samplemap/types.h"

namespace rawlog_reducer {

/// A mistake in how the program was called; main prints it with a hint to --help.
class UsageError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

/// Key order as written, so that JSON reads like the text output.
using Json = nlohmann::ordered_json;

/// Prints `value` as one line of JSON on stdout.
void print_json(const Json& value);

/// The recorded learning options as an object of key: text.
Json options_json(const samplemap::LearningOptions& options);

/// Each optimiser stage of a learning report; with `seconds`, their timings too.
Json stages_json(const std::vector<samplemap::OptimiserStage>& stages, bool seconds);

/// The flag of a learning option key: "max_range" -> "--max-range".
std::string flag_of(const std::string& key);

/// Flags for learning option keys, parsed by the library's set_learning_option and
/// validate(), so that a flag is accepted or refused as the same key in an .ini or a
/// .samplemap file is.
class LearningFlags {
  public:
    /// Adds a flag for each of `keys` (every key when empty) to `command`.
    void add_to(CLI::App& command, const std::vector<std::string>& keys = {});
    /// The defaults with every flag given applied, validated; OptionError naming the key (main
    /// reports it as a usage error of its flag).
    samplemap::LearningOptions options() const;
    /// Whether the flag of `key` was given.
    bool given(const std::string& key) const;

  private:
    std::map<std::string, std::string> text_;  // key -> the flag's value
    std::map<std::string, CLI::Option*> flag_;
};

/// Adds a flag whose value is a number from `lo` to `hi`, parsed by the library's one number
/// parser; `value` holds the default and receives the flag's value.
void add_real(CLI::App& command, const std::string& name, double& value, double lo, double hi,
              const std::string& help);

/// The same for a list of such numbers, "a,b,c".
void add_reals(CLI::App& command, const std::string& name, std::vector<double>& values, double lo,
               double hi, const std::string& help);

/// The input: which log, whether raw odometry is accepted or aligned first, and how it is read.
struct InputFlags {
    std::string path;
    bool accept_odometry = false;
    /// "none", "icp" (MRPT's ICP map builder) or "slam" (scan matching with loop closing):
    /// align the scans (scan_alignment.h) before anything else, taking their poses as
    /// odometry (so odometry-only rawlogs are accepted).
    std::string align = "none";
    /// --fix-aperture: the aperture, degrees, MRPT scans are read with (ReadOptions::aperture).
    std::optional<double> aperture_degrees;
    double max_input_mb = 2048;
    /// Adds INPUT, --accept-odometry, --align, --fix-aperture and --max-input-mb to `command`.
    void add_to(CLI::App& command);
    /// The input's bytes, gunzipped, read once (so a pipe works); InputError when unreadable,
    /// larger than --max-input-mb, or too large for the memory there is.
    std::string read() const;
    /// The same for any other file the command reads, such as a map.
    std::string read(const std::string& file) const;
};

struct LoadedInput {
    samplemap::ScanLog log;  ///< aligned by --align when it was given
    samplemap::SampleSet samples;
    /// With --align icp: the scans whose match ICP rejected, left at their odometry prediction.
    std::optional<std::size_t> icp_rejected;
    /// With --align slam: what loop closing did.
    std::optional<samplemap::mrpt_adapter::LoopClosing> loops;
};

/// Reads the log, prints the reader's warnings on stderr, aligns it when --align asks (showing
/// `progress`), and projects it (Eq. 2.1) with the options' max_range; MRPT files are decoded
/// within the options' memory budget. Throws InputError for bad input and for data without a
/// single sample.
LoadedInput load_input(const InputFlags& input, const samplemap::LearningOptions& options,
                       const samplemap::ProgressCallback& progress = {});
/// The same from the input's bytes, already read.
LoadedInput load_input(const InputFlags& input, const std::string& bytes,
                       const samplemap::LearningOptions& options,
                       const samplemap::ProgressCallback& progress = {});

/// Warns on stderr (not an error: a map may be compared with other data on purpose) when a
/// map's fingerprint, the file name of the log it was learned from and that log's sample
/// count, names other data than `input_path` with `samples` samples. Maps without a
/// fingerprint (an empty name) pass.
void warn_if_other_data(const std::string& map_path, const std::string& learned_from,
                        std::uint64_t learned_samples, const std::string& input_path,
                        std::size_t samples);

/// The one check of the grid resolutions `memory` and `experiment` measure, made before any
/// work: the log's scans must go into MRPT's grid (check_mrpt_scans, InputError), and every
/// resolution must give grids that can be built where the scans reach (UsageError naming
/// --resolutions, grid_resolution_problem()).
void check_grid_resolutions(const LoadedInput& input, double max_range,
                            const std::vector<double>& resolutions);

/// True when paths `a` and `b` name the same file (or would, once created).
bool same_file(const std::string& a, const std::string& b);

/// Refuses outputs that no bytes can be written to (OutputError, samplemap::check_output_path)
/// and outputs that would overwrite the input or each other (UsageError).
void check_outputs(const std::string& input, const std::vector<std::string>& outputs);

/// --quiet, which every command has: it silences progress on stderr and nothing else.
struct ProgressFlags {
    bool quiet = false;
    /// Adds --quiet to `command`.
    void add_to(CLI::App& command);
    /// Whether progress goes to stderr: when it is a terminal and --quiet is off.
    bool shown() const;
    /// A progress line on stderr, rewritten in place, when shown(); else empty.
    samplemap::ProgressCallback printer() const;
};

}  // namespace rawlog_reducer
