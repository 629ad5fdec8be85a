// The free-space model (freespace/free_space.h) and its queries (freespace/space_queries.h),
// each against a slow obvious version: the tiles against the cell flags they hold, the learned
// free space of a real log against a counting grid tallied cell by cell, the states and
// distances against brute force, the drawn poses against a plain list of the free cells.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <random>
#include <set>

#include "geometry/ray_casting.h"
#include "random_draws.h"
#include "samplemap/freespace/free_space.h"
#include "samplemap/freespace/space_queries.h"
#include "samplemap/io/carmen_reader.h"
#include "samplemap/io/file_reader.h"
#include "samplemap/io/input_error.h"
#include "samplemap/io/map_file.h"
#include "scratch_files.h"
#include "test_data.h"

namespace {

using samplemap::FreeSpace;
using samplemap::GridFrame;
using samplemap::SpaceQueries;
using samplemap::SpaceState;

/// Blobs of free cells on a grid whose sides are not multiples of the tile side, so that tiles
/// all free, all not free, mixed and cut by the grid's edge all occur.
std::vector<bool> blob_cells(const Eigen::Vector2i& cells, std::uint32_t seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<Eigen::Vector3d> blobs;
    for (int i = 0; i < 12; ++i)
        blobs.emplace_back(u(rng) * cells.x(), u(rng) * cells.y(), 2 + 14 * u(rng));
    std::vector<bool> free(static_cast<std::size_t>(cells.x() * cells.y()));
    for (int y = 0; y < cells.y(); ++y)
        for (int x = 0; x < cells.x(); ++x)
            for (const auto& b : blobs)
                if (std::hypot(x - b.x(), y - b.y()) < b.z())
                    free[static_cast<std::size_t>(x + cells.x() * y)] = true;
    return free;
}

std::string gunzipped(const std::string& gzip) {
    return samplemap::read_input_file(samplemap::test::write_file("free-space.gz", gzip).string());
}

GridFrame frame(double resolution, const Eigen::Vector2d& origin = {0, 0}) {
    GridFrame f;
    f.resolution = resolution;
    f.origin = origin;
    return f;
}

TEST(FreeSpace, TilesHoldExactlyTheCellsTheyWereBuiltFrom) {
    const Eigen::Vector2i cells(77, 45), first(-13, 6);
    const std::vector<bool> free = blob_cells(cells, 3);
    const FreeSpace space = FreeSpace::from_cells(frame(0.1, {0.25, -1}), first, cells, free, 0.3);
    std::uint64_t count = 0;
    std::set<std::pair<int, int>> listed;
    for (int y = -2; y < cells.y() + 2; ++y)
        for (int x = -2; x < cells.x() + 2; ++x) {
            const bool inside = x >= 0 && y >= 0 && x < cells.x() && y < cells.y();
            const bool expected = inside && free[static_cast<std::size_t>(x + cells.x() * y)];
            ASSERT_EQ(space.is_free_cell({x, y}), expected) << x << "," << y;
            const Eigen::Vector2d centre = Eigen::Vector2d(0.25, -1) +
                                           0.1 * (first + Eigen::Vector2i(x, y)).cast<double>() +
                                           Eigen::Vector2d(0.05, 0.05);
            ASSERT_EQ(space.is_free(centre), expected) << x << "," << y;
            count += expected;
        }
    ASSERT_EQ(space.free_cells(), count);
    ASSERT_GT(space.tiles().masks.size(), 0u);
    for (std::uint64_t k = 0; k < space.free_cells(); ++k) {
        const Eigen::Vector2i c = space.free_cell(k);
        EXPECT_TRUE(space.is_free_cell(c));
        listed.insert({c.x(), c.y()});
    }
    EXPECT_EQ(listed.size(), count);  // every free cell once
    // The stored tiles give the same free space back, and refuse what they cannot hold.
    EXPECT_EQ(FreeSpace::from_tiles(space.frame(), first, cells, space.tiles(), 0.3), space);
    FreeSpace::Tiles both = space.tiles();
    both.all_free[0] |= both.mixed[0] & -both.mixed[0];
    EXPECT_THROW(FreeSpace::from_tiles(space.frame(), first, cells, both, 0.3),
                 std::invalid_argument);
    FreeSpace::Tiles uniform = space.tiles();
    uniform.masks[0] = ~std::uint64_t{0};
    EXPECT_THROW(FreeSpace::from_tiles(space.frame(), first, cells, uniform, 0.3),
                 std::invalid_argument);
    FreeSpace::Tiles short_masks = space.tiles();
    short_masks.masks.pop_back();
    EXPECT_THROW(FreeSpace::from_tiles(space.frame(), first, cells, short_masks, 0.3),
                 std::invalid_argument);
}

class IntelFreeSpace : public ::testing::Test {
  protected:
    void SetUp() override {
        const std::string path = samplemap::test::carmen_log("intel");
        SAMPLEMAP_REQUIRE_FILE(path);
        samplemap::ScanLog all = samplemap::read_carmen(path);
        log_ = all;
        log_.scans.clear();
        for (std::size_t i = 0; i < all.scans.size(); i += 10)
            log_.scans.push_back(all.scans[i]);
        map_points_ = samplemap::test::every_nth(samplemap::project(log_).points, 20);
        space_ = samplemap::learn_free_space(log_, map_points_);
    }
    samplemap::ScanLog log_;
    std::vector<Eigen::Vector2d> map_points_;
    FreeSpace space_;
};

TEST_F(IntelFreeSpace, FreeCellsAreTheCountingGridsCrossedCellsBelowOneHalf) {
    // The counting grid kept cell by cell in a map, from the same traversal.
    const GridFrame f = frame(samplemap::defaults::free_space_resolution);
    std::map<std::pair<int, int>, std::pair<double, double>> counts;
    samplemap::cast_beams(
        log_, f, {},
        [&](const Eigen::Vector2i& c) {
            counts[{c.x(), c.y()}].second += 1;
        },
        [&](const Eigen::Vector2i& c) {
            counts[{c.x(), c.y()}].first += 1;
        });
    std::uint64_t free = 0;
    double radius = 0;
    for (const auto& [cell, hm] : counts) {
        const Eigen::Vector2i c(cell.first, cell.second);
        const bool expected = hm.second > 0 && hm.first / (hm.first + hm.second) < 0.5;
        ASSERT_EQ(space_.is_free_cell(c - space_.first_cell()), expected);
        free += expected;
        if (!expected && hm.first > 0) {
            const Eigen::Vector2d centre =
                (c.cast<double>() + Eigen::Vector2d(0.5, 0.5)) * f.resolution;
            double nearest = INFINITY;
            for (const Eigen::Vector2d& p : map_points_)
                nearest = std::min(nearest, (p - centre).norm());
            radius = std::max(radius, nearest);
        }
    }
    EXPECT_EQ(space_.free_cells(), free);
    EXPECT_GT(free, 100000u);
    EXPECT_NEAR(space_.occupied_radius(), radius, 1e-12);
}

TEST_F(IntelFreeSpace, StatesAndDistancesAgreeWithBruteForce) {
    const SpaceQueries queries(map_points_, space_);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-25.0, 25.0);
    int seen[3] = {0, 0, 0};
    for (int i = 0; i < 3000; ++i) {
        const Eigen::Vector2d q(u(rng), u(rng));
        double nearest = INFINITY;
        for (const Eigen::Vector2d& p : map_points_)
            nearest = std::min(nearest, (p - q).norm());
        ASSERT_DOUBLE_EQ(queries.distance_to_nearest_point(q), nearest);
        const SpaceState expected = space_.is_free(q)                     ? SpaceState::Free
                                    : nearest <= space_.occupied_radius() ? SpaceState::Occupied
                                                                          : SpaceState::Unknown;
        ASSERT_EQ(queries.state(q), expected);
        ++seen[static_cast<int>(expected)];
    }
    for (const int n : seen)
        EXPECT_GT(n, 50);  // every state occurs
}

TEST_F(IntelFreeSpace, DrawnPosesAreThoseOfAPlainListOfFreeCells) {
    const SpaceQueries queries(map_points_, space_);
    // The free cells listed in the order free_cell() counts them: tiles row by row, each
    // tile's cells row by row.
    std::vector<Eigen::Vector2i> cells;
    const int side = FreeSpace::kTileSide;
    const Eigen::Vector2i n = space_.cells();
    for (int ty = 0; ty * side < n.y(); ++ty)
        for (int tx = 0; tx * side < n.x(); ++tx)
            for (int y = 0; y < side; ++y)
                for (int x = 0; x < side; ++x)
                    if (space_.is_free_cell({tx * side + x, ty * side + y}))
                        cells.emplace_back(tx * side + x, ty * side + y);
    ASSERT_EQ(cells.size(), space_.free_cells());
    const auto poses = queries.draw_free_poses(2000, 11);
    samplemap::Random random(11);
    const GridFrame& f = space_.frame();
    for (const samplemap::Pose2& pose : poses) {
        const Eigen::Vector2i c = cells[random.below(cells.size())] + space_.first_cell();
        EXPECT_EQ(pose.x, f.origin.x() + (c.x() + random.unit()) * f.resolution);
        EXPECT_EQ(pose.y, f.origin.y() + (c.y() + random.unit()) * f.resolution);
        EXPECT_EQ(pose.theta, -M_PI + 2 * M_PI * random.unit());
        EXPECT_EQ(queries.state({pose.x, pose.y}), SpaceState::Free);
    }
    const auto again = queries.draw_free_poses(2000, 11);
    const auto other = queries.draw_free_poses(2000, 12);
    EXPECT_TRUE(std::equal(poses.begin(), poses.end(), again.begin(), [](auto& a, auto& b) {
        return a.x == b.x && a.y == b.y && a.theta == b.theta;
    }));
    EXPECT_NE(poses.front().x, other.front().x);
}

TEST_F(IntelFreeSpace, ClearCellsAndTheirPosesAreThoseOfABruteForceDistance) {
    const SpaceQueries queries(map_points_, space_);
    const double clearance = 0.2;
    const GridFrame& f = space_.frame();
    std::vector<std::uint64_t> expected;
    for (std::uint64_t i = 0; i < space_.free_cells(); ++i) {
        const Eigen::Vector2i c = space_.free_cell(i) + space_.first_cell();
        const Eigen::Vector2d centre =
            f.origin + (c.cast<double>() + Eigen::Vector2d(0.5, 0.5)) * f.resolution;
        double nearest = INFINITY;
        for (const Eigen::Vector2d& p : map_points_)
            nearest = std::min(nearest, (p - centre).norm());
        if (nearest >= clearance) expected.push_back(i);
    }
    const std::vector<std::uint64_t> clear = queries.clear_free_cells(clearance);
    EXPECT_EQ(clear, expected);
    // A clearance removes cells beside the walls, and not all of them.
    EXPECT_LT(clear.size(), space_.free_cells());
    EXPECT_GT(clear.size(), space_.free_cells() / 2);
    EXPECT_EQ(queries.clear_free_cells(0.0).size(), space_.free_cells());

    samplemap::Random random(5);
    for (const samplemap::Pose2& pose : queries.draw_free_poses(2000, 5, clearance)) {
        const Eigen::Vector2i c =
            space_.free_cell(expected[random.below(expected.size())]) + space_.first_cell();
        EXPECT_EQ(pose.x, f.origin.x() + (c.x() + random.unit()) * f.resolution);
        EXPECT_EQ(pose.y, f.origin.y() + (c.y() + random.unit()) * f.resolution);
        EXPECT_EQ(pose.theta, -M_PI + 2 * M_PI * random.unit());
    }
    for (const double bad : {-0.1, double(NAN), double(INFINITY)})
        EXPECT_THROW(queries.clear_free_cells(bad), std::invalid_argument);
}

TEST_F(IntelFreeSpace, TheMapFileKeepsTheFreeSpaceAndRefusesItDamaged) {
    samplemap::StoredMap map;
    map.points = map_points_;
    map.learning.reducer = samplemap::ReduceMethod::IncrementalClustering;
    map.input = {"intel", 1};
    map.report.free_space = space_;
    const std::string bytes = samplemap::map_file_bytes(map);
    const samplemap::StoredMap read =
        samplemap::parse_map_file(gunzipped(bytes), "intel.samplemap");
    ASSERT_TRUE(read.report.free_space.has_value());
    EXPECT_EQ(*read.report.free_space, space_);
    EXPECT_EQ(read.report.free_space->free_cells(), space_.free_cells());

    // Cut anywhere in the section, or with its size or a mask garbled: one line, no crash.
    const std::string plain = gunzipped(bytes);
    const std::size_t section =
        plain.size() - 1 - 8 * (2 * space_.tiles().mixed.size() + space_.tiles().masks.size()) -
        (1 + 3 * 8 + 4 * 4 + 8);
    ASSERT_EQ(plain[section], 1);  // the free space's flag
    for (const std::size_t cut : {section + 1, section + 30, plain.size() - 9, plain.size() - 1}) {
        try {
            samplemap::parse_map_file(plain.substr(0, cut), "cut.samplemap");
            ADD_FAILURE() << "a map cut at byte " << cut << " loaded";
        } catch (const samplemap::InputError& e) {
            EXPECT_NE(std::string(e.what()).find("truncated"), std::string::npos) << e.what();
        }
    }
    std::string huge = plain;
    const std::int32_t cells = 1 << 20;
    std::memcpy(&huge[section + 1 + 3 * 8 + 2 * 4], &cells, 4);
    std::memcpy(&huge[section + 1 + 3 * 8 + 3 * 4], &cells, 4);
    EXPECT_THROW(samplemap::parse_map_file(huge, "huge.samplemap"), samplemap::InputError);
    std::string garbled = plain;
    std::memset(&garbled[plain.size() - 9], 0xff, 8);  // the last mask: all free
    try {
        samplemap::parse_map_file(garbled, "garbled.samplemap");
        ADD_FAILURE() << "a garbled mask loaded";
    } catch (const samplemap::InputError& e) {
        EXPECT_NE(std::string(e.what()).find("mask is not mixed"), std::string::npos) << e.what();
    }
}

}  // namespace
