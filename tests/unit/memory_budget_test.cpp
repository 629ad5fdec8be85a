// The memory budget of the reducers' grids, ogs' cell bitmap and the likelihood lattice: a
// learning that needs more is refused before allocating, naming memory_budget_mb at every
// front door; what only speeds things up (the bitmap, the lattice) is left out instead, with
// the same results; and the budget is never recorded in a map file.
#include <gtest/gtest.h>
#include <mrpt/maps/CSimpleMap.h>

#include <random>
#include <string>

#include "metric_maps_from_ini.h"
#include "reducers/grid_sampling.h"
#include "reducers/incremental_clustering.h"
#include "reducers/occupancy_grid_sampling.h"
#include "samplemap/geometry/projection.h"
#include "samplemap/learning/learn.h"
#include "samplemap/localisation/scan_likelihood.h"
#include "samplemap/mrpt/CSampleBasedMap.h"
#include "samplemap/mrpt/log_reader.h"
#include "test_data.h"

namespace {

using samplemap::MemoryBudget;
using samplemap::mrpt_adapter::CSampleBasedMap;
using samplemap::test::error_of;
using samplemap::test::maps_from_ini;

const std::string kMalaga = samplemap::test::mrpt_dataset("malaga-cs-fac-building.simplemap.gz");

TEST(MemoryBudget, RefusesWithTheNeedAndTheBudgetInMebibytes) {
    const MemoryBudget budget = MemoryBudget::mebibytes(2);
    EXPECT_TRUE(budget.allows(2 << 20));
    EXPECT_FALSE(budget.allows((2 << 20) + 1));
    EXPECT_NO_THROW(budget.require(2 << 20, "x"));
    try {
        budget.require(5.5 * (1 << 20), "the thing");
        ADD_FAILURE() << "allowed";
    } catch (const samplemap::MemoryBudgetError& e) {
        EXPECT_STREQ(e.what(), "the thing would need 6 MiB, more than the memory budget of 2 MiB");
    }
    EXPECT_THROW(budget.require(1e300, "x"), samplemap::MemoryBudgetError);
}

std::vector<Eigen::Vector2d> random_points(std::size_t n) {
    std::mt19937 rng(7);
    return samplemap::test::uniform_points(rng, n, 0.0, 20.0);
}

TEST(MemoryBudget, GridSamplingAndIncrementalClusteringRefuseAGridBeyondIt) {
    const auto points = random_points(100000);  // 24 B a sample alone is 2.3 MiB
    samplemap::GridFrame frame;
    EXPECT_THROW(samplemap::grid_sampling(points, frame, MemoryBudget::mebibytes(2)),
                 samplemap::MemoryBudgetError);
    EXPECT_EQ(samplemap::grid_sampling(points, frame, MemoryBudget::mebibytes(64)),
              samplemap::grid_sampling(points, frame));
    samplemap::IncrementalClusteringOptions ic;
    ic.memory = MemoryBudget::mebibytes(2);
    EXPECT_THROW(samplemap::incremental_clustering(points, ic), samplemap::MemoryBudgetError);
    ic.memory = MemoryBudget::mebibytes(64);
    EXPECT_EQ(samplemap::incremental_clustering(points, ic).seeds,
              samplemap::incremental_clustering(points, {}).seeds);
}

TEST(MemoryBudget, OccupancyCountsLeaveTheBitmapOutRatherThanRefusing) {
    // Eight cells near a sensor and one 30 km away at 1 m cells: the tallies take bytes, the
    // bitmap over the cells' box 9 * 10^8 bits (107 MiB), which a 1 MiB budget leaves out.
    samplemap::ScanLog log;
    samplemap::Scan scan;
    scan.robot_pose = {0.5, 0.5, 0.0};
    scan.angles = {0.0, 1.5707963267948966, 0.0, 0.7853981633974483};
    scan.ranges = {2.2, 1.2, samplemap::Scan::kNoReturn, 2.0};
    log.scans.push_back(scan);
    samplemap::ProjectionOptions ranges;
    ranges.max_range = 3.0;
    const std::vector<Eigen::Vector2i> cells = {{0, 0}, {1, 0}, {2, 0}, {3, 0},
                                                {0, 1}, {1, 1}, {2, 2}, {29999, 29999}};
    samplemap::GridFrame frame;
    frame.resolution = 1.0;
    const auto with_bitmap = samplemap::count_hits_and_misses(log, cells, frame, ranges);
    const auto without =
        samplemap::count_hits_and_misses(log, cells, frame, ranges, MemoryBudget::mebibytes(1));
    EXPECT_EQ(without.hits, with_bitmap.hits);
    EXPECT_EQ(without.misses, with_bitmap.misses);
    EXPECT_EQ(with_bitmap.hits, (std::vector<std::uint32_t>{0, 0, 1, 0, 1, 1, 0, 0}));
    // Tallies that do not fit beside what the caller holds are refused.
    EXPECT_THROW(
        samplemap::count_hits_and_misses(log, cells, frame, ranges, MemoryBudget{1024}, 1000.0),
        samplemap::MemoryBudgetError);
}

TEST(MemoryBudget, OccupancyGridSamplingRefusesACellGridBeyondIt) {
    SAMPLEMAP_REQUIRE_FILE(kMalaga);
    const samplemap::ScanLog log = samplemap::mrpt_adapter::read_log(kMalaga);
    const samplemap::SampleSet samples = samplemap::project(log);
    samplemap::OccupancyGridSamplingOptions o;
    const samplemap::Model unlimited = samplemap::occupancy_grid_sampling(log, samples, o);
    o.memory = MemoryBudget::mebibytes(64);
    EXPECT_EQ(samplemap::occupancy_grid_sampling(log, samples, o), unlimited);
    o.memory = MemoryBudget{256 << 10};  // 18,506 samples in a dense table of 549,120 cells
    EXPECT_THROW(samplemap::occupancy_grid_sampling(log, samples, o), samplemap::MemoryBudgetError);
}

TEST(MemoryBudget, ALatticeBeyondItIsNotBuiltAndTheMapIsEvaluatedExactly) {
    const auto points = random_points(2000);
    samplemap::ScanLikelihoodOptions o;
    const samplemap::ScanLikelihood lattice(points, o);
    ASSERT_TRUE(lattice.has_lattice());
    // Half the lattice's own bytes cannot hold it.
    const samplemap::ScanLikelihood refused(points, o, MemoryBudget{lattice.lattice_bytes() / 2});
    EXPECT_FALSE(refused.has_lattice());
    samplemap::ScanLikelihoodOptions exact_options = o;
    exact_options.lattice_step = 0;  // the exact sum, as the map asked for it
    const samplemap::ScanLikelihood exact(points, exact_options);
    for (const Eigen::Vector2d& q : random_points(50))
        EXPECT_EQ(refused.log_density(q), exact.log_density(q));
}

TEST(MemoryBudget, LearnNamesTheOptionToRaise) {
    SAMPLEMAP_REQUIRE_FILE(kMalaga);
    const samplemap::ScanLog log = samplemap::mrpt_adapter::read_log(kMalaga);
    samplemap::LearningOptions options;
    options.memory_budget_mb = 1;
    try {
        samplemap::learn(log, options);
        ADD_FAILURE() << "learned";
    } catch (const samplemap::OptionError& e) {
        EXPECT_EQ(e.key(), "memory_budget_mb");
        EXPECT_NE(e.problem().find("more than the memory budget of 1 MiB; raise it"),
                  std::string::npos)
            << e.what();
    }
    options.memory_budget_mb = 64;
    samplemap::LearningOptions unlimited;
    EXPECT_EQ(samplemap::learn(log, options).model, samplemap::learn(log, unlimited).model);
}

// The .ini's key is checked where the section is loaded; the data's need where the map learns.
TEST(MemoryBudget, TheIniKeyIsCheckedAndNamed) {
    const auto ini = [](const std::string& value) {
        return "[MetricMap]\nCSampleBasedMap_count=1\n[MetricMap_CSampleBasedMap_00_learningOpts]\n"
               "memory_budget_mb=" +
               value + "\n";
    };
    const std::string refused = error_of([&] { maps_from_ini(ini("0")); });
    EXPECT_NE(refused.find("key memory_budget_mb: must lie from 1 to 1048576"), std::string::npos)
        << refused;
    SAMPLEMAP_REQUIRE_FILE(kMalaga);
    mrpt::maps::CSimpleMap simplemap;
    ASSERT_TRUE(simplemap.loadFromFile(kMalaga));
    const mrpt::maps::CMultiMetricMap maps = maps_from_ini(ini("1"));
    const auto map = maps.mapByClass<CSampleBasedMap>();
    ASSERT_TRUE(map);
    EXPECT_EQ(map->learningOptions.memory_budget_mb, 1u);
    map->loadFromSimpleMap(simplemap);
    EXPECT_THROW(map->learn(), samplemap::OptionError);
    const mrpt::maps::CMultiMetricMap lazy_maps = maps_from_ini(ini("1"));
    const auto lazy = lazy_maps.mapByClass<CSampleBasedMap>();
    lazy->loadFromSimpleMap(simplemap);
    EXPECT_TRUE(lazy->points().empty());
    EXPECT_EQ(lazy->learningError().rfind("memory_budget_mb: the cell grid of ", 0), 0u)
        << lazy->learningError();
}

TEST(MemoryBudget, IsNotRecordedInMapFiles) {
    for (const samplemap::LearningOptionKey& key : samplemap::learning_option_keys()) {
        if (key.key == "memory_budget_mb") {
            EXPECT_FALSE(key.recorded);
        }
    }
    samplemap::LearningOptions small;
    small.memory_budget_mb = 64;
    EXPECT_TRUE(samplemap::same_recorded_options(small, samplemap::LearningOptions{}));
}

}  // namespace
