// reduce --export gridmap on intel: the exported COccupancyGridMap2D loads as MRPT's apps load a
// .gridmap.gz, agrees with the full 5 cm counting grid of the same log computed here plainly
// (occupied: occupancy >= 0.5; free: crossed and below 0.5), and PlannerSimple2D plans in it.
#include <gtest/gtest.h>
#include <mrpt/io/CFileGZInputStream.h>
#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt/nav/planners/PlannerSimple2D.h>
#include <mrpt/serialization/CArchive.h>

#include <climits>
#include <cmath>
#include <deque>
#include <unordered_map>

#include "cli_runner.h"
#include "samplemap/geometry/projection.h"
#include "samplemap/io/carmen_reader.h"
#include "test_data.h"

namespace {

using samplemap::test::rawlog_reducer;
using samplemap::test::scratch_dir;
using samplemap::test::shell_quoted;

constexpr double kResolution = 0.05;
constexpr double kMaxRange = 10.0;

using Cell = std::pair<long, long>;

Cell cell_of(const Eigen::Vector2d& p) {
    return {static_cast<long>(std::floor(p.x() / kResolution)),
            static_cast<long>(std::floor(p.y() / kResolution))};
}

/// The counting model written plainly: each beam walked in steps of a twentieth of a cell,
/// every cell it touches before its end-point's gets a miss, the end-point's cell a hit; beams
/// beyond the max range or without a return clear their first 10 m.
struct CountingGrid {
    struct CellHash {
        std::size_t operator()(const Cell& c) const {
            return std::hash<long>()(c.first * 1000003L ^ c.second);
        }
    };
    std::unordered_map<Cell, std::pair<long, long>, CellHash> hits_misses;

    explicit CountingGrid(const samplemap::ScanLog& log) {
        for (const samplemap::Scan& scan : log.scans) {
            const samplemap::Pose2 s = scan.sensor_in_world();
            const Eigen::Vector2d from(s.x, s.y);
            for (std::size_t b = 0; b < scan.ranges.size(); ++b) {
                const double d = scan.ranges[b];
                const bool hit = std::isfinite(d) && d > 0 && d <= kMaxRange;
                if (!hit && std::isfinite(d) && d <= kMaxRange) continue;
                const double length = hit ? d : kMaxRange;
                const double a = s.theta + scan.angles[b];
                const Eigen::Vector2d to =
                    from + length * Eigen::Vector2d(std::cos(a), std::sin(a));
                const Cell end = cell_of(to);
                // A segment enters each cell once: a cell differing from the step before is new.
                const int steps = static_cast<int>(std::ceil(length / kResolution * 20));
                Cell last = {LONG_MIN, LONG_MIN};
                for (int i = 0; i <= steps; ++i) {
                    const Cell c = cell_of(from + (to - from) * (static_cast<double>(i) / steps));
                    if (c == last) continue;
                    last = c;
                    if (!hit || c != end) ++hits_misses[c].second;
                }
                if (hit) ++hits_misses[end].first;
            }
        }
    }
};

mrpt::maps::COccupancyGridMap2D load_gridmap(const std::string& path) {
    mrpt::io::CFileGZInputStream in(path);
    mrpt::maps::COccupancyGridMap2D grid;
    mrpt::serialization::archiveFrom(in) >> grid;
    return grid;
}

/// rawlog-reducer reduce LOG FLAGS --export gridmap --quiet -o OUT.
samplemap::test::CliResult reduce_to_gridmap(const std::string& log, const std::string& flags,
                                             const samplemap::test::fs::path& out) {
    return rawlog_reducer("reduce " + shell_quoted(log) + " " + flags +
                          " --export gridmap --quiet -o " + shell_quoted(out.string()));
}

TEST(GridmapExport, AgreesWithTheCountingGridAndPlansAPath) {
    const std::string log_path = samplemap::test::carmen_log("intel");
    SAMPLEMAP_REQUIRE_FILE(log_path);
    const auto out = scratch_dir() / "intel-gridmap";
    const auto run = reduce_to_gridmap(log_path, "--reducer ic --size 5%", out);
    ASSERT_EQ(run.exit_code, 0) << run.err;
    const std::string gridmap = out.string() + ".gridmap.gz";
    ASSERT_NE(run.out.find("wrote " + gridmap), std::string::npos) << run.out;
    const mrpt::maps::COccupancyGridMap2D grid = load_gridmap(gridmap);
    EXPECT_NEAR(grid.getResolution(), kResolution, 1e-6);

    const samplemap::ScanLog log = samplemap::read_carmen(log_path);
    const CountingGrid reference(log);
    // The exported cell holding a point: MRPT's cell values are the probability of being free.
    const auto value_at = [&](const Eigen::Vector2d& p) {
        const int x = grid.x2idx(p.x()), y = grid.y2idx(p.y());
        if (x < 0 || y < 0 || x >= static_cast<int>(grid.getSizeX()) ||
            y >= static_cast<int>(grid.getSizeY()))
            return 0.5f;
        return grid.getCell(x, y);
    };
    std::size_t free = 0, free_agreed = 0, occupied = 0, occupied_near = 0;
    for (const auto& [cell, counts] : reference.hits_misses) {
        const double h = static_cast<double>(counts.first), m = static_cast<double>(counts.second);
        const Eigen::Vector2d centre((cell.first + 0.5) * kResolution,
                                     (cell.second + 0.5) * kResolution);
        if (h / (h + m) >= 0.5) {
            ++occupied;
            bool near = false;
            for (int dy = -1; dy <= 1 && !near; ++dy)
                for (int dx = -1; dx <= 1 && !near; ++dx)
                    near = value_at(centre + kResolution * Eigen::Vector2d(dx, dy)) < 0.5f;
            occupied_near += near;
        } else if (m > 0) {
            ++free;
            free_agreed += value_at(centre) > 0.5f;
        }
    }
    // The shares, for --gtest_output=xml (docs/results.md).
    RecordProperty("free_cells", std::to_string(free_agreed) + " of " + std::to_string(free));
    RecordProperty("occupied_cells",
                   std::to_string(occupied_near) + " of " + std::to_string(occupied));
    ASSERT_GT(free, 100000u);
    ASSERT_GT(occupied, 5000u);
    EXPECT_GE(static_cast<double>(free_agreed) / free, 0.95)
        << free_agreed << " of " << free << " free cells";
    EXPECT_GE(static_cast<double>(occupied_near) / occupied, 0.95)
        << occupied_near << " of " << occupied << " occupied cells";

    // Two poses the robot stood at, far apart, are free, and a path joins them.
    const samplemap::Pose2 a = log.scans.front().robot_pose;
    samplemap::Pose2 b = a;
    for (const samplemap::Scan& scan : log.scans)
        if (std::hypot(scan.robot_pose.x - a.x, scan.robot_pose.y - a.y) >
            std::hypot(b.x - a.x, b.y - a.y))
            b = scan.robot_pose;
    ASSERT_GT(std::hypot(b.x - a.x, b.y - a.y), 10.0);
    EXPECT_GT(value_at({a.x, a.y}), 0.5f);
    EXPECT_GT(value_at({b.x, b.y}), 0.5f);
    mrpt::nav::PlannerSimple2D planner;
    planner.robotRadius = 0.15f;
    std::deque<mrpt::math::TPoint2D> path;
    bool not_found = true;
    planner.computePath(grid, mrpt::poses::CPose2D(a.x, a.y, 0), mrpt::poses::CPose2D(b.x, b.y, 0),
                        path, not_found);
    EXPECT_FALSE(not_found);
    ASSERT_GE(path.size(), 2u);
    EXPECT_NEAR(path.back().x, b.x, 0.5);
    EXPECT_NEAR(path.back().y, b.y, 0.5);
}

TEST(GridmapExport, NeedsTheFreeSpace) {
    const std::string log_path = samplemap::test::carmen_log("intel");
    SAMPLEMAP_REQUIRE_FILE(log_path);
    const auto out = scratch_dir() / "intel-no-free-space";
    const auto run = reduce_to_gridmap(log_path, "--free-space off", out);
    EXPECT_EQ(run.exit_code, 2);
    EXPECT_NE(run.err.find("--export gridmap needs the free space"), std::string::npos) << run.err;
    EXPECT_FALSE(samplemap::test::fs::exists(out.string() + ".samplemap"));
}

}  // namespace
