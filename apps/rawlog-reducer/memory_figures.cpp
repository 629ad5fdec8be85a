// Memory measurement and the Fig. 5.15 chart shared by the memory and experiment commands.
#include "memory_figures.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "elapsed.h"
#include "io/number_text.h"
#include "samplemap/output/line_chart.h"

namespace rawlog_reducer {

samplemap::BoundingBox reach_box(const samplemap::ScanLog& log, samplemap::BoundingBox box,
                                 double max_range) {
    for (const samplemap::Scan& scan : log.scans) {
        const samplemap::Pose2 s = scan.sensor_in_world();
        box.lo = box.lo.cwiseMin(Eigen::Vector2d(s.x - max_range, s.y - max_range));
        box.hi = box.hi.cwiseMax(Eigen::Vector2d(s.x + max_range, s.y + max_range));
    }
    return box;
}

std::string grid_resolution_problem(const samplemap::BoundingBox& reach, double resolution) {
    char what[240];
    const Eigen::Vector2d extent = reach.extent();
    try {
        samplemap::grid_cells(reach, resolution);
    } catch (const std::length_error&) {
        std::snprintf(what, sizeof what,
                      "%g m cells over the %.1f m x %.1f m the scans reach would be more than "
                      "2^28 cells",
                      resolution, extent.x(), extent.y());
        return what;
    }
    if (!(extent.maxCoeff() / resolution < kOctreeKeySpan)) {
        std::snprintf(what, sizeof what,
                      "%g m cells: OctoMap's keys span %g m, less than the %.1f m x %.1f m the "
                      "scans reach",
                      resolution, kOctreeKeySpan * resolution, extent.x(), extent.y());
        return what;
    }
    return "";
}

void measure_grids(const samplemap::ScanLog& log, const samplemap::BoundingBox& box,
                   double max_range, GridMemory& grid) {
    auto t = Clock::now();
    grid.mrpt = mrpt_grid_memory(log, box, grid.resolution, max_range);
    grid.mrpt_seconds = seconds_since(t);
    t = Clock::now();
    grid.octree = octree_memory(log, grid.resolution, max_range);
    grid.octree_seconds = seconds_since(t);
}

std::string size_chart(const std::vector<GridMemory>& grids, const std::vector<MapMemory>& maps,
                       std::size_t n, samplemap::FigureFormat format) {
    const double k_max = static_cast<double>(n);
    std::vector<samplemap::ChartSeries> series;
    samplemap::ChartSeries doubles{"sample-based map, 2 x 8 B/point", {}, {}, {}};
    samplemap::ChartSeries floats{"sample-based map, 2 x 4 B/point", {}, {}, {}};
    for (const double k : {1.0, k_max}) {
        doubles.points.emplace_back(k, k * samplemap::kDoublePointBytes / kMegabyte);
        floats.points.emplace_back(k, k * samplemap::kFloatPointBytes / kMegabyte);
    }
    series.push_back(doubles);
    series.push_back(floats);
    for (const MapMemory& m : maps) {
        samplemap::ChartSeries s;
        s.label = std::filesystem::path(m.path).filename().string();
        s.marker = Eigen::Vector2d(static_cast<double>(m.points), m.bytes() / kMegabyte);
        s.marker_label = "k = " + std::to_string(m.points);
        series.push_back(std::move(s));
    }
    for (const GridMemory& g : grids) {
        samplemap::ChartSeries s;
        s.label = "counting grid " + samplemap::round_trip_decimal(g.resolution) + " m";
        s.points = {{1.0, g.counting_bytes() / kMegabyte}, {k_max, g.counting_bytes() / kMegabyte}};
        series.push_back(std::move(s));
    }
    samplemap::ChartOptions options;
    options.format = format;
    options.title = "Memory against map size (Fig. 5.15), n = " + std::to_string(n);
    options.x_label = "k (points in the map)";
    options.y_label = "memory, MB";
    options.log_x = options.log_y = true;
    options.x_range = Eigen::Vector2d(1, std::max(2.0, k_max));
    double highest = k_max * samplemap::kDoublePointBytes;
    for (const GridMemory& g : grids)
        highest = std::max(highest, g.counting_bytes());
    options.y_range =
        Eigen::Vector2d(samplemap::kFloatPointBytes / kMegabyte / 2, 2 * highest / kMegabyte);
    return samplemap::line_chart(series, options);
}

}  // namespace rawlog_reducer
