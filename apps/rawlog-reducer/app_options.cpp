#include "app_options.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <new>
#include <utility>

#include "io/number_text.h"
#include "io/output_files.h"
#include "memory_figures.h"
#include "samplemap/geometry/projection.h"
#include "samplemap/io/file_reader.h"
#include "samplemap/io/input_error.h"
#include "samplemap/learning/stage_options.h"
#include "samplemap/mrpt/log_reader.h"
#include "samplemap/mrpt/scan_alignment.h"
#include "samplemap/mrpt/scan_conversion.h"

namespace rawlog_reducer {

void print_json(const Json& value) {
    // Non-finite numbers become null, as JSON has none; bytes that are not UTF-8 (a file name)
    // are replaced rather than refused.
    std::cout << value.dump(-1, ' ', false, Json::error_handler_t::replace) << '\n';
}

Json options_json(const samplemap::LearningOptions& options) {
    Json json = Json::object();
    for (const auto& [key, text] : samplemap::recorded_learning_options(options))
        json[key] = text;
    return json;
}

Json stages_json(const std::vector<samplemap::OptimiserStage>& stages, bool seconds) {
    Json json = Json::array();
    for (const samplemap::OptimiserStage& stage : stages) {
        Json entry = {{"name", samplemap::optimiser_name(stage.optimiser)},
                      {"iterations", stage.iterations},
                      {"log_likelihood_before", stage.log_likelihood_before},
                      {"log_likelihood_after", stage.log_likelihood_after}};
        if (seconds) entry["seconds"] = stage.seconds;
        json.push_back(entry);
    }
    return json;
}

std::string flag_of(const std::string& key) {
    std::string flag = "--" + key;
    for (char& c : flag)
        if (c == '_') c = '-';
    return flag;
}

void LearningFlags::add_to(CLI::App& command, const std::vector<std::string>& keys) {
    for (const samplemap::LearningOptionKey& k : samplemap::learning_option_keys()) {
        if (!keys.empty() && std::find(keys.begin(), keys.end(), k.key) == keys.end()) continue;
        std::string names = flag_of(k.key);
        if (!k.alias.empty()) names += "," + flag_of(k.alias);
        flag_[k.key] = command.add_option(names, text_[k.key], k.help)->type_name(k.value);
    }
}

bool LearningFlags::given(const std::string& key) const {
    const auto it = flag_.find(key);
    return it != flag_.end() && it->second->count() > 0;
}

samplemap::LearningOptions LearningFlags::options() const {
    samplemap::LearningOptions options;
    std::vector<std::pair<std::string, std::string>> texts;
    for (const auto& [key, text] : text_)
        if (given(key)) texts.emplace_back(key, text);
    samplemap::set_learning_options(options, texts);  // OptionError: a usage error (main)
    samplemap::validate(options);
    return options;
}

namespace {

double checked_real(const std::string& name, const std::string& text, double lo, double hi) {
    const auto v = samplemap::parse_real(text);
    if (!v) throw CLI::ValidationError(name, "expected a number, got '" + text + "'");
    if (!(*v >= lo && *v <= hi))
        throw CLI::ValidationError(name, "must lie from " + samplemap::round_trip_decimal(lo) +
                                             " to " + samplemap::round_trip_decimal(hi));
    return *v;
}

}  // namespace

void add_real(CLI::App& command, const std::string& name, double& value, double lo, double hi,
              const std::string& help) {
    command
        .add_option_function<std::string>(
            name,
            [&value, name, lo, hi](const std::string& text) {
                value = checked_real(name, text, lo, hi);
            },
            help + " (default " + samplemap::round_trip_decimal(value) + "; from " +
                samplemap::round_trip_decimal(lo) + " to " + samplemap::round_trip_decimal(hi) +
                ")")
        ->type_name("X");
}

void add_reals(CLI::App& command, const std::string& name, std::vector<double>& values, double lo,
               double hi, const std::string& help) {
    std::string defaults;
    for (const double v : values)
        defaults += (defaults.empty() ? "" : ",") + samplemap::round_trip_decimal(v);
    command
        .add_option_function<std::vector<std::string>>(
            name,
            [&values, name, lo, hi](const std::vector<std::string>& texts) {
                values.clear();
                for (const std::string& text : texts)
                    values.push_back(checked_real(name, text, lo, hi));
            },
            help + " (default " + defaults + "; each from " + samplemap::round_trip_decimal(lo) +
                " to " + samplemap::round_trip_decimal(hi) + ")")
        ->delimiter(',')
        ->type_name("LIST");
}

void InputFlags::add_to(CLI::App& command) {
    command
        .add_option("INPUT", path,
                    "CARMEN .log/.clf, MRPT .rawlog or .simplemap (plain, gzip or bzip2)")
        ->required();
    command.add_flag(
        "--accept-odometry", accept_odometry,
        "accept a log whose poses are raw odometry, not aligned (an MRPT rawlog, a raw "
        "CARMEN log)");
    command
        .add_option("--align", align,
                    "align the scans first, their poses taken as odometry (so logs of raw "
                    "odometry are accepted): icp (MRPT's CMetricMapBuilderICP, no loop closing), "
                    "slam (scan matching, loop closing and MRPT's pose-graph optimiser; "
                    "docs/slam-alignment.md), or none")
        ->check(CLI::IsMember({"none", "icp", "slam"}))
        ->type_name("METHOD");
    command
        .add_option_function<std::string>(
            "--fix-aperture",
            [this](const std::string& text) {
                aperture_degrees = checked_real("--fix-aperture", text, 1, 360);
            },
            "read MRPT scans as spread over DEG degrees, whatever aperture they store (from 1 to "
            "360; for files from MRPT's carmen2simplemap, 180)")
        ->type_name("DEG");
    add_real(command, "--max-input-mb", max_input_mb, 1, 1 << 20,
             "the most MiB the input may hold, before and after decompression");
}

std::string InputFlags::read() const {
    return read(path);
}

std::string InputFlags::read(const std::string& file) const {
    try {
        return samplemap::read_input_file(file, static_cast<std::size_t>(max_input_mb * (1 << 20)));
    } catch (const std::bad_alloc&) {
        // The file is at fault: within the limit, yet more than this machine can hold.
        throw samplemap::InputError::at(
            file, "too large to hold in this machine's memory; --max-input-mb (" +
                      samplemap::round_trip_decimal(max_input_mb) + ") bounds what is read");
    }
}

namespace {

/// Why `log` has no sample (Eq. 2.1 keeps readings with 0 < d <= max range): every reading a
/// no-return, named by its value when the reader knows it, or none in range.
samplemap::InputError no_samples(const std::string& path, const samplemap::ScanLog& log,
                                 double max_range) {
    const bool all_no_return = std::all_of(log.scans.begin(), log.scans.end(), [](const auto& s) {
        return std::all_of(s.ranges.begin(), s.ranges.end(), samplemap::is_no_return);
    });
    const bool any_reading = std::any_of(log.scans.begin(), log.scans.end(),
                                         [](const auto& s) { return !s.ranges.empty(); });
    if (all_no_return && any_reading && log.no_return_range > 0)
        return samplemap::InputError::at(
            path, "no samples: every reading is the no-return value " +
                      samplemap::round_trip_decimal(log.no_return_range) + " m");
    if (all_no_return && any_reading)
        return samplemap::InputError::at(path, "no samples: every reading is a no-return");
    return samplemap::InputError::at(path, "no samples: no reading with 0 < d <= " +
                                               samplemap::round_trip_decimal(max_range) + " m");
}

}  // namespace

LoadedInput load_input(const InputFlags& input, const samplemap::LearningOptions& options,
                       const samplemap::ProgressCallback& progress) {
    return load_input(input, input.read(), options, progress);
}

LoadedInput load_input(const InputFlags& input, const std::string& bytes,
                       const samplemap::LearningOptions& options,
                       const samplemap::ProgressCallback& progress) {
    const double max_range = options.max_range;
    LoadedInput loaded;
    samplemap::mrpt_adapter::ReadOptions read_options;
    const bool align = input.align != "none";
    read_options.accept_odometry = input.accept_odometry || align;
    read_options.memory = samplemap::memory_budget(options);
    if (input.aperture_degrees) read_options.aperture = *input.aperture_degrees * M_PI / 180.0;
    loaded.log = samplemap::mrpt_adapter::parse_log(bytes, input.path, read_options);
    for (const std::string& warning : loaded.log.warnings)
        std::fprintf(stderr, "rawlog-reducer: warning: %s\n",
                     samplemap::printable_text(warning).c_str());
    if (input.align == "icp") {
        samplemap::mrpt_adapter::IcpAlignmentOptions align_options;
        align_options.range = samplemap::projection_options(options);
        samplemap::mrpt_adapter::AlignedLog aligned =
            samplemap::mrpt_adapter::align_scans_icp(loaded.log, align_options, progress);
        loaded.log = std::move(aligned.log);
        loaded.icp_rejected = aligned.icp_rejected;
    } else if (input.align == "slam") {
        // Its own range of beams (SlamAlignmentOptions::range): what it matches is not a map.
        samplemap::mrpt_adapter::AlignedLog aligned =
            samplemap::mrpt_adapter::align_scans_slam(loaded.log, {}, progress);
        loaded.log = std::move(aligned.log);
        loaded.icp_rejected = aligned.icp_rejected;
        loaded.loops = aligned.loops;
    }
    loaded.samples = samplemap::project(loaded.log, samplemap::projection_options(options));
    if (loaded.samples.empty()) throw no_samples(input.path, loaded.log, max_range);
    return loaded;
}

void warn_if_other_data(const std::string& map_path, const std::string& learned_from,
                        std::uint64_t learned_samples, const std::string& input_path,
                        std::size_t samples) {
    if (learned_from.empty()) return;
    const std::string input_name = std::filesystem::path(input_path).filename().string();
    if (learned_from == input_name && learned_samples == samples) return;
    std::fprintf(stderr,
                 "rawlog-reducer: warning: %s was learned from %s (%llu samples), not from %s "
                 "(%zu samples)\n",
                 samplemap::printable_text(map_path).c_str(),
                 samplemap::printable_text(learned_from).c_str(),
                 static_cast<unsigned long long>(learned_samples),
                 samplemap::printable_text(input_name).c_str(), samples);
}

void check_grid_resolutions(const LoadedInput& input, double max_range,
                            const std::vector<double>& resolutions) {
    samplemap::mrpt_adapter::check_mrpt_scans(input.log);
    const samplemap::BoundingBox reach =
        reach_box(input.log, samplemap::bounding_box(input.samples.points), max_range);
    for (const double resolution : resolutions)
        if (const std::string problem = grid_resolution_problem(reach, resolution);
            !problem.empty())
            throw UsageError("--resolutions: " + problem);
}

bool same_file(const std::string& a, const std::string& b) {
    std::error_code ec;
    if (std::filesystem::equivalent(a, b, ec)) return true;
    // A path that cannot be resolved (too long, say) is not the same file as another: both
    // failures would give one empty path.
    const std::filesystem::path canonical_a = std::filesystem::weakly_canonical(a, ec);
    if (ec) return false;
    const std::filesystem::path canonical_b = std::filesystem::weakly_canonical(b, ec);
    return !ec && canonical_a == canonical_b;
}

void check_outputs(const std::string& input, const std::vector<std::string>& outputs) {
    for (std::size_t i = 0; i < outputs.size(); ++i) {
        samplemap::check_output_path(outputs[i]);
        if (same_file(outputs[i], input))
            throw UsageError("output " + outputs[i] + " would overwrite the input");
        for (std::size_t j = 0; j < i; ++j)
            if (same_file(outputs[i], outputs[j]))
                throw UsageError("outputs " + outputs[j] + " and " + outputs[i] +
                                 " are the same file");
    }
}

void ProgressFlags::add_to(CLI::App& command) {
    command.add_flag("--quiet", quiet, "no progress on stderr (warnings and results stay)");
}

bool ProgressFlags::shown() const {
    return !quiet && isatty(STDERR_FILENO);
}

samplemap::ProgressCallback ProgressFlags::printer() const {
    if (!shown()) return {};
    return [](const samplemap::ProgressUpdate& update) {
        if (update.finished)
            std::fputc('\n', stderr);
        else
            std::fprintf(stderr, "\r%s: %s\033[K", update.stage.c_str(), update.status.c_str());
    };
}

}  // namespace rawlog_reducer
