// PointGrid against brute force: nearest neighbours (with the lowest-index tie rule) and
// radius queries, on random points, duplicates, lattices full of ties, far queries and grids
// stretched by outliers.
#include "geometry/point_grid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <utility>
#include <vector>

#include "test_data.h"

namespace {

using samplemap::test::uniform_points;

using samplemap::PointGrid;
using Points = std::vector<Eigen::Vector2d>;
using Hits = std::vector<std::pair<std::size_t, double>>;

/// Written out as the grid computes it, so that results compare exactly.
double squared_distance(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    const double dx = a.x() - b.x(), dy = a.y() - b.y();
    return dx * dx + dy * dy;
}

PointGrid::Neighbour brute_nearest(const Points& points, const Eigen::Vector2d& q) {
    PointGrid::Neighbour best;
    for (std::size_t i = 0; i < points.size(); ++i) {
        const double d2 = squared_distance(points[i], q);
        if (d2 < best.squared_distance) best = {i, d2};  // strict: the lowest index keeps a tie
    }
    return best;
}

Hits brute_within(const Points& points, const Eigen::Vector2d& q, double radius) {
    Hits hits;
    for (std::size_t i = 0; i < points.size(); ++i) {
        const double d2 = squared_distance(points[i], q);
        if (d2 <= radius * radius) hits.emplace_back(i, d2);
    }
    return hits;
}

Hits grid_within(const PointGrid& grid, const Eigen::Vector2d& q, double radius) {
    Hits hits;
    grid.for_each_within(q, radius, [&](std::size_t i, double d2) { hits.emplace_back(i, d2); });
    std::sort(hits.begin(), hits.end());
    return hits;
}

/// Queries inside the points' square [0, 10]², around it, and far away in every direction.
Points queries(std::mt19937& rng) {
    Points q = uniform_points(rng, 200, -2.0, 12.0);
    for (const double far : {50.0, 1e3, 1e6}) {
        q.emplace_back(far, 5.0);
        q.emplace_back(-far, -far);
        q.emplace_back(5.0, -far);
        q.emplace_back(-far, 3 * far);
    }
    return q;
}

void expect_nearest_matches(const Points& points, const PointGrid& grid, const Points& qs) {
    for (const Eigen::Vector2d& q : qs) {
        const PointGrid::Neighbour expected = brute_nearest(points, q);
        const PointGrid::Neighbour got = grid.nearest(q);
        EXPECT_EQ(got.index, expected.index) << "q = " << q.transpose();
        EXPECT_DOUBLE_EQ(got.squared_distance, expected.squared_distance);
    }
}

TEST(PointGrid, NearestMatchesBruteForceOnRandomPoints) {
    for (const unsigned seed : {1u, 2u, 3u}) {
        std::mt19937 rng(seed);
        for (const std::size_t n : {1u, 2u, 17u, 1000u}) {
            const Points points = uniform_points(rng, n, 0.0, 10.0);
            const Points qs = queries(rng);
            for (const double cell : {0.01, 0.3, 2.0, 50.0}) {
                SCOPED_TRACE(testing::Message()
                             << "seed " << seed << " n " << n << " cell " << cell);
                expect_nearest_matches(points, PointGrid(points, cell), qs);
            }
        }
    }
}

TEST(PointGrid, NearestTwoMatchesBruteForce) {
    for (const unsigned seed : {4u, 5u}) {
        std::mt19937 rng(seed);
        for (const std::size_t n : {1u, 2u, 3u, 500u}) {
            Points points = uniform_points(rng, n, 0.0, 10.0);
            if (n > 2) points.push_back(points[1]);  // a duplicate: ties by index
            for (const double cell : {0.05, 1.0, 30.0}) {
                const PointGrid grid(points, cell);
                for (const Eigen::Vector2d& q : queries(rng)) {
                    // Brute force: sort by (distance, index).
                    std::vector<std::pair<double, std::size_t>> all;
                    for (std::size_t i = 0; i < points.size(); ++i)
                        all.emplace_back(squared_distance(points[i], q), i);
                    std::sort(all.begin(), all.end());
                    const auto [first, second] = grid.nearest_two(q);
                    ASSERT_EQ(first.index, all[0].second) << "q = " << q.transpose();
                    EXPECT_EQ(first.squared_distance, all[0].first);
                    if (points.size() < 2) {
                        EXPECT_EQ(second.index, PointGrid::kNone);
                    } else {
                        ASSERT_EQ(second.index, all[1].second) << "q = " << q.transpose();
                        EXPECT_EQ(second.squared_distance, all[1].first);
                    }
                }
            }
        }
    }
}

TEST(PointGrid, WithinMatchesBruteForceOnRandomPoints) {
    for (const unsigned seed : {4u, 5u}) {
        std::mt19937 rng(seed);
        const Points points = uniform_points(rng, 500, 0.0, 10.0);
        for (const double cell : {0.05, 0.4, 3.0}) {
            const PointGrid grid(points, cell);
            for (const Eigen::Vector2d& q : queries(rng)) {
                for (const double radius : {0.0, 0.1, 0.7, 3.0, 20.0}) {
                    SCOPED_TRACE(testing::Message() << "q " << q.transpose() << " r " << radius);
                    EXPECT_EQ(grid_within(grid, q, radius), brute_within(points, q, radius));
                }
            }
        }
    }
}

TEST(PointGrid, CandidatesIncludeEverythingWithin) {
    std::mt19937 rng(6);
    const Points points = uniform_points(rng, 300, 0.0, 10.0);
    const PointGrid grid(points, 0.5);
    for (const Eigen::Vector2d& q : queries(rng)) {
        Hits candidates;
        grid.for_each_candidate(q, 1.0,
                                [&](std::size_t i, double d2) { candidates.emplace_back(i, d2); });
        std::sort(candidates.begin(), candidates.end());
        const Hits within = brute_within(points, q, 1.0);
        EXPECT_TRUE(
            std::includes(candidates.begin(), candidates.end(), within.begin(), within.end()));
        for (const auto& [i, d2] : candidates)
            EXPECT_DOUBLE_EQ(d2, squared_distance(points[i], q));
    }
}

// Every point twice or more: the nearest is the first copy, and a radius query sees them all.
TEST(PointGrid, DuplicatesResolveToTheLowestIndex) {
    std::mt19937 rng(7);
    const Points distinct = uniform_points(rng, 50, 0.0, 1.0);
    Points points;
    for (int copy = 0; copy < 3; ++copy)
        points.insert(points.end(), distinct.begin(), distinct.end());
    std::shuffle(points.begin(), points.end(), rng);
    for (const double cell : {0.01, 0.1, 1.0}) {
        const PointGrid grid(points, cell);
        for (const Eigen::Vector2d& p : points) {
            const PointGrid::Neighbour got = grid.nearest(p);
            EXPECT_EQ(got.index, brute_nearest(points, p).index);
            EXPECT_EQ(got.squared_distance, 0.0);
            EXPECT_EQ(grid_within(grid, p, 0.0).size(), 3u);
        }
    }
}

// Integer lattice in scrambled index order; queries at half-integers are equidistant from two
// or four points, exactly (all values are small dyadic numbers), so the tie rule decides.
TEST(PointGrid, TiesResolveToTheLowestIndex) {
    Points points;
    for (int x = 0; x < 12; ++x)
        for (int y = 0; y < 9; ++y)
            points.emplace_back(x, y);
    std::mt19937 rng(8);
    std::shuffle(points.begin(), points.end(), rng);
    Points qs;
    for (int x = -2; x < 28; ++x)
        for (int y = -2; y < 22; ++y)
            qs.emplace_back(0.5 * x, 0.5 * y);
    qs.emplace_back(5.5, 1e6);
    qs.emplace_back(-1e6, 4.5);
    for (const double cell : {0.37, 1.0, 2.5}) {
        SCOPED_TRACE(testing::Message() << "cell " << cell);
        const PointGrid grid(points, cell);
        expect_nearest_matches(points, grid, qs);
        // Radius exactly 1 from a lattice point: its 4 neighbours lie on the circle.
        for (const Eigen::Vector2d& q : qs)
            EXPECT_EQ(grid_within(grid, q, 1.0), brute_within(points, q, 1.0));
    }
}

TEST(PointGrid, SinglePointIsNearestFromAnywhere) {
    const Points points = {{3.0, -4.0}};
    const PointGrid grid(points, 0.1);
    for (const Eigen::Vector2d& q : {Eigen::Vector2d(3.0, -4.0), Eigen::Vector2d(0.0, 0.0),
                                     Eigen::Vector2d(1e6, 1e6), Eigen::Vector2d(-1e9, 2.0)}) {
        const PointGrid::Neighbour got = grid.nearest(q);
        EXPECT_EQ(got.index, 0u);
        EXPECT_EQ(got.squared_distance, squared_distance(points[0], q));
    }
    EXPECT_EQ(grid.cell_count(), 1u);
}

// A few outliers kilometres away must not make a centimetre grid over the whole box.
TEST(PointGrid, OutliersCannotBlowUpTheCellCount) {
    std::mt19937 rng(9);
    Points points = uniform_points(rng, 2000, 0.0, 10.0);
    points.emplace_back(1e6, 0.0);
    points.emplace_back(0.0, -3e5);
    points.emplace_back(-7e5, 9e5);
    const PointGrid grid(points, 0.01);
    EXPECT_LE(grid.cell_count(),
              std::max(PointGrid::kMinCellCap, PointGrid::kCellsPerPoint * points.size()));
    EXPECT_GT(grid.cell_size(), 0.01);
    expect_nearest_matches(points, grid, queries(rng));
    EXPECT_EQ(grid_within(grid, {1e6, 1.0}, 2.0), brute_within(points, {1e6, 1.0}, 2.0));
}

// Points on one line, in two runs 98 m apart, make a grid one cell wide and 10^5 tall (or the
// reverse); a query in the gap expands ~5·10^4 rings, which must stay cheap, and exact.
TEST(PointGrid, PointsOnALine) {
    std::mt19937 rng(10);
    std::uniform_real_distribution<double> u(0.0, 2.0);
    Points vertical, horizontal;
    for (int i = 0; i < 20000; ++i) {
        const double t = u(rng), along = t < 1.0 ? t : t + 98.0;
        vertical.emplace_back(2.0, along);
        horizontal.emplace_back(along, -3.0);
    }
    const Points qs = {{2.0, 50.0},  {-3.0, 50.0}, {50.0, -3.0}, {1e4, 50.0},
                       {-1e6, -1e6}, {50.0, 1e5},  {2.0, -1e3}};
    for (const Points& points : {vertical, horizontal}) {
        const PointGrid grid(points, 0.001);
        expect_nearest_matches(points, grid, qs);
        for (const Eigen::Vector2d& q : qs)
            EXPECT_EQ(grid_within(grid, q, 1e4 - 48.0), brute_within(points, q, 1e4 - 48.0));
    }
}

TEST(PointGrid, OwnsItsCopyOfThePoints) {
    Points points = {{0.0, 0.0}, {1.0, 0.0}};
    const PointGrid grid(points, 0.5);
    points.assign(2, Eigen::Vector2d(100.0, 100.0));
    EXPECT_EQ(grid.nearest({0.9, 0.0}).index, 1u);
    EXPECT_DOUBLE_EQ(grid.nearest({0.9, 0.0}).squared_distance, 0.01);
}

TEST(PointGrid, EmptyGridHasNoNeighbours) {
    const PointGrid grid(Points{}, 1.0);
    EXPECT_TRUE(grid.empty());
    EXPECT_EQ(grid.nearest({0.0, 0.0}).index, PointGrid::kNone);
    EXPECT_TRUE(std::isinf(grid.nearest({0.0, 0.0}).squared_distance));
    EXPECT_TRUE(grid_within(grid, {0.0, 0.0}, 1e9).empty());
}

TEST(PointGrid, DegenerateQueries) {
    const Points points = {{0.0, 0.0}, {1.0, 1.0}};
    const PointGrid grid(points, 0.5);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    EXPECT_EQ(grid.nearest({nan, 0.0}).index, PointGrid::kNone);
    EXPECT_TRUE(grid_within(grid, {nan, 0.0}, 10.0).empty());
    EXPECT_TRUE(grid_within(grid, {0.0, 0.0}, -1.0).empty());
    EXPECT_TRUE(grid_within(grid, {0.0, 0.0}, nan).empty());
    EXPECT_EQ(grid_within(grid, {0.0, 0.0}, std::numeric_limits<double>::infinity()).size(), 2u);
}

TEST(PointGrid, RejectsBadInput) {
    const Points points = {{0.0, 0.0}};
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    for (const double cell : {0.0, -1.0, nan, inf})
        EXPECT_THROW(PointGrid(points, cell), std::invalid_argument) << cell;
    EXPECT_THROW(PointGrid(Points{{0.0, nan}}, 1.0), std::invalid_argument);
    EXPECT_THROW(PointGrid(Points{{inf, 0.0}}, 1.0), std::invalid_argument);
}

}  // namespace
