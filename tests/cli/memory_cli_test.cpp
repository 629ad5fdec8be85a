// rawlog-reducer memory end to end on intel: each figure against a computation of the test's
// own (the cell count of the box, MRPT's grid and OctoMap's tree built here from the same
// scans by their usual insertion calls), and every way of calling it wrong.
#include <gtest/gtest.h>
#include <mrpt/maps/COccupancyGridMap2D.h>
#include <octomap/OcTree.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli_runner.h"
#include "geometry/bounding_box.h"
#include "samplemap/geometry/projection.h"
#include "samplemap/io/carmen_reader.h"
#include "samplemap/io/map_file.h"
#include "samplemap/mrpt/CSampleBasedMap.h"
#include "samplemap/mrpt/scan_conversion.h"
#include "samplemap/output/line_chart.h"
#include "test_data.h"

namespace {

using samplemap::test::rawlog_reducer;
using samplemap::test::scratch_dir;
using samplemap::test::slurp;
using samplemap::test::fs::exists;

constexpr double kMaxRange = 10.0;

/// OctoMap's plain insertion (insertPointCloud, no lazy evaluation) of every scan at z = 0:
/// end-points as they are, a no-return beam as a point at twice the max range; the log moved
/// first by the whole number of voxels that brings the centre of the sensors' box nearest to
/// the origin, as the memory command documents.
octomap::OcTree octree_by_insert_point_cloud(const samplemap::ScanLog& log, double resolution) {
    double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
    for (const samplemap::Scan& scan : log.scans) {
        const samplemap::Pose2 s = scan.sensor_in_world();
        x0 = std::min(x0, s.x);
        x1 = std::max(x1, s.x);
        y0 = std::min(y0, s.y);
        y1 = std::max(y1, s.y);
    }
    const double shift_x = std::round((x0 + x1) / 2 / resolution) * resolution;
    const double shift_y = std::round((y0 + y1) / 2 / resolution) * resolution;
    octomap::OcTree tree(resolution);
    for (const samplemap::Scan& scan : log.scans) {
        samplemap::Pose2 s = scan.sensor_in_world();
        s.x -= shift_x;
        s.y -= shift_y;
        octomap::Pointcloud cloud;
        for (std::size_t b = 0; b < scan.ranges.size(); ++b) {
            const double d =
                samplemap::is_no_return(scan.ranges[b]) ? 2 * kMaxRange : scan.ranges[b];
            if (!(d > 0)) continue;
            const double bearing = s.theta + scan.angles[b];
            cloud.push_back(static_cast<float>(s.x + d * std::cos(bearing)),
                            static_cast<float>(s.y + d * std::sin(bearing)), 0.0f);
        }
        tree.insertPointCloud(
            cloud, octomap::point3d(static_cast<float>(s.x), static_cast<float>(s.y), 0.0f),
            kMaxRange);
    }
    return tree;
}

class MemoryCli : public ::testing::Test {
  protected:
    void SetUp() override {
        intel_ = samplemap::test::carmen_log("intel");
        SAMPLEMAP_REQUIRE_FILE(intel_);
    }
    std::string intel_;
};

TEST_F(MemoryCli, EachFigureMatchesAnIndependentComputation) {
    const std::string map = (scratch_dir() / "intel.samplemap").string();
    ASSERT_EQ(rawlog_reducer("reduce '" + intel_ + "' --reducer gbs --resolution 0.2 -o '" + map +
                             "' --quiet")
                  .exit_code,
              0);
    const auto dir = scratch_dir() / "out";
    const auto run = rawlog_reducer("memory '" + intel_ + "' --resolutions 0.2,0.1 --maps '" + map +
                                    "' --out '" + dir.string() + "' --json");
    ASSERT_EQ(run.exit_code, 0) << run.err;
    const nlohmann::json report = nlohmann::json::parse(run.out);

    const samplemap::ScanLog log = samplemap::read_carmen(intel_);
    const std::vector<Eigen::Vector2d> samples = samplemap::project(log).points;
    ASSERT_EQ(report["samples"], samples.size());
    const samplemap::BoundingBox box = samplemap::bounding_box(samples);
    ASSERT_EQ(report["grids"].size(), 2u);
    for (const nlohmann::json& grid : report["grids"]) {
        const double r = grid["resolution_m"];
        SCOPED_TRACE(r);
        // The thesis's count: 2 x 4 B per cell of the box, cells from its lower corner.
        const auto nx = static_cast<std::uint64_t>((box.hi.x() - box.lo.x()) / r) + 1;
        const auto ny = static_cast<std::uint64_t>((box.hi.y() - box.lo.y()) / r) + 1;
        EXPECT_EQ(grid["counting"]["cells"], nx * ny);
        EXPECT_EQ(grid["counting"]["bytes"], nx * ny * 8);

        mrpt::maps::COccupancyGridMap2D mrpt_grid(
            static_cast<float>(box.lo.x()), static_cast<float>(box.hi.x()),
            static_cast<float>(box.lo.y()), static_cast<float>(box.hi.y()), static_cast<float>(r));
        mrpt_grid.insertionOptions.maxDistanceInsertion = kMaxRange;
        for (const samplemap::Scan& scan : log.scans)
            mrpt_grid.insertObservation(samplemap::mrpt_adapter::to_observation(scan),
                                        mrpt::poses::CPose3D(scan.robot_pose.x, scan.robot_pose.y,
                                                             0, scan.robot_pose.theta, 0, 0));
        const std::size_t cells = std::size_t{mrpt_grid.getSizeX()} * mrpt_grid.getSizeY();
        EXPECT_EQ(grid["mrpt"]["cells_x"], mrpt_grid.getSizeX());
        EXPECT_EQ(grid["mrpt"]["cell_bytes"],
                  cells * sizeof(std::uint8_t));  // Debian's 8-bit cells
        EXPECT_GE(grid["mrpt"]["bytes"], cells);
        EXPECT_GT(grid["mrpt"]["file_bytes"], 0);

        octomap::OcTree tree = octree_by_insert_point_cloud(log, r);
        EXPECT_EQ(grid["octomap"]["bytes"], tree.memoryUsage());
        EXPECT_EQ(grid["octomap"]["nodes"], tree.size());
        std::ostringstream bt;
        tree.writeBinary(bt);
        EXPECT_EQ(grid["octomap"]["file_bytes"], bt.str().size());
    }
    const nlohmann::json& m = report["maps"][0];
    EXPECT_EQ(m["bytes_double"], m["points"].get<std::size_t>() * 16);
    EXPECT_EQ(m["bytes_float"], m["points"].get<std::size_t>() * 8);
    EXPECT_EQ(m["file_bytes"], samplemap::test::fs::file_size(map));
    EXPECT_GT(m["localisation_bytes"], m["lattice_bytes"]);
    // In MRPT the map holds its doubles and CPointsMap's three float arrays.
    samplemap::mrpt_adapter::CSampleBasedMap loaded;
    loaded.loadFromFile(map);
    EXPECT_GE(m["mrpt_map_bytes"], m["points"].get<std::size_t>() * (16 + 12));
    EXPECT_EQ(m["mrpt_map_bytes"], loaded.pointsBytes());
    EXPECT_EQ(report["crossovers"].size(), 5u);
    for (const char* name : {"memory.csv", "memory.json", "memory.png", "memory.svg",
                             "memory_size.png", "memory_size.svg", "memory_maps.csv"})
        EXPECT_TRUE(exists(dir / name)) << name;
    EXPECT_EQ(slurp(dir / "memory.csv").rfind("resolution_m,counting_cells,", 0), 0u);
}

TEST_F(MemoryCli, PointsFreeSpaceAndCachesAreATenthOfMrptsGridWithItsCache) {
    // The 5 % map of intel with its free space at 5 cm against MRPT's 5 cm grid, each with
    // what localisation adds: the map's likelihood lattice, the grid's likelihood cache.
    const std::string map = (scratch_dir() / "intel-ic5.samplemap").string();
    ASSERT_EQ(
        rawlog_reducer("reduce '" + intel_ + "' --reducer ic --size 5% -o '" + map + "' --quiet")
            .exit_code,
        0);
    const auto run =
        rawlog_reducer("memory '" + intel_ + "' --resolutions 0.05 --maps '" + map + "' --json");
    ASSERT_EQ(run.exit_code, 0) << run.err;
    const nlohmann::json report = nlohmann::json::parse(run.out);
    const nlohmann::json& m = report["maps"][0];
    const nlohmann::json& mrpt = report["grids"][0]["mrpt"];
    // The free space as the file holds it, measured here.
    const samplemap::StoredMap stored = samplemap::read_map_file(map);
    ASSERT_TRUE(stored.report.free_space.has_value());
    EXPECT_EQ(m["free_space_bytes"], stored.report.free_space->memory_bytes());
    EXPECT_GT(m["free_space_bytes"], 0u);
    // MRPT's cache: one double per cell.
    EXPECT_EQ(
        mrpt["likelihood_cache_bytes"],
        mrpt["cells_x"].get<std::size_t>() * mrpt["cells_y"].get<std::size_t>() * sizeof(double));
    const double sample_map = m["bytes_double"].get<double>() +
                              m["free_space_bytes"].get<double>() +
                              m["localisation_bytes"].get<double>();
    const double grid = mrpt["bytes"].get<double>() + mrpt["likelihood_cache_bytes"].get<double>();
    EXPECT_LE(sample_map, grid / 10) << sample_map << " B against " << grid << " B";
}

TEST_F(MemoryCli, RefusesBadCallsWithOneLineAndNoFiles) {
    const auto dir = scratch_dir() / "out";
    const std::string in = "'" + intel_ + "'";
    const std::string out = " --out '" + dir.string() + "'";
    struct Case {
        std::string arguments;
        int exit_code;
        std::string message;
    };
    std::string too_many;  // one more than memory_size's legend holds, with its two lines
    for (std::size_t r = 0; r + 1 < samplemap::kMaxChartSeries; ++r)
        too_many += (too_many.empty() ? "" : ",") + std::to_string(0.1 + 0.01 * r);
    const Case cases[] = {
        {"memory " + in + " --resolutions " + too_many + out, 2, "--resolutions, --maps"},
        {"memory " + in + " --resolutions 0" + out, 2, "--resolutions"},
        {"memory " + in + " --resolutions -0.05" + out, 2, "--resolutions"},
        {"memory " + in + " --resolutions ''" + out, 2, "--resolutions"},
        {"memory " + in + " --resolutions 0.05,abc" + out, 2, "--resolutions"},
        {"memory " + in + " --resolutions 0.001" + out, 2, "2^28 cells"},
        {"memory " + in + " --maps '" + (scratch_dir() / "missing.samplemap").string() + "'" + out,
         1, "missing.samplemap"},
        {"memory " + in + " --maps " + in + out, 1, "intel-corrected.log.gz"},
        {"memory '" + (scratch_dir() / "absent.log").string() + "'" + out, 1, "absent.log"},
    };
    for (const Case& c : cases) {
        const auto run = rawlog_reducer(c.arguments);
        EXPECT_EQ(run.exit_code, c.exit_code) << c.arguments << "\n" << run.err;
        EXPECT_NE(run.err.find(c.message), std::string::npos) << run.err;
        EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
        EXPECT_TRUE(run.out.empty()) << run.out;
        EXPECT_FALSE(exists(dir)) << c.arguments;
    }
}

TEST_F(MemoryCli, NeverWritesOverTheInputOrAMap) {
    const auto dir = scratch_dir();
    const auto input = dir / "memory.json";  // the name of one of the outputs, a link to intel
    samplemap::test::fs::remove(input);
    samplemap::test::fs::create_symlink(samplemap::test::fs::absolute(intel_), input);
    const auto run = rawlog_reducer("memory '" + input.string() + "' --resolutions 0.2 --out '" +
                                    dir.string() + "'");
    EXPECT_EQ(run.exit_code, 2) << run.err;
    EXPECT_NE(run.err.find("would overwrite the input"), std::string::npos) << run.err;
    EXPECT_EQ(slurp(input), slurp(intel_));
    EXPECT_FALSE(exists(dir / "memory.csv"));
}

}  // namespace
