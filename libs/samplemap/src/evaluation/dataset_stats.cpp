#include "samplemap/evaluation/dataset_stats.h"

#include <algorithm>
#include <map>

#include "geometry/bounding_box.h"
#include "geometry/cell_groups.h"

namespace samplemap {

DatasetStats dataset_stats(const ScanLog& log, const SampleSet& samples,
                           const DatasetStatsOptions& options) {
    DatasetStats stats;
    stats.scans = log.scans.size();
    stats.samples = samples.size();
    stats.cell_size = options.cell_size;

    std::map<std::size_t, std::size_t> beam_counts;
    for (const Scan& scan : log.scans)
        ++beam_counts[scan.ranges.size()];
    if (!beam_counts.empty()) {
        stats.min_beams = beam_counts.begin()->first;
        stats.max_beams = beam_counts.rbegin()->first;
        stats.beams_per_scan =
            std::max_element(beam_counts.begin(), beam_counts.end(),
                             [](const auto& a, const auto& b) { return a.second < b.second; })
                ->first;
    }
    if (samples.empty()) return stats;

    const BoundingBox box = bounding_box(samples.points);
    stats.min_corner = box.lo;
    stats.max_corner = box.hi;
    GridFrame frame;
    frame.resolution = options.cell_size;
    stats.occupied_cells = group_by_cell(samples.points, frame, options.memory).size();
    return stats;
}

}  // namespace samplemap
