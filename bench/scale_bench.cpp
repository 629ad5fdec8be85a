// Every reducer, k-means and fuzzy k-means at 10⁶ and 10⁷ samples, with the time and the peak
// memory of each step. The logs are copies of intel tiled on a grid (tiled_log.h). Each step
// runs in its own process (this program, started again with --step), which builds the log,
// projects it, then times the step alone; the parent reads the child's peak resident set from
// wait4(), so one step's memory never hides another's. The row "setup" is a child that only
// builds the log and its samples: its peak is the floor under every other row.
//
// Steps: gbs, ogs, ic and fps each reduce to k = 3 % of the samples (the size search of
// reduce.h; "evals" counts reducer runs); kmeans and fuzzy start from the gbs model of that
// size (written by the gbs step), with the pipeline's default options.
// Fuzzy k-means stops each independent part on its own (each copy of the log is at least one),
// so its row also gives the full E-steps that its sample evaluations amount to.
//
// Usage and defaults: scale_bench --help.
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <iterator>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "bench_data.h"
#include "samplemap/learning/stage_options.h"
#include "samplemap/optimisers/fuzzy_kmeans.h"
#include "samplemap/optimisers/kmeans.h"
#include "samplemap/reducers/reduce.h"
#include "text_lists.h"
#include "tiled_log.h"

namespace {

using samplemap::bench::split;

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
    return std::chrono::duration<double>(Clock::now() - start).count();
}

struct Settings {
    std::vector<std::size_t> samples = {1000000, 10000000};
    std::vector<std::string> steps = {"gbs", "ogs", "ic", "fps", "kmeans", "fuzzy"};
    int threads = 0;
    std::uint64_t seed = 0;
    std::string step;        ///< in a child: the step it runs
    std::string model_file;  ///< the gbs model: written by gbs, read by kmeans and fuzzy
};

/// What a child prints on its last line of stdout.
struct StepResult {
    double setup_seconds = 0.0;
    double seconds = 0.0;
    std::size_t n = 0;
    std::size_t k = 0;
    int count = 0;  ///< reducer runs, or optimiser iterations
    /// fuzzy k-means: the samples its E-steps evaluated over n, the number of full E-steps they
    /// amount to (iterations + 1 if no part stopped early)
    double full_passes = 0.0;
    double cpu_seconds = 0.0;     ///< of the step, all threads
    double setup_peak_mib = 0.0;  ///< peak resident set before the step
};

std::size_t model_size(std::size_t n) {
    return static_cast<std::size_t>(0.03 * static_cast<double>(n) + 0.5);
}

void write_model(const std::string& path, const samplemap::Model& model) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(model.data()),
              static_cast<std::streamsize>(model.size() * sizeof(samplemap::SampleIndex)));
    if (!out) throw std::runtime_error("cannot write " + path);
}

samplemap::Model read_model(const std::string& path, std::size_t n) {
    std::ifstream in(path, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    samplemap::Model model(bytes.size() / sizeof(samplemap::SampleIndex));
    std::copy(bytes.begin(), bytes.end(), reinterpret_cast<char*>(model.data()));
    if (model.empty()) throw std::runtime_error(path + ": no gbs model (run the gbs step first)");
    for (const samplemap::SampleIndex i : model)
        if (i >= n) throw std::runtime_error(path + ": the gbs model is of another log");
    return model;
}

double cpu_seconds(const rusage& usage) {
    return static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
           1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

double process_cpu_seconds() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return cpu_seconds(usage);
}

/// The peak resident set of this process so far, MiB.
double process_peak_mib() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return static_cast<double>(usage.ru_maxrss) / 1024.0;  // KiB on Linux
}

/// The child: builds the log, then runs and times one step (k-means and fuzzy k-means after
/// reading their start).
StepResult run_step(const Settings& s) {
    const auto setup_start = Clock::now();
    samplemap::LearningOptions learning;
    learning.threads = s.threads;
    learning.seed = s.seed;
    samplemap::bench::TilingOptions tiling;
    tiling.samples = s.samples.front();
    tiling.ranges = samplemap::projection_options(learning);
    tiling.seed = s.seed;
    const samplemap::ScanLog log =
        samplemap::bench::tiled_log(samplemap::bench::intel_log(), tiling);
    const samplemap::SampleSet samples = samplemap::project(log, tiling.ranges);
    StepResult r;
    r.n = samples.size();
    std::vector<Eigen::Vector2d> initial;
    if (s.step == "kmeans" || s.step == "fuzzy")
        initial = samplemap::model_points(samples.points, read_model(s.model_file, r.n));
    r.setup_seconds = seconds_since(setup_start);
    r.setup_peak_mib = process_peak_mib();

    const auto start = Clock::now();
    const double cpu_start = process_cpu_seconds();
    if (s.step == "kmeans") {
        r.k = initial.size();
        r.count = samplemap::kmeans(samples.points, initial, samplemap::kmeans_options(learning))
                      .iterations;
    } else if (s.step == "fuzzy") {
        r.k = initial.size();
        const samplemap::FuzzyKMeansResult fuzzy = samplemap::fuzzy_kmeans(
            samples.points, initial, samplemap::fuzzy_kmeans_options(learning));
        r.count = fuzzy.iterations;
        r.full_passes =
            static_cast<double>(fuzzy.sample_evaluations) / static_cast<double>(samples.size());
    } else if (s.step != "setup") {
        const auto method = samplemap::parse_reduce_method(s.step);
        if (!method) throw std::runtime_error("unknown step " + s.step);
        learning.reducer = method;
        learning.size = std::to_string(model_size(r.n));
        const samplemap::Reduction reduction =
            samplemap::reduce(log, samples, samplemap::reduce_options(learning, samples.points));
        r.k = reduction.model.size();
        r.count = reduction.evaluations;
        if (*method == samplemap::ReduceMethod::GridSampling)
            write_model(s.model_file, reduction.model);
    }
    r.seconds = seconds_since(start);
    r.cpu_seconds = process_cpu_seconds() - cpu_start;
    return r;
}

struct ChildRun {
    StepResult result;
    double peak_mib = 0.0;  ///< of the whole child
};

/// Runs this program again for one step and collects its line and its rusage.
ChildRun run_child(const Settings& s, const std::string& step, std::size_t n) {
    int out[2];
    if (pipe(out) != 0) throw std::runtime_error("pipe failed");
    const std::vector<std::string> args = {"scale_bench",
                                           "--step",
                                           step,
                                           "--samples",
                                           std::to_string(n),
                                           "--threads",
                                           std::to_string(s.threads),
                                           "--seed",
                                           std::to_string(s.seed),
                                           "--model-file",
                                           s.model_file};
    const pid_t pid = fork();
    if (pid < 0) throw std::runtime_error("fork failed");
    if (pid == 0) {
        dup2(out[1], STDOUT_FILENO);
        close(out[0]);
        close(out[1]);
        std::vector<char*> argv;
        for (const std::string& a : args)
            argv.push_back(const_cast<char*>(a.c_str()));
        argv.push_back(nullptr);
        execv("/proc/self/exe", argv.data());
        _exit(127);
    }
    close(out[1]);
    std::string text;
    char buffer[4096];
    for (ssize_t got; (got = read(out[0], buffer, sizeof buffer)) > 0;)
        text.append(buffer, static_cast<std::size_t>(got));
    close(out[0]);
    int status = 0;
    rusage usage{};
    wait4(pid, &status, 0, &usage);
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
        throw std::runtime_error("step " + step + " failed (status " + std::to_string(status) +
                                 ")");
    ChildRun run;
    StepResult& r = run.result;
    if (std::sscanf(text.c_str(), "%lf %lf %lf %lf %zu %zu %d %lf", &r.setup_seconds,
                    &r.setup_peak_mib, &r.seconds, &r.cpu_seconds, &r.n, &r.k, &r.count,
                    &r.full_passes) != 8)
        throw std::runtime_error("step " + step + ": unreadable result '" + text + "'");
    run.peak_mib = static_cast<double>(usage.ru_maxrss) / 1024.0;  // KiB on Linux
    return run;
}

constexpr const char* usage =
    "Usage: scale_bench [--samples N,...] [--steps gbs,ogs,ic,fps,kmeans,fuzzy] [--threads T]\n"
    "                   [--seed S]\n"
    "Takes tiled copies of intel (from $SAMPLEMAP_DATA_DIR/carmen, default ../shared/datasets)\n"
    "of N samples through each step in a process of its own and prints its wall and CPU time and\n"
    "peak resident memory. Defaults: --samples 1000000,10000000, every step, all threads, seed "
    "0.\n";

/// Empty when the program should print `usage` and stop.
std::optional<Settings> parse(int argc, char** argv) {
    Settings s;
    for (int a = 1; a < argc; ++a) {
        const std::string arg = argv[a];
        if (arg == "--help" || arg == "-h") return std::nullopt;
        if (a + 1 >= argc) throw std::runtime_error("missing value after " + arg);
        const std::string value = argv[++a];
        if (arg == "--samples") {
            s.samples.clear();
            for (const std::string& n : split(value, ','))
                s.samples.push_back(std::stoul(n));
        } else if (arg == "--steps") {
            s.steps = split(value, ',');
        } else if (arg == "--threads") {
            s.threads = std::stoi(value);
        } else if (arg == "--seed") {
            s.seed = std::stoull(value);
        } else if (arg == "--step") {
            s.step = value;
        } else if (arg == "--model-file") {
            s.model_file = value;
        } else {
            throw std::runtime_error("unknown argument " + arg + " (see --help)");
        }
    }
    return s;
}

}  // namespace

int main(int argc, char** argv) {
    try {
        const std::optional<Settings> settings = parse(argc, argv);
        if (!settings) {
            std::fputs(usage, stdout);
            return 0;
        }
        Settings s = *settings;
        if (!s.step.empty()) {
            const StepResult r = run_step(s);
            std::printf("%.6f %.3f %.6f %.6f %zu %zu %d %.6f\n", r.setup_seconds, r.setup_peak_mib,
                        r.seconds, r.cpu_seconds, r.n, r.k, r.count, r.full_passes);
            return 0;
        }
        char model_file[] = "/tmp/scale_bench_model_XXXXXX";
        const int fd = mkstemp(model_file);
        if (fd < 0) throw std::runtime_error("cannot create a temporary file");
        close(fd);
        s.model_file = model_file;
        std::printf("%-7s %9s %8s %5s %9s %9s %9s %9s %9s\n", "step", "n", "k", "evals", "seconds",
                    "cpu s", "peak MiB", "setup s", "setup MiB");
        for (const std::size_t n : s.samples) {
            std::vector<std::string> steps = {"setup"};
            steps.insert(steps.end(), s.steps.begin(), s.steps.end());
            StepResult kmeans;
            for (const std::string& step : steps) {
                const ChildRun run = run_child(s, step, n);
                const StepResult& r = run.result;
                const bool optimiser = step == "kmeans" || step == "fuzzy";
                std::printf(
                    "%-7s %9zu %8zu %5s %9.2f %9.2f %9.1f %9.2f %9.1f", step.c_str(), r.n, r.k,
                    optimiser || step == "setup" ? "" : std::to_string(r.count).c_str(), r.seconds,
                    r.cpu_seconds, run.peak_mib, r.setup_seconds, r.setup_peak_mib);
                const double runs = std::max(r.count, 1);
                if (optimiser)
                    std::printf("  %d iterations, %.1f ms (cpu %.1f ms) each", r.count,
                                1e3 * r.seconds / runs, 1e3 * r.cpu_seconds / runs);
                else if (step != "setup")
                    std::printf("  %.2f s (cpu %.2f s) per reducer run", r.seconds / runs,
                                r.cpu_seconds / runs);
                if (step == "fuzzy")
                    std::printf(" (%.1f full E-steps, cpu %.1f ms each)", r.full_passes,
                                1e3 * r.cpu_seconds / std::max(r.full_passes, 1.0));
                if (step == "kmeans") kmeans = r;
                if (step == "fuzzy" && kmeans.seconds > 0.0)
                    std::printf(", %.1fx k-means (cpu %.1fx)", r.seconds / kmeans.seconds,
                                r.cpu_seconds / kmeans.cpu_seconds);
                std::printf("\n");
                std::fflush(stdout);
            }
        }
        std::remove(model_file);
        return 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "scale_bench: %s\n", e.what());
        return 1;
    }
}
