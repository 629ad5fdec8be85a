// Farthest-point sampling against the naive O(nk) loop of Alg. 3.4.
#include <gtest/gtest.h>

#include <random>

#include "reducers/farthest_point_sampling.h"
#include "samplemap/geometry/projection.h"
#include "samplemap/mrpt/log_reader.h"
#include "test_data.h"

namespace {

using samplemap::FarthestPointOptions;
using samplemap::Model;
using Points = std::vector<Eigen::Vector2d>;

// Alg. 3.4 as written: every step scans all samples. Selected samples are excluded and ties go
// to the lowest index (strict '>' over increasing i), the documented rule of the fast version.
Model naive_fps(const Points& points, std::size_t k, samplemap::SampleIndex first) {
    std::vector<double> d2(points.size(), std::numeric_limits<double>::infinity());
    std::vector<bool> selected(points.size(), false);
    Model order;
    samplemap::SampleIndex next = first;
    while (true) {
        order.push_back(next);
        selected[next] = true;
        if (order.size() == k) return order;
        const Eigen::Vector2d added = points[next];
        double best = -1;
        for (std::size_t i = 0; i < points.size(); ++i) {
            d2[i] = std::min(d2[i], (points[i] - added).squaredNorm());
            if (!selected[i] && d2[i] > best) {
                best = d2[i];
                next = static_cast<samplemap::SampleIndex>(i);
            }
        }
    }
}

Model fps(const Points& points, std::size_t k, std::int64_t first, double cell = 0) {
    FarthestPointOptions o;
    o.size = k;
    o.first = first;
    o.cell_size = cell;
    return samplemap::farthest_point_sampling(points, o).order;
}

TEST(FarthestPointSampling, HandExample) {
    // From 0: the farthest is 3 (x = 10), then 2 (x = 6 is 4 from 10, 6 from 0), then 1.
    const Points points = {{0, 0}, {2, 0}, {6, 0}, {10, 0}};
    EXPECT_EQ(fps(points, 4, 0), (Model{0, 3, 2, 1}));
    const auto r = samplemap::farthest_point_sampling(points, {4, 0, 0, 0, false, {}});
    EXPECT_TRUE(std::isinf(r.squared_radius[0]));
    EXPECT_EQ(r.squared_radius[1], 100.0);
    EXPECT_EQ(r.squared_radius[2], 16.0);
    EXPECT_EQ(r.squared_radius[3], 4.0);
}

TEST(FarthestPointSampling, TiesAndDuplicatesFollowTheIndexRule) {
    // Equidistant candidates: the lowest index wins; duplicates come last, never twice.
    const Points points = {{0, 0}, {1, 0}, {-1, 0}, {0, 0}, {1, 0}};
    EXPECT_EQ(fps(points, 5, 0), naive_fps(points, 5, 0));
    EXPECT_EQ(fps(points, 5, 0), (Model{0, 1, 2, 3, 4}));
}

TEST(FarthestPointSampling, MatchesNaiveOnRandomPointsForAnyBucketSize) {
    std::mt19937 rng(3);
    std::normal_distribution<double> g(0.0, 5.0);
    Points points(3000);
    for (auto& p : points)
        p = {g(rng), g(rng) * 0.3};
    const Model reference = naive_fps(points, 800, 17);
    for (double cell : {0.0, 0.01, 0.5, 3.0, 100.0})
        EXPECT_EQ(fps(points, 800, 17, cell), reference);
}

TEST(FarthestPointSampling, SeedChoosesTheFirstSampleReproducibly) {
    const Points points = {{0, 0}, {1, 0}, {2, 0}, {3, 0}, {4, 0}, {5, 0}};
    FarthestPointOptions o;
    o.size = 3;
    o.seed = 42;
    const Model a = samplemap::farthest_point_sampling(points, o).order;
    EXPECT_EQ(a, samplemap::farthest_point_sampling(points, o).order);
    EXPECT_EQ(a, naive_fps(points, 3, a.front()));
}

TEST(FarthestPointSampling, RejectsImpossibleRequests) {
    const Points points = {{0, 0}, {1, 0}};
    EXPECT_THROW(fps(points, 3, 0), std::invalid_argument);
    EXPECT_THROW(fps(points, 1, 2), std::invalid_argument);
    EXPECT_TRUE(fps(points, 0, 0).empty());
}

// The real logs, several first samples: identical sequences to the naive loop.
class FarthestPointRealData : public ::testing::TestWithParam<const char*> {};

TEST_P(FarthestPointRealData, MatchesNaive) {
    const std::string path = samplemap::test::carmen_log(GetParam());
    SAMPLEMAP_REQUIRE_FILE(path);
    const Points& all = samplemap::test::carmen_samples(GetParam());
    // Every third sample keeps the naive reference quick while keeping the real structure.
    Points points;
    for (std::size_t i = 0; i < all.size(); i += 3)
        points.push_back(all[i]);
    std::mt19937 rng(11);
    for (int run = 0; run < 3; ++run) {
        const auto first = static_cast<samplemap::SampleIndex>(rng() % points.size());
        ASSERT_EQ(fps(points, 2000, first), naive_fps(points, 2000, first)) << "first " << first;
    }
}

INSTANTIATE_TEST_SUITE_P(Radish, FarthestPointRealData,
                         ::testing::Values("intel", "seattle", "aces"));

}  // namespace
