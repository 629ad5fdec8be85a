// rawlog-reducer info: the thesis's Appendix A description of any input log, or what a
// .samplemap holds.
#include <cstdio>
#include <optional>

#include "app_options.h"
#include "commands.h"
#include "geometry/bounding_box.h"
#include "log_quality.h"
#include "samplemap/evaluation/dataset_stats.h"
#include "samplemap/freespace/free_space.h"
#include "samplemap/io/input_error.h"
#include "samplemap/io/map_file.h"
#include "samplemap/learning/stage_options.h"
#include "samplemap/mrpt/CSampleBasedMap.h"

namespace rawlog_reducer {
namespace {

const char* const kInfoDescription =
    R"(Describes a log the way the thesis's Appendix A does: scans, beams per scan, samples
(end-points with 0 < d <= max range), environment size, sample density (samples per square
metre of the bounding box; the thesis's figures are this divided by 100) and the area occupied
on a grid of cells anchored at the world origin. For a .samplemap (a map `reduce` wrote), info
describes the map instead: its points, extent, the options it was learned with, what the size
search found and what each optimiser did.)";

struct InfoFlags {
    InputFlags input;
    LearningFlags learning;  // --max-range
    double cell_size = 0.05;
    bool json = false;
    ProgressFlags progress;
};

void print_log(const LoadedInput& input, const LogQuality& quality,
               const samplemap::DatasetStats& s, double max_range, bool json) {
    const samplemap::ScanLog& log = input.log;
    if (json) {
        Json out = {{"input", log.source},
                    {"format", log.format},
                    {"scans", s.scans},
                    {"beams_per_scan", s.beams_per_scan},
                    {"beams_per_scan_min", s.min_beams},
                    {"beams_per_scan_max", s.max_beams},
                    {"samples", s.samples},
                    {"max_range_m", max_range},
                    {"environment_size_m", {s.width(), s.height()}},
                    {"bounding_box_m",
                     {s.min_corner.x(), s.min_corner.y(), s.max_corner.x(), s.max_corner.y()}},
                    {"sample_density_per_m2", s.sample_density()},
                    {"occupied_cells", s.occupied_cells},
                    {"cell_size_m", s.cell_size},
                    {"occupied_area_m2", s.occupied_area()}};
        add_log_quality_json(out, input, quality, false);
        print_json(out);
        return;
    }
    std::printf("%s (%s)\n", samplemap::printable_text(log.source).c_str(), log.format.c_str());
    std::printf("  scans            %zu\n", s.scans);
    if (s.min_beams == s.max_beams)
        std::printf("  beams per scan   %zu\n", s.beams_per_scan);
    else
        std::printf("  beams per scan   %zu (from %zu to %zu)\n", s.beams_per_scan, s.min_beams,
                    s.max_beams);
    std::printf("  samples          %zu (0 < d <= %g m)\n", s.samples, max_range);
    std::printf("  environment      %.1f m x %.1f m\n", s.width(), s.height());
    std::printf("  sample density   %.2f samples/m^2\n", s.sample_density());
    std::printf("  occupied area    %.2f m^2 (%zu cells of %g cm)\n", s.occupied_area(),
                s.occupied_cells, s.cell_size * 100);
    print_log_quality(input, quality);
}

double free_area(const samplemap::FreeSpace& free_space) {
    const double side = free_space.frame().resolution;
    return static_cast<double>(free_space.free_cells()) * side * side;
}

/// The free-space model's figures, or null for a map stored without one.
Json free_space_json(const std::optional<samplemap::FreeSpace>& free_space) {
    if (!free_space) return nullptr;
    return {{"resolution_m", free_space->frame().resolution},
            {"free_cells", free_space->free_cells()},
            {"free_area_m2", free_area(*free_space)},
            {"occupied_radius_m", free_space->occupied_radius()},
            {"bytes", free_space->memory_bytes()}};
}

void print_map(const std::string& path, const std::string& file_bytes, bool json) {
    samplemap::mrpt_adapter::CSampleBasedMap map;
    map.loadFromData(file_bytes, path);
    const std::vector<Eigen::Vector2d>& points = map.points();
    const samplemap::BoundingBox box = samplemap::bounding_box(points);
    const std::size_t bytes = points.size() * sizeof(Eigen::Vector2d);
    const samplemap::LearningOptions& options = map.learningOptions;
    const samplemap::LearningReport& report = map.learningReport();
    const char* parameter = samplemap::size_parameter_name(options.reducer);
    if (json) {
        Json out = {{"input", path},
                    {"format", "samplemap"},
                    {"points", points.size()},
                    {"bounding_box_m", {box.lo.x(), box.lo.y(), box.hi.x(), box.hi.y()}},
                    {"sigma_m", options.sigma},
                    {"learned_from", map.input().name},
                    {"learned_from_samples", map.input().samples},
                    {"pipeline", samplemap::describe(options)},
                    {"options", options_json(options)}};
        if (parameter) out[std::string(parameter) + "_m"] = report.parameter;
        out["reducer_runs"] = report.reducer_runs;
        out["optimisers"] = stages_json(report.stages, false);
        out["log_likelihood"] = report.log_likelihood;
        out["squared_error_m2"] = report.squared_error;
        out["point_bytes"] = bytes;
        out["free_space"] = free_space_json(report.free_space);
        print_json(out);
        return;
    }
    std::printf("%s (samplemap)\n", samplemap::printable_text(path).c_str());
    std::printf("  points           %zu\n", points.size());
    std::printf("  extent           %.1f m x %.1f m\n", box.extent().x(), box.extent().y());
    std::printf("  sigma            %g m\n", options.sigma);
    std::printf("  learned from     %s (%llu samples)\n",
                samplemap::printable_text(map.input().name).c_str(),
                static_cast<unsigned long long>(map.input().samples));
    std::printf("  pipeline         %s\n", samplemap::describe(options).c_str());
    if (parameter && report.reducer_runs > 0)
        std::printf("  %-16s %.17g m (%d reducer runs)\n", parameter, report.parameter,
                    report.reducer_runs);
    for (const samplemap::OptimiserStage& stage : report.stages)
        std::printf("  %-16s %llu iterations, log-likelihood %.1f -> %.1f\n",
                    samplemap::optimiser_name(stage.optimiser),
                    static_cast<unsigned long long>(stage.iterations), stage.log_likelihood_before,
                    stage.log_likelihood_after);
    if (report.reducer_runs > 0)
        std::printf("  fit              log-likelihood %.1f, squared error %.4g m^2\n",
                    report.log_likelihood, report.squared_error);
    std::printf("  memory           %zu bytes (2 doubles per point)\n", bytes);
    if (const auto& free_space = report.free_space)
        std::printf(
            "  free space       %llu cells of %g m free (%.2f m^2), occupied within %g m of a "
            "point, %zu bytes\n",
            static_cast<unsigned long long>(free_space->free_cells()),
            free_space->frame().resolution, free_area(*free_space), free_space->occupied_radius(),
            free_space->memory_bytes());
    else
        std::printf("  free space       none (learned with free_space=off, or an older file)\n");
}

void run_info(const InfoFlags& flags) {
    const samplemap::LearningOptions options = flags.learning.options();
    const std::string bytes = flags.input.read();
    if (samplemap::is_map_file(bytes, flags.input.path)) {
        print_map(flags.input.path, bytes, flags.json);
        return;
    }
    const LoadedInput input = load_input(flags.input, bytes, options, flags.progress.printer());
    samplemap::DatasetStatsOptions stats_options;
    stats_options.cell_size = flags.cell_size;
    stats_options.memory = samplemap::memory_budget(options);
    const samplemap::DatasetStats stats =
        samplemap::dataset_stats(input.log, input.samples, stats_options);
    const LogQuality quality = log_quality(input, options);
    print_log(input, quality, stats, options.max_range, flags.json);
    warn_if_unaligned(input, quality);
}

}  // namespace

void add_info_command(CLI::App& app) {
    auto flags = std::make_shared<InfoFlags>();
    CLI::App* command = app.add_subcommand(
        "info", "describe a log (Appendix A: scans, samples, size, area) or a map");
    command->footer(kInfoDescription);
    flags->input.add_to(*command);
    flags->learning.add_to(*command, {"max_range", "memory_budget_mb"});
    add_real(*command, "--cell-size", flags->cell_size, 1e-3, 1e3,
             "cell size of the occupied-area grid, metres");
    command->add_flag("--json", flags->json, "print one JSON object instead of text");
    flags->progress.add_to(*command);
    command->callback([flags] { run_info(*flags); });
}

}  // namespace rawlog_reducer
