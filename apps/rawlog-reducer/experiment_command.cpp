// rawlog-reducer experiment: the experiments of the thesis's Chapter 5 (and Fig. 2.3) on one log,
// written as a Markdown report with PNG charts, our numbers next to the thesis's, and a verdict
// on each claim of Chapters 5 and 6.
#include <cstdio>
#include <filesystem>
#include <memory>

#include "app_options.h"
#include "commands.h"
#include "elapsed.h"
#include "experiment/measurements.h"
#include "experiment/report.h"
#include "experiment/thesis.h"
#include "io/number_text.h"
#include "io/output_files.h"
#include "printf_text.h"
#include "samplemap/output/line_chart.h"

namespace rawlog_reducer {
namespace {

const char* const kExperimentDescription =
    R"(Runs the experiments of the thesis's Chapter 5 on one log and writes DIR/report.md with PNG
charts beside it: reference sizes from gbs at --resolutions (Sec. 5.1); ic and ogs tuned to
them and fps at them, ic and fps over --seeds seeds (Fig. 5.3-5.6); k-means and fuzzy k-means
from every start (Fig. 5.7-5.11, Tables 5.1-5.6); simulated annealing from an fps model of
--sa-size samples and from its k-means and fuzzy results, with the thesis's schedule for
p0 = 37 % and 1 % (Fig. 5.12-5.14); the memory of maps and grids (Fig. 5.15); the likelihood of
two models against sigma (Fig. 2.3); and the thesis's claims with our verdicts. --thesis names
the thesis's dataset whose numbers the tables show beside ours. Every stage runs with the
learning options given, checked as reduce checks them (a budget the data cannot meet is refused
in the same words); the experiment sets only what it varies: the reducer, its resolution or
size, the seeds (from --seed up), sigma and p0. The report is the same for the same input and
flags, timings aside.)";

/// The learning options the experiment takes from the user: all but those it varies itself
/// (reducer, size, resolution, optimisers, sa_acceptance). sigma comes first in the command
/// it records, threads and the memory budget never (results do not depend on them).
const std::vector<std::string> kLearningKeys = {
    "sigma",       "sa_iterations",    "epsilon",    "max_range", "radius",
    "threshold",   "fuzzy_iterations", "sa_cooling", "sa_steps",  "sa_final_temperature",
    "sa_proposal", "sa_seconds",       "seed",       "threads",   "memory_budget_mb"};

struct ExperimentFlags {
    InputFlags input;
    LearningFlags learning;  // kLearningKeys
    std::string out;
    std::string thesis;
    ExperimentPlan plan;
    ProgressFlags progress;
};

std::string command_text(const ExperimentFlags& flags, const samplemap::LearningOptions& o) {
    // A relative input as given (it names the shared log from the repository's root); of an
    // absolute one only the file name, so that the report names no folder of this machine.
    const std::filesystem::path input(flags.input.path);
    std::string text = "rawlog-reducer experiment " +
                       (input.is_relative() ? input.string() : input.filename().string());
    if (!flags.thesis.empty()) text += " --thesis " + flags.thesis;
    text += " --out " + flags.out;
    text += " --seeds " + std::to_string(flags.plan.seeds);
    text += " --sigma " + samplemap::round_trip_decimal(o.sigma);
    const auto list = [](const std::vector<double>& v) {
        std::string s;
        for (const double x : v)
            s += (s.empty() ? "" : ",") + samplemap::round_trip_decimal(x);
        return s;
    };
    text += " --resolutions " + list(flags.plan.resolutions);
    text += " --compare-sigmas " + list(flags.plan.compare_sigmas);
    text += " --sa-size " + std::to_string(flags.plan.sa_size);
    const samplemap::LearningOptions defaults;
    for (const std::string& key : kLearningKeys) {
        if (key == "sigma" || key == "threads" || key == "memory_budget_mb") continue;
        const std::string value = samplemap::learning_option_text(o, key);
        if (value != samplemap::learning_option_text(defaults, key))
            text += " " + flag_of(key) + " " + value;
    }
    return text;
}

void run_experiment_command(const ExperimentFlags& flags) {
    const auto start = Clock::now();
    const samplemap::LearningOptions options = flags.learning.options();
    const ThesisDataset* thesis = nullptr;
    if (!flags.thesis.empty()) {
        thesis = find_thesis(flags.thesis);
        if (!thesis)
            throw UsageError("--thesis: expected intel, seattle or aces, got '" + flags.thesis +
                             "'");
    }
    if (flags.plan.resolutions.size() < 2) throw UsageError("--resolutions: give at least two");
    // Fig. 5.15 draws the two sample-map lines, and a grid level and a map per resolution.
    if (2 + 2 * flags.plan.resolutions.size() > samplemap::kMaxChartSeries)
        throw UsageError("--resolutions: at most " +
                         std::to_string((samplemap::kMaxChartSeries - 2) / 2) +
                         ", one chart line and one map each");
    const std::filesystem::path dir(flags.out);
    const std::string report_path = (dir / "report.md").string();
    check_outputs(flags.input.path, {report_path});

    const LoadedInput input = load_input(flags.input, options, flags.progress.printer());
    check_grid_resolutions(input, options.max_range, flags.plan.resolutions);
    if (flags.plan.sa_size < 2 || flags.plan.sa_size > input.samples.size() / 2)
        throw UsageError(
            format("--sa-size: must lie from 2 to half the %zu samples", input.samples.size()));
    Setting s;
    s.log = &input.log;
    s.samples = &input.samples;
    s.options = options;
    s.progress = !flags.progress.quiet;
    // Refused as soon as gbs has given the reference sizes, before the other stages run.
    Results results = run_experiment(s, flags.plan, [](const std::vector<std::size_t>& sizes) {
        for (std::size_t i = 1; i < sizes.size(); ++i)
            if (sizes[i] <= sizes[i - 1])
                throw UsageError("--resolutions: two resolutions give the same gbs size");
    });
    results.seconds = seconds_since(start);
    const Report report = write_report(results, flags.plan, s, thesis, flags.input.path,
                                       command_text(flags, options));

    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) throw samplemap::OutputError(flags.out + ": cannot create the folder: " + ec.message());
    std::vector<std::pair<std::string, std::string>> files = {{report_path, report.markdown}};
    for (const auto& [name, bytes] : report.pngs)
        files.emplace_back((dir / name).string(), bytes);
    std::vector<std::string> outputs;
    for (const auto& f : files)
        outputs.push_back(f.first);
    check_outputs(flags.input.path, outputs);
    samplemap::write_files_atomically(files);
    std::printf("wrote %s and %zu charts in %.0f s\n", report_path.c_str(), report.pngs.size(),
                seconds_since(start));
}

}  // namespace

void add_experiment_command(CLI::App& app) {
    auto flags = std::make_shared<ExperimentFlags>();
    CLI::App* command = app.add_subcommand(
        "experiment", "the thesis's Chapter 5 experiments on one log, as a Markdown report");
    command->footer(kExperimentDescription);
    flags->input.add_to(*command);
    flags->learning.add_to(*command, kLearningKeys);
    command->add_option("--out", flags->out, "write report.md and its PNG charts into DIR")
        ->type_name("DIR")
        ->required();
    command
        ->add_option("--thesis", flags->thesis,
                     "the thesis's dataset to show beside ours: intel, seattle or aces")
        ->type_name("NAME");
    add_reals(*command, "--resolutions", flags->plan.resolutions, 1e-3, 100,
              "gbs resolutions giving the reference sizes, metres");
    add_reals(*command, "--compare-sigmas", flags->plan.compare_sigmas, 1e-3, 10,
              "other sigmas the main table is repeated at, metres");
    command->add_option("--seeds", flags->plan.seeds, "seeds of ic and fps (default 5)")
        ->check(CLI::Range(1, 100));
    command
        ->add_option("--sa-size", flags->plan.sa_size,
                     "size of the fps model annealing starts from (default 4500)")
        ->check(CLI::Range(std::size_t{2}, std::size_t{1} << 32));
    flags->progress.add_to(*command);
    command->callback([flags] { run_experiment_command(*flags); });
}

}  // namespace rawlog_reducer
