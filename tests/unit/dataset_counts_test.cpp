// The sample counts of the thesis (Appendix A) on the real logs, pinned.
#include <gtest/gtest.h>

#include "samplemap/evaluation/dataset_stats.h"
#include "samplemap/geometry/projection.h"
#include "samplemap/mrpt/log_reader.h"
#include "test_data.h"

namespace {

using samplemap::mrpt_adapter::read_log;

struct Expected {
    const char* name;
    std::size_t scans;
    std::size_t beams;
    std::size_t samples;
    friend void PrintTo(const Expected& e, std::ostream* os) { *os << e.name; }
};

class CarmenCounts : public ::testing::TestWithParam<Expected> {};

TEST_P(CarmenCounts, MatchTheThesis) {
    const Expected& e = GetParam();
    const std::string path = samplemap::test::carmen_log(e.name);
    SAMPLEMAP_REQUIRE_FILE(path);
    const samplemap::ScanLog log = read_log(path);
    EXPECT_EQ(log.format, "carmen");
    EXPECT_EQ(log.scans.size(), e.scans);
    for (const samplemap::Scan& scan : log.scans)
        ASSERT_EQ(scan.ranges.size(), e.beams);
    EXPECT_EQ(samplemap::project(log).size(), e.samples);
}

// intel, aces and seattle (the thesis's Sieg Hall) from Appendix A; freiburg-101 from the
// data set's own description.
INSTANTIATE_TEST_SUITE_P(Radish, CarmenCounts,
                         ::testing::Values(Expected{"intel", 910, 180, 155648},
                                           Expected{"aces", 440, 180, 73195},
                                           Expected{"seattle", 241, 361, 83892},
                                           Expected{"freiburg-101", 292, 360, 74278}),
                         [](const auto& info) {
                             std::string n = info.param.name;
                             for (char& c : n)
                                 if (c == '-') c = '_';
                             return n;
                         });

TEST(MrptDatasets, MalagaSimplemapHas18506SamplesWithin10m) {
    const std::string path = samplemap::test::mrpt_dataset("malaga-cs-fac-building.simplemap.gz");
    SAMPLEMAP_REQUIRE_FILE(path);
    const samplemap::ScanLog log = read_log(path);
    EXPECT_EQ(log.format, "mrpt-simplemap");
    EXPECT_EQ(log.scans.size(), 99u);
    EXPECT_EQ(log.scans.front().ranges.size(), 361u);
    EXPECT_EQ(samplemap::project(log).size(), 18506u);
}

TEST(MrptDatasets, LocalizationDemoSimplemapHas24907SamplesWithin10m) {
    const std::string path = samplemap::test::mrpt_dataset("localization_demo.simplemap.gz");
    SAMPLEMAP_REQUIRE_FILE(path);
    EXPECT_EQ(samplemap::project(read_log(path)).size(), 24907u);
}

// Appendix A describes Sieg Hall (the seattle log) as 52 m x 17 m with 23.2 m^2 occupied on a
// 5 cm grid and a density of "0.93 samples/m^2" (all of the thesis's density figures equal
// n / area / 100, i.e. samples per dm^2). The shared seattle log holds the same scans, so all three
// reproduce. (The shared intel and aces logs carry newer pose corrections and are sharper than the
// thesis's.)
TEST(DatasetStats, SiegHallMatchesAppendixA) {
    const std::string path = samplemap::test::carmen_log("seattle");
    SAMPLEMAP_REQUIRE_FILE(path);
    const samplemap::ScanLog log = read_log(path);
    const samplemap::DatasetStats stats = samplemap::dataset_stats(log, samplemap::project(log));
    EXPECT_NEAR(stats.occupied_area(), 23.2, 0.05);
    EXPECT_NEAR(stats.width(), 52.0, 1.0);
    EXPECT_NEAR(stats.height(), 17.0, 1.0);
    EXPECT_NEAR(stats.sample_density() / 100.0, 0.93, 0.005);
}

}  // namespace
