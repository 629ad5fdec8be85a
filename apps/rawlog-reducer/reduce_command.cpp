// rawlog-reducer reduce: a sample-based map from a log, by the library's learning pipeline
// (a reducer of Chapter 3, then the optimisers of Chapter 4).
#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "app_options.h"
#include "commands.h"
#include "elapsed.h"
#include "io/output_files.h"
#include "io/trajectory_file.h"
#include "log_quality.h"
#include "map_exports.h"
#include "samplemap/learning/learn.h"
#include "samplemap/mrpt/CSampleBasedMap.h"
#include "samplemap/mrpt/scan_alignment.h"

namespace rawlog_reducer {
namespace {

const char* const kReduceDescription =
    R"(Learns a sample-based map from a log: a subset of its laser end-points, so every map point
is a real measurement. A reducer (Chapter 3) picks the samples:
  gbs  grid sampling (Alg. 3.1): per grid cell, the sample nearest the cell's centroid
  ogs  occupancy grid sampling (Alg. 3.2): as gbs, only cells whose counting-model occupancy
       hits / (hits + misses) reaches --threshold (drops people walking by, noise)
  ic   incremental clustering (Alg. 3.3): seeds absorb the samples within --radius
  fps  farthest-point sampling (Alg. 3.4): needs --size
then optimisers (Chapter 4) improve it, in the order given: kmeans (Alg. 4.1), fuzzy (fuzzy
k-means, Alg. 4.2), each ending by snapping its means to distinct samples, and sa (simulated
annealing, Alg. 4.3), which returns the best map it saw. --size makes gbs, ogs and ic search
their resolution or radius for a map size. The .samplemap file (a gzipped MRPT archive that
CSampleBasedMap loads) records every option and what the size search found, so the same
options re-make the same map.)";

constexpr char kMapExtension[] = ".samplemap";

// -o OUT names a stem, as map_saver's -f does: the map is OUT.samplemap (OUT may end in
// .samplemap already) and each export OUT.<format> beside it.
std::string output_stem(const std::string& output) {
    const std::string name = std::filesystem::path(output).filename().string();
    if (name.empty() || name == "." || name == ".." || name == kMapExtension)
        throw UsageError("-o: '" + output + "' names a folder, not a map file");
    const std::size_t n = sizeof kMapExtension - 1;
    const bool has_extension =
        output.size() > n && output.compare(output.size() - n, n, kMapExtension) == 0;
    return has_extension ? output.substr(0, output.size() - n) : output;
}

struct ReduceFlags {
    InputFlags input;
    LearningFlags learning;
    std::string output;
    std::vector<std::string> exports;
    ExportOptions export_options;
    std::string save_aligned;
    std::string save_poses;
    bool json = false;
    ProgressFlags progress;
};

Json report_json(const ReduceFlags& flags, const samplemap::LearningOptions& options,
                 const LoadedInput& input, const LogQuality& quality,
                 const samplemap::LearnedMap& learned, const std::vector<std::string>& outputs,
                 double seconds) {
    const samplemap::LearningReport& r = learned.report;
    Json json;
    json["input"] = flags.input.path;
    add_log_quality_json(json, input, quality, true);
    if (input.icp_rejected)
        json["aligned"] = {{"method", input.loops ? "slam" : "icp"},
                           {"scans", input.log.scans.size()},
                           {"icp_rejected", *input.icp_rejected}};
    if (input.loops)
        json["aligned"].update({{"keyframes", input.loops->keyframes},
                                {"loop_candidates", input.loops->candidates},
                                {"loops_accepted", input.loops->accepted},
                                {"loops_dropped", input.loops->dropped}});
    json["reducer"] = samplemap::learning_option_text(options, "reducer");
    json["samples"] = r.samples;
    json["size"] = learned.model.size();
    if (r.target_size) json["target_size"] = *r.target_size;
    if (const char* name = samplemap::size_parameter_name(options.reducer))
        json[std::string(name) + "_m"] = r.parameter;
    json["reducer_runs"] = r.reducer_runs;
    json["reducer_seconds"] = r.reduce_seconds;
    json["optimisers"] = stages_json(r.stages, true);
    json["sigma_m"] = options.sigma;
    json["log_likelihood"] = r.log_likelihood;
    json["squared_error_m2"] = r.squared_error;
    json["options"] = options_json(options);
    json["seconds"] = seconds;
    json["outputs"] = outputs;
    return json;
}

void print_text(const samplemap::LearningOptions& options, const LoadedInput& input,
                const LogQuality& quality, const samplemap::LearnedMap& learned,
                const std::vector<std::string>& outputs, double seconds) {
    const samplemap::LearningReport& r = learned.report;
    const std::size_t n = r.samples, k = learned.model.size();
    if (input.loops)
        std::printf(
            "aligned %zu scans by scan matching (%zu matches rejected, left at odometry) and "
            "loop closing: %zu keyframes, %zu of %zu loop candidates accepted, %zu of those "
            "dropped as false\n",
            input.log.scans.size(), *input.icp_rejected, input.loops->keyframes,
            input.loops->accepted, input.loops->candidates, input.loops->dropped);
    else if (input.icp_rejected)
        std::printf("aligned %zu scans by ICP (%zu matches rejected, left at odometry)\n",
                    input.log.scans.size(), *input.icp_rejected);
    std::printf("%s: %zu of %zu samples (%.2f %%)",
                samplemap::learning_option_text(options, "reducer").c_str(), k, n,
                100.0 * static_cast<double>(k) / static_cast<double>(n));
    if (const char* name = samplemap::size_parameter_name(options.reducer)) {
        std::printf(", %s %.6g m", name, r.parameter);
        if (r.target_size)
            std::printf(" (asked for %zu; %d reducer runs)", *r.target_size, r.reducer_runs);
    }
    std::printf(", %.2f s\n", r.reduce_seconds);
    for (const samplemap::OptimiserStage& stage : r.stages)
        std::printf("  %s: %llu iterations, log-likelihood %.1f -> %.1f (sigma %g m), %.2f s\n",
                    samplemap::optimiser_name(stage.optimiser),
                    static_cast<unsigned long long>(stage.iterations), stage.log_likelihood_before,
                    stage.log_likelihood_after, options.sigma, stage.seconds);
    std::printf("  map: log-likelihood %.1f (sigma %g m), squared error %.4g m^2\n",
                r.log_likelihood, options.sigma, r.squared_error);
    print_log_quality(input, quality);
    for (const std::string& o : outputs)
        std::printf("  wrote %s\n", o.c_str());
    if (!r.stages.empty()) std::printf("  %.2f s in all\n", seconds);
}

void run_reduce(const ReduceFlags& flags) {
    const samplemap::LearningOptions options = flags.learning.options();
    if (!flags.save_aligned.empty() && flags.input.align == "none")
        throw UsageError("--save-aligned needs --align");
    if (flags.export_options.scene_likelihood &&
        std::find(flags.exports.begin(), flags.exports.end(), "3dscene") == flags.exports.end())
        throw UsageError("--scene-likelihood needs --export 3dscene");
    if (!options.free_space &&
        std::find(flags.exports.begin(), flags.exports.end(), "gridmap") != flags.exports.end())
        throw UsageError("--export gridmap needs the free space: --free-space on");
    const std::string stem = output_stem(flags.output);
    std::vector<std::string> outputs = {stem + kMapExtension};
    for (const std::string& e : flags.exports)
        outputs.push_back(stem + "." + export_extension(e));
    if (!flags.save_aligned.empty()) outputs.push_back(flags.save_aligned);
    if (!flags.save_poses.empty()) outputs.push_back(flags.save_poses);
    check_outputs(flags.input.path, outputs);

    const auto start = Clock::now();
    const samplemap::ProgressCallback progress = flags.progress.printer();
    const LoadedInput input = load_input(flags.input, options, progress);
    const samplemap::LearnedMap learned = samplemap::learn(input.log, options, progress);
    const LogQuality quality = log_quality(input, options);

    samplemap::mrpt_adapter::CSampleBasedMap map;
    map.setLearnedMap(learned, options,
                      std::filesystem::path(flags.input.path).filename().string());
    std::vector<std::pair<std::string, std::string>> files = {{outputs[0], map.toFileBytes()}};
    for (std::size_t e = 0; e < flags.exports.size(); ++e)
        files.push_back(
            {outputs[e + 1], export_bytes(flags.exports[e], learned, flags.export_options)});
    if (!flags.save_aligned.empty())
        files.push_back(
            {flags.save_aligned, samplemap::mrpt_adapter::simplemap_file_bytes(input.log)});
    if (!flags.save_poses.empty())
        files.push_back({flags.save_poses, samplemap::tum_trajectory(input.log)});
    samplemap::write_files_atomically(files);
    warn_if_unaligned(input, quality);
    const double seconds = seconds_since(start);
    if (flags.json)
        print_json(report_json(flags, options, input, quality, learned, outputs, seconds));
    else
        print_text(options, input, quality, learned, outputs, seconds);
}

}  // namespace

void add_reduce_command(CLI::App& app) {
    auto flags = std::make_shared<ReduceFlags>();
    CLI::App* command = app.add_subcommand(
        "reduce", "learn a sample-based map: a reducer (gbs, ogs, ic, fps), then optimisers");
    command->footer(kReduceDescription);
    flags->input.add_to(*command);
    command
        ->add_option("-o,--output", flags->output,
                     "write the map to OUT.samplemap (.samplemap is added unless OUT ends in it) "
                     "and each --export to OUT.<format>")
        ->required()
        ->type_name("OUT");
    flags->learning.add_to(*command);
    command
        ->add_option("--export", flags->exports,
                     "also write OUT.<format> beside the map: " + export_formats())
        ->delimiter(',')
        ->check(CLI::IsMember(export_format_list()))
        ->type_name("LIST");
    command->add_flag("--scene-likelihood", flags->export_options.scene_likelihood,
                      "with --export 3dscene, also the map's likelihood field (the density "
                      "CSampleBasedMap scores scans with) as a height map");
    command
        ->add_option("--save-aligned", flags->save_aligned,
                     "with --align, also write the aligned scans to FILE, as given, as an MRPT "
                     "simplemap")
        ->type_name("FILE");
    command
        ->add_option("--save-poses", flags->save_poses,
                     "also write each scan's pose (aligned by --align, else as read) to FILE, as "
                     "given, as a TUM trajectory: timestamp x y z qx qy qz qw per line")
        ->type_name("FILE");
    command->add_flag("--json", flags->json, "print a JSON summary instead of text");
    flags->progress.add_to(*command);
    command->callback([flags] { run_reduce(*flags); });
}

}  // namespace rawlog_reducer
