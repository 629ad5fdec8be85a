// rawlog-reducer memory: how much memory a sample-based map needs next to occupancy grids of
// the same scans (thesis Sec. 5.5, Fig. 5.15).
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <utility>

#include "app_options.h"
#include "commands.h"
#include "elapsed.h"
#include "evaluation/memory.h"
#include "io/number_text.h"
#include "io/output_files.h"
#include "memory_figures.h"
#include "occupancy_grids.h"
#include "samplemap/io/input_error.h"
#include "samplemap/mrpt/CSampleBasedMap.h"
#include "samplemap/output/figure.h"
#include "samplemap/output/line_chart.h"

namespace rawlog_reducer {
namespace {

const char* const kMemoryDescription =
    R"(Compares the memory of sample-based maps with occupancy grids of the same scans, as the
thesis's Sec. 5.5 and Fig. 5.15 do. A sample-based map stores 2 doubles per point (16 B, the
thesis's count; 8 B in float). At each resolution, over the bounding box of the samples:
  counting grid  the thesis's counting model, hits and misses per cell, 2 x 4 B per cell
  MRPT           a COccupancyGridMap2D with every scan inserted: its cells x 1 B, the bytes
                 the object holds, the likelihood cache its first likelihood allocates, and
                 its .gridmap.gz (the serialised map, gzip level 1)
  OctoMap        an OcTree with every scan inserted from the sensor at z = 0, the log moved
                 by whole voxels to centre its sensors: memoryUsage(), its nodes, and its .bt
                 file (writeBinary)
For each --maps file: its points, its file size, every byte of the localisation model it
builds with its likelihood options (its lattice, or with lattice_step=0 its bucket grid), of
its free space, and of its points as CSampleBasedMap holds them in MRPT (doubles and
CPointsMap's float x, y, z: 28 B per point).
Then, for each grid and map, the resolution from which the grid needs less memory than the
map (16 B per point), interpolated on the log-log line between the two measured resolutions
around it. A
resolution whose grid over the reach of the scans (the samples' box and max range around
every sensor position) has more than 2^28 cells (268 million), or more than OctoMap's keys
span (65,528 voxels a side), is refused before any work, and so is a log with a scan MRPT
cannot store (one beam, say). --out writes
memory.csv, memory.json, memory_maps.csv (with --maps) and two charts, memory.png/.svg
(memory against resolution) and memory_size.png/.svg (against map size, as Fig. 5.15),
replacing files of these names, never the input or a map.)";

struct MemoryFlags {
    InputFlags input;
    LearningFlags learning;  // --max-range
    std::vector<double> resolutions = {0.01, 0.025, 0.05, 0.1, 0.2};
    std::vector<std::string> maps;
    std::string out;
    bool json = false;
    ProgressFlags progress;
};

/// One memory figure of every grid, by resolution: a line of the charts and a crossover.
struct GridFigure {
    const char* key;    ///< in JSON
    const char* label;  ///< in text and charts
    double (*bytes)(const GridMemory&);
};

const GridFigure kGridFigures[] = {
    {"counting", "counting grid (2 x 4 B/cell)",
     [](const GridMemory& g) { return g.counting_bytes(); }},
    {"mrpt", "MRPT grid in memory", [](const GridMemory& g) { return double(g.mrpt.bytes); }},
    {"mrpt_file", "MRPT .gridmap.gz",
     [](const GridMemory& g) { return double(g.mrpt.file_bytes); }},
    {"octomap", "OctoMap memoryUsage()",
     [](const GridMemory& g) { return double(g.octree.memory_bytes); }},
    {"octomap_file", "OctoMap .bt",
     [](const GridMemory& g) { return double(g.octree.file_bytes); }},
};

std::vector<double> figure_bytes(const std::vector<GridMemory>& grids, const GridFigure& figure) {
    std::vector<double> bytes;
    for (const GridMemory& g : grids)
        bytes.push_back(figure.bytes(g));
    return bytes;
}

MapMemory measure_map(const std::string& path, const InputFlags& flags, const LoadedInput& input) {
    samplemap::mrpt_adapter::CSampleBasedMap map;
    map.loadFromData(flags.read(path), path);
    warn_if_other_data(path, map.input().name, map.input().samples, input.log.source,
                       input.samples.size());
    if (map.points().empty()) throw samplemap::InputError::at(path, "the map has no points");
    MapMemory memory;
    memory.path = path;
    memory.points = map.points().size();
    memory.file_bytes = std::filesystem::file_size(path);
    const samplemap::ScanLikelihood model(map.points(), map.likelihoodOptions.mixture);
    memory.localisation_bytes = model.memory_bytes();
    memory.lattice_bytes = model.lattice_bytes();
    memory.mrpt_map_bytes = map.pointsBytes();
    if (const auto& free_space = map.learningReport().free_space)
        memory.free_space_bytes = free_space->memory_bytes();
    return memory;
}

std::string crossover_text(const samplemap::Crossover& c) {
    switch (c.kind) {
        case samplemap::Crossover::Kind::Always:
            return "smaller at every resolution measured (already at " +
                   samplemap::round_trip_decimal(c.resolution) + " m)";
        case samplemap::Crossover::Kind::Never:
            return "never smaller in the range measured";
        case samplemap::Crossover::Kind::Between: {
            char text[64];
            std::snprintf(text, sizeof text, "smaller from %.4g m on", c.resolution);
            return text;
        }
    }
    return "";
}

const char* crossover_kind(samplemap::Crossover::Kind kind) {
    switch (kind) {
        case samplemap::Crossover::Kind::Always:
            return "always";
        case samplemap::Crossover::Kind::Never:
            return "never";
        case samplemap::Crossover::Kind::Between:
            return "between";
    }
    return "";
}

/// Memory against resolution, log-log: one line per grid figure, one level per map.
std::string resolution_chart(const std::vector<GridMemory>& grids,
                             const std::vector<MapMemory>& maps, samplemap::FigureFormat format) {
    std::vector<samplemap::ChartSeries> series;
    for (const GridFigure& figure : kGridFigures) {
        samplemap::ChartSeries s;
        s.label = figure.label;
        for (const GridMemory& g : grids)
            s.points.emplace_back(g.resolution, figure.bytes(g) / kMegabyte);
        series.push_back(std::move(s));
    }
    const double lo = grids.front().resolution, hi = grids.back().resolution;
    for (const MapMemory& m : maps) {
        samplemap::ChartSeries s;
        s.label = std::filesystem::path(m.path).filename().string() + " (16 B/point)";
        s.points = {{lo, m.bytes() / kMegabyte}, {hi, m.bytes() / kMegabyte}};
        s.marker = s.points.front();
        s.marker_label = "k = " + std::to_string(m.points);
        series.push_back(std::move(s));
    }
    samplemap::ChartOptions options;
    options.format = format;
    options.title = "Memory against grid resolution (Sec. 5.5)";
    options.x_label = "grid resolution, m";
    options.y_label = "memory, MB";
    options.log_x = options.log_y = true;
    if (lo == hi) options.x_range = Eigen::Vector2d(lo / 2, hi * 2);
    return samplemap::line_chart(series, options);
}

std::string grids_csv(const std::vector<GridMemory>& grids) {
    std::string text =
        "resolution_m,counting_cells,counting_bytes,mrpt_cells,mrpt_cell_bytes,mrpt_bytes,"
        "mrpt_likelihood_cache_bytes,mrpt_file_bytes,octomap_nodes,octomap_bytes,octomap_file_"
        "bytes\n";
    for (const GridMemory& g : grids)
        text += samplemap::round_trip_decimal(g.resolution) + "," +
                std::to_string(g.counting.count()) + "," +
                std::to_string(g.counting.count() * samplemap::kCountingCellBytes) + "," +
                std::to_string(g.mrpt.cells_x * g.mrpt.cells_y) + "," +
                std::to_string(g.mrpt.cell_bytes) + "," + std::to_string(g.mrpt.bytes) + "," +
                std::to_string(g.mrpt.likelihood_cache_bytes) + "," +
                std::to_string(g.mrpt.file_bytes) + "," + std::to_string(g.octree.nodes) + "," +
                std::to_string(g.octree.memory_bytes) + "," + std::to_string(g.octree.file_bytes) +
                "\n";
    return text;
}

std::string maps_csv(const std::vector<MapMemory>& maps) {
    std::string text =
        "map,points,bytes_double,bytes_float,file_bytes,localisation_bytes,lattice_bytes,"
        "mrpt_map_bytes,free_space_bytes\n";
    for (const MapMemory& m : maps)
        text += m.path + "," + std::to_string(m.points) + "," +
                std::to_string(m.points * samplemap::kDoublePointBytes) + "," +
                std::to_string(m.points * samplemap::kFloatPointBytes) + "," +
                std::to_string(m.file_bytes) + "," + std::to_string(m.localisation_bytes) + "," +
                std::to_string(m.lattice_bytes) + "," + std::to_string(m.mrpt_map_bytes) + "," +
                std::to_string(m.free_space_bytes) + "\n";
    return text;
}

Json report_json(const MemoryFlags& flags, const LoadedInput& input,
                 const samplemap::BoundingBox& box, double max_range,
                 const std::vector<GridMemory>& grids, const std::vector<MapMemory>& maps,
                 const std::vector<std::string>& outputs, double seconds) {
    const std::size_t n = input.samples.size();
    Json json;
    json["input"] = flags.input.path;
    json["samples"] = n;
    json["max_range_m"] = max_range;
    json["bounding_box_m"] = {box.lo.x(), box.lo.y(), box.hi.x(), box.hi.y()};
    json["sample_map"] = {{"bytes_per_point_double", samplemap::kDoublePointBytes},
                          {"bytes_per_point_float", samplemap::kFloatPointBytes},
                          {"all_samples_bytes_double", n * samplemap::kDoublePointBytes},
                          {"all_samples_bytes_float", n * samplemap::kFloatPointBytes}};
    Json maps_json = Json::array();
    for (const MapMemory& m : maps)
        maps_json.push_back({{"map", m.path},
                             {"points", m.points},
                             {"bytes_double", m.points * samplemap::kDoublePointBytes},
                             {"bytes_float", m.points * samplemap::kFloatPointBytes},
                             {"file_bytes", m.file_bytes},
                             {"localisation_bytes", m.localisation_bytes},
                             {"lattice_bytes", m.lattice_bytes},
                             {"mrpt_map_bytes", m.mrpt_map_bytes},
                             {"free_space_bytes", m.free_space_bytes}});
    json["maps"] = maps_json;
    Json grids_json = Json::array();
    for (const GridMemory& g : grids)
        grids_json.push_back({{"resolution_m", g.resolution},
                              {"counting",
                               {{"cells_x", g.counting.x},
                                {"cells_y", g.counting.y},
                                {"cells", g.counting.count()},
                                {"bytes", g.counting.count() * samplemap::kCountingCellBytes}}},
                              {"mrpt",
                               {{"cells_x", g.mrpt.cells_x},
                                {"cells_y", g.mrpt.cells_y},
                                {"cell_bytes", g.mrpt.cell_bytes},
                                {"bytes", g.mrpt.bytes},
                                {"likelihood_cache_bytes", g.mrpt.likelihood_cache_bytes},
                                {"file_bytes", g.mrpt.file_bytes},
                                {"seconds", g.mrpt_seconds}}},
                              {"octomap",
                               {{"nodes", g.octree.nodes},
                                {"bytes", g.octree.memory_bytes},
                                {"file_bytes", g.octree.file_bytes},
                                {"seconds", g.octree_seconds}}}});
    json["grids"] = grids_json;
    Json crossings = Json::array();
    for (const GridFigure& figure : kGridFigures)
        for (const MapMemory& m : maps) {
            const samplemap::Crossover c =
                samplemap::smaller_from(flags.resolutions, figure_bytes(grids, figure), m.bytes());
            Json entry = {{"grid", figure.key}, {"map", m.path}, {"kind", crossover_kind(c.kind)}};
            if (c.kind != samplemap::Crossover::Kind::Never) entry["resolution_m"] = c.resolution;
            crossings.push_back(entry);
        }
    json["crossovers"] = crossings;
    json["outputs"] = outputs;
    json["seconds"] = seconds;
    return json;
}

void print_text(const MemoryFlags& flags, const LoadedInput& input,
                const samplemap::BoundingBox& box, const std::vector<GridMemory>& grids,
                const std::vector<MapMemory>& maps, const std::vector<std::string>& outputs,
                double seconds) {
    const std::size_t n = input.samples.size();
    std::printf("%s: %zu samples, bounding box %.1f m x %.1f m\n", flags.input.path.c_str(), n,
                box.extent().x(), box.extent().y());
    std::printf(
        "sample-based map: 16 B per point (2 doubles), 8 B in float; all %zu samples: %zu B\n", n,
        n * samplemap::kDoublePointBytes);
    for (const MapMemory& m : maps)
        std::printf(
            "  %s: %zu points, %zu B (double), %zu B (float); file %ju B; localisation model "
            "%zu B (lattice %zu B); free space %zu B; in MRPT (CSampleBasedMap) %zu B\n",
            m.path.c_str(), m.points, m.points * samplemap::kDoublePointBytes,
            m.points * samplemap::kFloatPointBytes, m.file_bytes, m.localisation_bytes,
            m.lattice_bytes, m.free_space_bytes, m.mrpt_map_bytes);
    std::printf("%-8s %12s %12s | %12s %12s %12s %12s | %10s %12s %10s\n", "res. m", "count cells",
                "count B", "MRPT cells", "MRPT mem B", "MRPT lik. B", "MRPT file B", "Oct nodes",
                "Oct mem B", "Oct .bt B");
    for (const GridMemory& g : grids)
        std::printf("%-8g %12ju %12ju | %12ju %12zu %12zu %12zu | %10zu %12zu %10zu\n",
                    g.resolution, static_cast<std::uintmax_t>(g.counting.count()),
                    static_cast<std::uintmax_t>(g.counting.count() * samplemap::kCountingCellBytes),
                    static_cast<std::uintmax_t>(g.mrpt.cells_x * g.mrpt.cells_y), g.mrpt.bytes,
                    g.mrpt.likelihood_cache_bytes, g.mrpt.file_bytes, g.octree.nodes,
                    g.octree.memory_bytes, g.octree.file_bytes);
    if (!maps.empty())
        std::printf(
            "where each grid needs less memory than a map (16 B/point), interpolated on log-log "
            "lines between the measured resolutions:\n");
    for (const MapMemory& m : maps)
        for (const GridFigure& figure : kGridFigures)
            std::printf(
                "  %-30s vs %s: %s\n", figure.label, m.path.c_str(),
                crossover_text(samplemap::smaller_from(flags.resolutions,
                                                       figure_bytes(grids, figure), m.bytes()))
                    .c_str());
    for (const std::string& path : outputs)
        std::printf("  wrote %s\n", path.c_str());
    std::printf("  %.2f s\n", seconds);
}

void run_memory(MemoryFlags& flags) {
    const auto start = Clock::now();
    const samplemap::LearningOptions options = flags.learning.options();
    if (flags.resolutions.empty()) throw UsageError("--resolutions: give at least one");
    std::sort(flags.resolutions.begin(), flags.resolutions.end());
    flags.resolutions.erase(std::unique(flags.resolutions.begin(), flags.resolutions.end()),
                            flags.resolutions.end());

    std::vector<std::string> outputs;
    if (!flags.out.empty()) {
        // memory_size draws the two sample-map lines, a level per resolution and a map each.
        if (2 + flags.resolutions.size() + flags.maps.size() > samplemap::kMaxChartSeries)
            throw UsageError("--resolutions, --maps: with --out, at most " +
                             std::to_string(samplemap::kMaxChartSeries - 2) +
                             " resolutions and maps together, one chart line each");
        const std::filesystem::path dir(flags.out);
        for (const char* name : {"memory.csv", "memory.json", "memory.png", "memory.svg",
                                 "memory_size.png", "memory_size.svg"})
            outputs.push_back((dir / name).string());
        if (!flags.maps.empty()) outputs.push_back((dir / "memory_maps.csv").string());
    }
    check_outputs(flags.input.path, outputs);
    for (const std::string& map : flags.maps)
        check_outputs(map, outputs);

    const samplemap::ProgressCallback progress = flags.progress.printer();
    const LoadedInput input = load_input(flags.input, options, progress);
    check_grid_resolutions(input, options.max_range, flags.resolutions);
    const samplemap::BoundingBox box = samplemap::bounding_box(input.samples.points);
    std::vector<GridMemory> grids(flags.resolutions.size());
    for (std::size_t r = 0; r < grids.size(); ++r) {
        grids[r].resolution = flags.resolutions[r];
        grids[r].counting = samplemap::grid_cells(box, flags.resolutions[r]);
    }
    std::vector<MapMemory> maps;
    for (const std::string& path : flags.maps)
        maps.push_back(measure_map(path, flags.input, input));

    for (std::size_t r = 0; r < grids.size(); ++r) {
        GridMemory& g = grids[r];
        if (progress)
            progress({"memory", "grids at " + samplemap::round_trip_decimal(g.resolution) + " m (" +
                                    std::to_string(r + 1) + " of " + std::to_string(grids.size()) +
                                    ")"});
        measure_grids(input.log, box, options.max_range, g);
    }
    if (progress) progress({"memory", "", true});

    const double seconds = seconds_since(start);
    const Json report =
        report_json(flags, input, box, options.max_range, grids, maps, outputs, seconds);
    if (!flags.out.empty()) {
        std::error_code ec;
        std::filesystem::create_directories(flags.out, ec);
        if (ec)
            throw samplemap::OutputError(flags.out + ": cannot create the folder: " + ec.message());
        std::vector<std::pair<std::string, std::string>> files = {
            {outputs[0], grids_csv(grids)},
            {outputs[1], report.dump(2, ' ', false, Json::error_handler_t::replace) + "\n"},
            {outputs[2], resolution_chart(grids, maps, samplemap::FigureFormat::Png)},
            {outputs[3], resolution_chart(grids, maps, samplemap::FigureFormat::Svg)},
            {outputs[4],
             size_chart(grids, maps, input.samples.size(), samplemap::FigureFormat::Png)},
            {outputs[5],
             size_chart(grids, maps, input.samples.size(), samplemap::FigureFormat::Svg)}};
        if (!maps.empty()) files.push_back({outputs[6], maps_csv(maps)});
        samplemap::write_files_atomically(files);
    }
    if (flags.json)
        print_json(report);
    else
        print_text(flags, input, box, grids, maps, outputs, seconds);
}

}  // namespace

void add_memory_command(CLI::App& app) {
    auto flags = std::make_shared<MemoryFlags>();
    CLI::App* command = app.add_subcommand(
        "memory", "memory of sample-based maps against occupancy grids (Sec. 5.5, Fig. 5.15)");
    command->footer(kMemoryDescription);
    flags->input.add_to(*command);
    flags->learning.add_to(*command, {"max_range", "memory_budget_mb"});
    add_reals(*command, "--resolutions", flags->resolutions, 1e-3, 100,
              "grid cell sizes, metres; at most 2^28 cells where the scans reach");
    command->add_option("--maps", flags->maps, "sample-based maps (.samplemap) to compare")
        ->delimiter(',')
        ->type_name("LIST");
    command->add_option("--out", flags->out, "write the CSV, JSON and chart files into DIR")
        ->type_name("DIR");
    command->add_flag("--json", flags->json, "print one JSON object instead of text");
    flags->progress.add_to(*command);
    command->callback([flags] { run_memory(*flags); });
}

}  // namespace rawlog_reducer
