// rawlog-reducer reduce: a sample-based map from a log by one of Chapter 3's reducers.
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "command_line.h"
#include "commands.h"
#include "input_options.h"
#include "json.h"
#include "map_exports.h"
#include "samplemap/mrpt/CSampleBasedMap.h"
#include "samplemap/optimisers/optimise.h"
#include "samplemap/io/output_files.h"
#include "samplemap/reducers/reduce.h"

namespace rawlog_reducer {
namespace {

const char* const kReduceHelp =
    R"(usage: rawlog-reducer reduce INPUT --method M -o OUT.samplemap [options]

Reduces a log's samples to a sample-based map: a subset of the laser end-points, so every map
point is a real measurement (thesis Chapter 3).

methods:
  gbs   grid sampling (Alg. 3.1): per grid cell, the sample nearest the cell's centroid
  ogs   occupancy grid sampling (Alg. 3.2): as gbs, only cells whose counting-model
        occupancy hits / (hits + misses) reaches --threshold (drops moving people, noise)
  ic    incremental clustering (Alg. 3.3): seeds absorb samples within --radius
  fps   farthest-point sampling (Alg. 3.4): needs --size

options:
  -o, --output FILE   the map (.samplemap text format, see README); required
  --method M          gbs, ogs, ic or fps (required)
  --resolution R      gbs, ogs: cell size, metres (default 0.05)
  --origin X,Y        gbs, ogs: a cell corner, metres (default 0,0: cells at multiples of R)
  --threshold P       ogs: occupancy threshold psi in [0, 1] (default 0.5)
  --radius R          ic: cluster radius r_max, metres (default 0.05)
  --size K | P%       wanted map size, as a count or a percentage of the samples: fps takes it
                      directly; gbs, ogs and ic search their resolution or radius for it and
                      report the nearest size when the exact one cannot be reached
  --seed N            ic, fps: seed of the random first sample (default 0)
  --optimise LIST     then improve the map with Chapter 4's optimisers, in order, e.g.
                      --optimise kmeans,fuzzy,sa: kmeans (Alg. 4.1), fuzzy (fuzzy k-means,
                      EM, Alg. 4.2), each ending by snapping its means to distinct samples,
                      and sa (simulated annealing, Alg. 4.3, seeded by --seed), which returns
                      the best map it saw; the map keeps its size and stays a subset of the data
  --sigma S           sigma of the Gaussians (Eq. 2.7) of fuzzy k-means and of the reported
                      log-likelihood, metres (default 0.05)
  --epsilon E         fuzzy: stop when no mean moves E metres or more (default 0.01)
  --sa-cooling A      sa: t <- A t every --sa-steps moves (default 0.95, Sec. 5.4)
  --sa-steps M        sa: moves per temperature (default: the map size k)
  --sa-final-temperature T   sa: stop when t < T (default 0.05)
  --sa-acceptance P   sa: t0 makes a mean worse trial move accepted with P (default e^-1)
  --sa-proposal X     sa: uniform (the thesis's: any sample) or local (near the removed one)
  --sa-iterations N   sa: at most N moves (default: the whole schedule)
  --sa-seconds S      sa: at most S seconds (then the result depends on the machine)
  --threads N         threads for the optimisers (default: all); results do not depend on it
  --export LIST       also write OUT.ply, OUT.txt and/or a picture of the map with axes in
                      metres and a scale bar, OUT.png, OUT.svg, OUT.pdf, e.g. --export ply,svg
  --json              print a JSON summary instead of text
  --quiet             no progress on stderr
)";

// OUT.samplemap -> OUT.<extension>
std::string sibling(const std::string& output, const std::string& extension) {
    std::filesystem::path p(output);
    if (p.extension() == ".samplemap") p.replace_extension();
    return p.string() + "." + extension;
}

bool same_file(const std::string& a, const std::string& b) {
    std::error_code ec;
    if (std::filesystem::equivalent(a, b, ec)) return true;
    return std::filesystem::weakly_canonical(a, ec) == std::filesystem::weakly_canonical(b, ec);
}

int run_reduce(const std::vector<std::string>& args) {
    const CommandLine cli(args, with_input_options({{"--json", "--quiet", "--help", "-h"},
                                                    {"--method",
                                                     "-o",
                                                     "--output",
                                                     "--resolution",
                                                     "--origin",
                                                     "--threshold",
                                                     "--radius",
                                                     "--size",
                                                     "--seed",
                                                     "--export",
                                                     "--optimise",
                                                     "--sigma",
                                                     "--threads",
                                                     "--epsilon",
                                                     "--sa-cooling",
                                                     "--sa-steps",
                                                     "--sa-final-temperature",
                                                     "--sa-acceptance",
                                                     "--sa-proposal",
                                                     "--sa-iterations",
                                                     "--sa-seconds"}}));
    if (cli.flag("--help") || cli.flag("-h")) {
        std::fputs(kReduceHelp, stdout);
        std::fputs(kInputOptionsHelp, stdout);
        return 0;
    }
    if (cli.positional().size() != 1) throw UsageError("reduce needs exactly one INPUT");
    const std::string input_path = cli.positional()[0];
    const auto output = cli.value("-o") ? cli.value("-o") : cli.value("--output");
    if (!output) throw UsageError("reduce needs -o OUT.samplemap");
    const auto method_name = cli.value("--method");
    if (!method_name) throw UsageError("reduce needs --method gbs|ogs|ic|fps");
    const auto method = samplemap::parse_reduce_method(*method_name);
    if (!method) throw UsageError("unknown --method '" + *method_name + "' (gbs, ogs, ic, fps)");

    samplemap::ReduceOptions options;
    options.method = *method;
    options.frame.resolution = cli.number("--resolution", options.frame.resolution);
    options.radius = cli.number("--radius", options.radius);
    options.threshold = cli.number("--threshold", options.threshold);
    if (!(options.frame.resolution > 0)) throw UsageError("--resolution must be positive");
    if (!(options.radius > 0)) throw UsageError("--radius must be positive");
    if (!(options.threshold >= 0 && options.threshold <= 1))
        throw UsageError("--threshold must be in [0, 1]");
    if (const auto origin = cli.value("--origin")) {
        const auto xy = split(*origin, ',');
        if (xy.size() != 2) throw UsageError("--origin expects X,Y");
        options.frame.origin = {parse_number(xy[0], "--origin"), parse_number(xy[1], "--origin")};
    }
    if (const auto seed = cli.value("--seed")) {
        const double s = parse_number(*seed, "--seed");
        if (s < 0 || s != std::floor(s) || s > 1.8e19)
            throw UsageError("--seed must be a non-negative integer");
        options.seed = static_cast<std::uint64_t>(s);
    }
    std::vector<std::string> exports;
    if (const auto list = cli.value("--export"))
        for (const std::string& e : split(*list, ',')) {
            if (e != "ply" && e != "txt" && !samplemap::parse_figure_format(e))
                throw UsageError("--export takes ply, txt, png, svg and pdf, not '" + e + "'");
            exports.push_back(e);
        }
    std::vector<samplemap::Optimiser> optimisers;
    if (const auto list = cli.value("--optimise"))
        for (const std::string& name : split(*list, ',')) {
            const auto o = samplemap::parse_optimiser(name);
            if (!o) throw UsageError("unknown optimiser '" + name + "' (kmeans, fuzzy, sa)");
            optimisers.push_back(*o);
        }
    samplemap::OptimiseOptions optimise_options;
    optimise_options.sigma = cli.number("--sigma", optimise_options.sigma);
    if (!(optimise_options.sigma > 0)) throw UsageError("--sigma must be positive");
    optimise_options.epsilon = cli.number("--epsilon", optimise_options.epsilon);
    if (!(optimise_options.epsilon >= 0)) throw UsageError("--epsilon must not be negative");
    samplemap::AnnealingOptions& sa = optimise_options.annealing;
    sa.cooling = cli.number("--sa-cooling", sa.cooling);
    if (!(sa.cooling > 0 && sa.cooling < 1)) throw UsageError("--sa-cooling must be in (0, 1)");
    sa.final_temperature = cli.number("--sa-final-temperature", sa.final_temperature);
    if (!(sa.final_temperature > 0)) throw UsageError("--sa-final-temperature must be positive");
    sa.initial_acceptance = cli.number("--sa-acceptance", sa.initial_acceptance);
    if (!(sa.initial_acceptance > 0 && sa.initial_acceptance < 1))
        throw UsageError("--sa-acceptance must be in (0, 1)");
    sa.max_seconds = cli.number("--sa-seconds", 0.0);
    if (!(sa.max_seconds >= 0)) throw UsageError("--sa-seconds must not be negative");
    const auto count = [&](const char* option) {
        const double v = cli.number(option, 0.0);
        if (v < 0 || v != std::floor(v) || v > 1e18)
            throw UsageError(std::string(option) + " must be a count");
        return static_cast<std::uint64_t>(v);
    };
    sa.max_iterations = count("--sa-iterations");
    sa.steps_per_temperature = static_cast<std::size_t>(count("--sa-steps"));
    sa.seed = options.seed;
    if (const auto proposal = cli.value("--sa-proposal")) {
        if (*proposal == "uniform")
            sa.proposal = samplemap::AnnealingProposal::Uniform;
        else if (*proposal == "local")
            sa.proposal = samplemap::AnnealingProposal::Local;
        else
            throw UsageError("--sa-proposal is uniform or local, not '" + *proposal + "'");
    }
    const double threads = cli.number("--threads", 0);
    if (threads < 0 || threads != std::floor(threads) || threads > 1024)
        throw UsageError("--threads must be a whole number from 1 to 1024");
    optimise_options.threads = static_cast<int>(threads);
    if (options.method == samplemap::ReduceMethod::FarthestPoint && !cli.value("--size"))
        throw UsageError("--method fps needs --size");

    std::vector<std::string> outputs = {*output};
    for (const std::string& e : exports)
        outputs.push_back(sibling(*output, e));
    for (const std::string& o : outputs)
        if (same_file(o, input_path))
            throw UsageError("output " + o + " would overwrite the input");

    const auto start = std::chrono::steady_clock::now();
    LoadedInput input = load_input(input_path, cli);
    options.ranges = input.ranges;
    if (const auto size = cli.value("--size")) {
        options.size = parse_size(*size, input.samples.size(), "--size");
        if (*options.size > input.samples.size())
            throw UsageError("--size " + *size + " exceeds the " +
                             std::to_string(input.samples.size()) + " samples of " + input_path);
    }
    const bool show_progress = !cli.flag("--quiet") && isatty(STDERR_FILENO);
    const char* parameter_name =
        options.method == samplemap::ReduceMethod::IncrementalClustering ? "radius" : "resolution";
    if (show_progress)
        options.progress = [&](int run, double parameter, std::size_t size) {
            std::fprintf(stderr, "\rsearching %s for %zu samples: run %d, %.6g m -> %zu   ",
                         parameter_name, *options.size, run, parameter, size);
        };
    samplemap::Reduction reduction = samplemap::reduce(input.log, input.samples, options);
    const double reduce_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (show_progress && options.size) std::fputc('\n', stderr);

    struct Stage {
        samplemap::Optimiser optimiser;
        samplemap::OptimiseReport report;
        double seconds;
    };
    std::vector<Stage> stages;
    for (const samplemap::Optimiser optimiser : optimisers) {
        const char* name = samplemap::optimiser_name(optimiser);
        if (show_progress)
            optimise_options.progress = [&](int iteration, const std::string& status) {
                std::fprintf(stderr, "\r%s: iteration %d, %s   ", name, iteration, status.c_str());
            };
        const auto stage_start = std::chrono::steady_clock::now();
        Stage stage{optimiser, {}, 0.0};
        reduction.model = samplemap::optimise(input.samples.points, reduction.model, optimiser,
                                              optimise_options, stage.report);
        stage.seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - stage_start).count();
        if (show_progress) std::fputc('\n', stderr);
        stages.push_back(stage);
    }

    // The map file records the pipeline as run: the reducer with the parameter it used (found
    // by the size search when a size was asked for) and the optimisers.
    samplemap::mrpt_adapter::CSampleBasedMap map;
    map.sigma = optimise_options.sigma;
    samplemap::mrpt_adapter::CSampleBasedMap::TLearningOptions& learning = map.learningOptions;
    learning.reducer = options.method;
    const bool gridded = options.method == samplemap::ReduceMethod::GridSampling ||
                         options.method == samplemap::ReduceMethod::OccupancyGridSampling;
    const bool clustered = options.method == samplemap::ReduceMethod::IncrementalClustering;
    learning.resolution = gridded ? reduction.parameter : options.frame.resolution;
    learning.origin = options.frame.origin;
    learning.radius = clustered ? reduction.parameter : options.radius;
    learning.threshold = options.threshold;
    learning.size = cli.value("--size").value_or("");
    learning.optimisers = optimisers;
    learning.epsilon = optimise_options.epsilon;
    learning.seed = options.seed;
    learning.max_range = input.ranges.max_range;
    learning.threads = optimise_options.threads;
    std::vector<Eigen::Vector2d> points;
    points.reserve(reduction.model.size());
    for (const samplemap::SampleIndex i : reduction.model)
        points.push_back(input.samples.points[i]);
    map.setPoints(std::move(points),
                  {std::filesystem::path(input_path).filename().string(), input.samples.size()});
    std::vector<std::pair<std::string, std::string>> files = {{*output, map.toFileBytes()}};
    for (std::size_t e = 0; e < exports.size(); ++e) {
        const std::string& path = outputs[e + 1];
        if (exports[e] == "ply") files.push_back({path, ply_bytes(input.samples, reduction.model)});
        if (exports[e] == "txt") files.push_back({path, xy_text(input.samples, reduction.model)});
        if (const auto format = samplemap::parse_figure_format(exports[e]))
            files.push_back({path, map_figure(input.samples, reduction.model, *format)});
    }
    samplemap::write_files_atomically(files);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    const std::size_t n = input.samples.size(), k = reduction.model.size();
    if (cli.flag("--json")) {
        std::cout << "{\"input\": " << json_string(input_path)
                  << ", \"method\": " << json_string(*method_name) << ", \"samples\": " << n
                  << ", \"size\": " << k;
        if (options.size) std::cout << ", \"target_size\": " << *options.size;
        if (options.method != samplemap::ReduceMethod::FarthestPoint)
            std::cout << ", " << json_string(std::string(parameter_name) + "_m") << ": "
                      << json_number(reduction.parameter);
        std::cout << ", \"reducer_runs\": " << reduction.evaluations << ", \"optimisers\": [";
        for (std::size_t i = 0; i < stages.size(); ++i)
            std::cout << (i ? ", " : "") << "{\"name\": "
                      << json_string(samplemap::optimiser_name(stages[i].optimiser))
                      << ", \"iterations\": " << stages[i].report.iterations
                      << ", \"log_likelihood_before\": "
                      << json_number(stages[i].report.log_likelihood_before)
                      << ", \"log_likelihood_after\": "
                      << json_number(stages[i].report.log_likelihood_after)
                      << ", \"seconds\": " << json_number(stages[i].seconds) << "}";
        std::cout << "]"
                  << ", \"seconds\": " << json_number(seconds) << ", \"outputs\": [";
        for (std::size_t i = 0; i < outputs.size(); ++i)
            std::cout << (i ? ", " : "") << json_string(outputs[i]);
        std::cout << "]}\n";
    } else {
        std::printf("%s: %zu of %zu samples (%.2f %%)", method_name->c_str(), k, n,
                    100.0 * static_cast<double>(k) / static_cast<double>(n));
        if (options.method != samplemap::ReduceMethod::FarthestPoint)
            std::printf(", %s %.6g m", parameter_name, reduction.parameter);
        if (options.size && options.method != samplemap::ReduceMethod::FarthestPoint)
            std::printf(" (asked for %zu; %d reducer runs)", *options.size, reduction.evaluations);
        std::printf(", %.2f s\n", reduce_seconds);
        for (const Stage& stage : stages)
            std::printf("  %s: %d iterations, log-likelihood %.1f -> %.1f (sigma %g m), %.2f s\n",
                        samplemap::optimiser_name(stage.optimiser), stage.report.iterations,
                        stage.report.log_likelihood_before, stage.report.log_likelihood_after,
                        optimise_options.sigma, stage.seconds);
        for (const std::string& o : outputs)
            std::printf("  wrote %s\n", o.c_str());
        if (!stages.empty()) std::printf("  %.2f s in all\n", seconds);
    }
    return 0;
}

}  // namespace

const Command kReduceCommand{
    "reduce", "make a sample-based map: reduce (gbs, ogs, ic, fps), optimise", run_reduce};

}  // namespace rawlog_reducer
