// The occupied area by end-point cells and by the counting model: a jittered wall by hand, and
// on a real log the same cells as dataset_stats() and occupancy grid sampling count.
#include <gtest/gtest.h>

#include "evaluation/occupied_area.h"
#include "reducers/occupancy_grid_sampling.h"
#include "samplemap/evaluation/dataset_stats.h"
#include "samplemap/geometry/projection.h"
#include "samplemap/mrpt/log_reader.h"
#include "test_data.h"

namespace {

samplemap::Scan beam_along_x(double range) {
    samplemap::Scan scan;
    scan.angles = {0.0};
    scan.ranges = {range};
    return scan;
}

// Three scans of one wall from the same place on 5 cm cells, one of them 5 cm short (a jittered
// pose): its end-point cell [2.00, 2.05) is crossed by the other two beams, p = 1/3, so the
// counting model calls it free at 0.5 and occupied at 0.25; the wall's cell [2.05, 2.10) is hit
// twice and never crossed.
TEST(OccupiedArea, AJitteredWallCellCrossedByOtherBeamsIsFree) {
    samplemap::ScanLog log;
    log.scans = {beam_along_x(2.02), beam_along_x(2.07), beam_along_x(2.07)};
    const samplemap::OccupiedArea area = samplemap::occupied_area(log, 0.05, {0.5, 0.25, 0.75});
    EXPECT_EQ(area.end_point_cells, 2u);
    EXPECT_EQ(area.counted_cells, (std::vector<std::size_t>{1, 2, 1}));
    EXPECT_DOUBLE_EQ(area.end_point_area(), 2 * 0.05 * 0.05);
    EXPECT_DOUBLE_EQ(area.counted_area(0), 0.05 * 0.05);
}

// On ACES's corrected log: the end-point cells are info's (dataset_stats), the cells counted at
// ψ are the cells ogs keeps at that resolution and threshold, and a higher ψ keeps fewer.
TEST(OccupiedArea, CountsTheCellsOfDatasetStatsAndOccupancyGridSampling) {
    const std::string path = samplemap::test::carmen_log("aces");
    SAMPLEMAP_REQUIRE_FILE(path);
    const samplemap::ScanLog log = samplemap::mrpt_adapter::read_log(path);
    const samplemap::SampleSet samples = samplemap::project(log);
    const std::vector<double> thresholds = {0.25, 0.5, 0.75};
    const samplemap::OccupiedArea area = samplemap::occupied_area(log, 0.05, thresholds);
    EXPECT_EQ(area.end_point_cells, samplemap::dataset_stats(log, samples).occupied_cells);
    for (std::size_t t = 0; t < thresholds.size(); ++t) {
        samplemap::OccupancyGridSamplingOptions options;
        options.frame.resolution = 0.05;
        options.threshold = thresholds[t];
        EXPECT_EQ(area.counted_cells[t],
                  samplemap::occupancy_grid_sampling(log, samples, options).size())
            << "threshold " << thresholds[t];
    }
    EXPECT_LT(area.counted_cells[2], area.counted_cells[1]);
    EXPECT_LT(area.counted_cells[1], area.counted_cells[0]);
    EXPECT_LT(area.counted_cells[0], area.end_point_cells);
}

}  // namespace
