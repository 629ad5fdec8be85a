// rawlog-reducer info: the thesis's Appendix A description of any input log.
#include <cstdio>
#include <iostream>

#include "command_line.h"
#include "commands.h"
#include "input_options.h"
#include "json.h"
#include "samplemap/geometry/bounding_box.h"
#include "samplemap/evaluation/dataset_stats.h"
#include "samplemap/mrpt/CSampleBasedMap.h"

namespace rawlog_reducer {
namespace {

const char* const kInfoHelp = R"(usage: rawlog-reducer info INPUT [options]

Describes a log the way the thesis's Appendix A does: scans, beams per scan, samples
(end-points with 0 < d <= max range), environment size, sample density and the area
occupied on a grid of 5 cm cells anchored at the world origin.

INPUT is a CARMEN log (.log, .clf), an MRPT .rawlog or an MRPT .simplemap, gzipped or not;
the format is recognised from the content. For a .samplemap (a map `reduce` wrote), info
describes the map instead: its points, extent, sigma, what it was learned from and how.

The density is samples per square metre of the bounding box (the thesis's Appendix A
figures are this divided by 100).

options:
  --cell-size R       cell size of the occupied-area grid, metres (default 0.05)
  --json              print one JSON object instead of text
  -h, --help          this help
)";

void print_text(const samplemap::ScanLog& log, const samplemap::DatasetStats& s, double max_range) {
    std::printf("%s (%s)\n", log.source.c_str(), log.format.c_str());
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
}

void print_json(const samplemap::ScanLog& log, const samplemap::DatasetStats& s, double max_range) {
    std::cout << "{\"input\": " << json_string(log.source)
              << ", \"format\": " << json_string(log.format) << ", \"scans\": " << s.scans
              << ", \"beams_per_scan\": " << s.beams_per_scan
              << ", \"beams_per_scan_min\": " << s.min_beams
              << ", \"beams_per_scan_max\": " << s.max_beams << ", \"samples\": " << s.samples
              << ", \"max_range_m\": " << json_number(max_range) << ", \"environment_size_m\": ["
              << json_number(s.width()) << ", " << json_number(s.height()) << "]"
              << ", \"bounding_box_m\": [" << json_number(s.min_corner.x()) << ", "
              << json_number(s.min_corner.y()) << ", " << json_number(s.max_corner.x()) << ", "
              << json_number(s.max_corner.y()) << "]"
              << ", \"sample_density_per_m2\": " << json_number(s.sample_density())
              << ", \"occupied_cells\": " << s.occupied_cells
              << ", \"cell_size_m\": " << json_number(s.cell_size)
              << ", \"occupied_area_m2\": " << json_number(s.occupied_area()) << "}\n";
}

int print_map(const std::string& path, bool json) {
    samplemap::mrpt_adapter::CSampleBasedMap map;
    map.loadFromFile(path);
    const std::vector<Eigen::Vector2d>& points = map.points();
    const samplemap::BoundingBox box = samplemap::bounding_box(points);
    const std::size_t bytes = points.size() * sizeof(Eigen::Vector2d);
    if (json) {
        std::cout << "{\"input\": " << json_string(path) << ", \"format\": \"samplemap\""
                  << ", \"points\": " << points.size() << ", \"bounding_box_m\": ["
                  << json_number(box.lo.x()) << ", " << json_number(box.lo.y()) << ", "
                  << json_number(box.hi.x()) << ", " << json_number(box.hi.y()) << "]"
                  << ", \"sigma_m\": " << json_number(map.sigma)
                  << ", \"learned_from\": " << json_string(map.input().name)
                  << ", \"learned_from_samples\": " << map.input().samples
                  << ", \"pipeline\": " << json_string(map.learningOptions.describe())
                  << ", \"point_bytes\": " << bytes << "}\n";
        return 0;
    }
    std::printf("%s (samplemap)\n", path.c_str());
    std::printf("  points           %zu\n", points.size());
    std::printf("  extent           %.1f m x %.1f m\n", box.extent().x(), box.extent().y());
    std::printf("  sigma            %g m\n", map.sigma);
    std::printf("  learned from     %s (%llu samples)\n", map.input().name.c_str(),
                static_cast<unsigned long long>(map.input().samples));
    std::printf("  pipeline         %s\n", map.learningOptions.describe().c_str());
    std::printf("  memory           %zu bytes (2 doubles per point)\n", bytes);
    return 0;
}

int run_info(const std::vector<std::string>& args) {
    const CommandLine cli(args, with_input_options({{"--json", "--help", "-h"}, {"--cell-size"}}));
    if (cli.flag("--help") || cli.flag("-h")) {
        std::fputs(kInfoHelp, stdout);
        std::fputs(kInputOptionsHelp, stdout);
        return 0;
    }
    if (cli.positional().size() != 1) throw UsageError("info needs exactly one INPUT");
    samplemap::DatasetStatsOptions stats_options;
    stats_options.cell_size = cli.number("--cell-size", stats_options.cell_size);
    if (!(stats_options.cell_size > 0)) throw UsageError("--cell-size must be positive");

    if (samplemap::mrpt_adapter::CSampleBasedMap::isSampleMapFile(cli.positional()[0]))
        return print_map(cli.positional()[0], cli.flag("--json"));
    const LoadedInput input = load_input(cli.positional()[0], cli);
    const samplemap::DatasetStats stats =
        samplemap::dataset_stats(input.log, input.samples, stats_options);
    if (cli.flag("--json"))
        print_json(input.log, stats, input.ranges.max_range);
    else
        print_text(input.log, stats, input.ranges.max_range);
    return 0;
}

}  // namespace

const Command kInfoCommand{"info", "describe a log (Appendix A: scans, samples, size, area)",
                           run_info};

}  // namespace rawlog_reducer
