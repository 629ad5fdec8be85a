// Incremental clustering (Alg. 3.3) against a brute-force transcription of the algorithm.
#include <gtest/gtest.h>

#include <random>

#include "reducers/incremental_clustering.h"
#include "samplemap/geometry/projection.h"
#include "samplemap/mrpt/log_reader.h"
#include "test_data.h"

namespace {

using samplemap::IncrementalClusteringOptions;
using samplemap::Model;
using Points = std::vector<Eigen::Vector2d>;

// Alg. 3.3 line by line, with O(n) scans for every nearest-unassigned query.
Model brute_force_ic(const Points& points, double r_max, samplemap::SampleIndex first) {
    std::vector<bool> assigned(points.size(), false);
    std::size_t left = points.size();
    Model seeds{first};
    assigned[first] = true;
    --left;
    while (left > 0) {
        const Eigen::Vector2d seed = points[seeds.back()];
        samplemap::SampleIndex nearest = 0;
        double best = std::numeric_limits<double>::infinity();
        for (std::size_t i = 0; i < points.size(); ++i) {
            const double d2 = (points[i] - seed).squaredNorm();
            if (!assigned[i] && d2 < best) {
                best = d2;
                nearest = static_cast<samplemap::SampleIndex>(i);
            }
        }
        if (best > r_max * r_max) seeds.push_back(nearest);  // a new cluster
        assigned[nearest] = true;
        --left;
    }
    return seeds;
}

samplemap::IncrementalClusteringResult ic(const Points& points, double r, std::int64_t first) {
    IncrementalClusteringOptions o;
    o.radius = r;
    o.first = first;
    return samplemap::incremental_clustering(points, o);
}

void expect_valid_clustering(const Points& points, double r,
                             const samplemap::IncrementalClusteringResult& result) {
    std::vector<bool> is_seed(points.size(), false);
    for (std::size_t c = 0; c < result.seeds.size(); ++c) {
        const auto s = result.seeds[c];
        ASSERT_FALSE(is_seed[s]) << "seed listed twice";
        is_seed[s] = true;
        EXPECT_EQ(result.cluster_of[s], c) << "a seed belongs to its own cluster";
    }
    for (std::size_t i = 0; i < points.size(); ++i) {
        ASSERT_LT(result.cluster_of[i], result.seeds.size());
        const auto seed = result.seeds[result.cluster_of[i]];
        ASSERT_LE((points[i] - points[seed]).norm(), r * (1 + 1e-12)) << i;
    }
}

TEST(IncrementalClustering, HandExample) {
    // r = 1: seed 0 absorbs 1; the nearest unassigned to 0 is 2 (x = 3), which absorbs 3.
    const Points points = {{0, 0}, {1, 0}, {3, 0}, {3.5, 0}, {10, 0}};
    const auto result = ic(points, 1.0, 0);
    EXPECT_EQ(result.seeds, (Model{0, 2, 4}));
    EXPECT_EQ(result.cluster_of, (std::vector<std::uint32_t>{0, 0, 1, 1, 2}));
}

TEST(IncrementalClustering, MatchesBruteForceOnRandomPoints) {
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(0.0, 10.0);
    Points points(3000);
    for (auto& p : points)
        p = {u(rng), u(rng) * 0.2};
    points.push_back({500.0, -300.0});  // an outlier far from everything
    for (double r : {0.01, 0.1, 0.5, 3.0}) {
        const auto result = ic(points, r, 7);
        EXPECT_EQ(result.seeds, brute_force_ic(points, r, 7)) << r;
        expect_valid_clustering(points, r, result);
    }
}

TEST(IncrementalClustering, SameSeedSameMap) {
    const Points points = {{0, 0}, {1, 0}, {2, 0}, {3, 0}, {7, 1}, {9, 9}};
    IncrementalClusteringOptions o;
    o.radius = 1.5;
    o.seed = 99;
    const auto a = samplemap::incremental_clustering(points, o);
    EXPECT_EQ(a.seeds, samplemap::incremental_clustering(points, o).seeds);
    EXPECT_EQ(a.seeds, brute_force_ic(points, 1.5, a.seeds.front()));
}

// Samples on an axis-parallel line span no area: the grid's cap once counted no cells across
// the line, so 2 samples 2,000 km apart at r = 0.1 mm asked for 10^10 cells along it, and the
// count overflowed (std::length_error); 200 km apart, 8 GB. The cap counts the cells the grid
// has, so both take a handful.
TEST(IncrementalClustering, SamplesOnALineFarApartGetAGridThatFits) {
    for (const Points& points :
         {Points{{-1e6, 0.0}, {1e6, 0.0}}, Points{{3.0, -1e6}, {3.0, 1e6}, {3.0, 0.5}},
          Points{{-1e6, 0.0}, {1e6, 1e-9}, {0.0, 0.0}, {0.0, 2e-4}}}) {
        const auto result = ic(points, 1e-4, 0);
        EXPECT_EQ(result.seeds, brute_force_ic(points, 1e-4, 0));
        expect_valid_clustering(points, 1e-4, result);
    }
}

TEST(IncrementalClustering, RejectsBadOptions) {
    const Points points = {{0, 0}};
    EXPECT_THROW(ic(points, 0.0, 0), std::invalid_argument);
    EXPECT_THROW(ic(points, 1.0, 1), std::invalid_argument);
}

class IncrementalClusteringRealData : public ::testing::TestWithParam<const char*> {};

TEST_P(IncrementalClusteringRealData, MatchesBruteForceAndHoldsTheRadius) {
    const std::string path = samplemap::test::carmen_log(GetParam());
    SAMPLEMAP_REQUIRE_FILE(path);
    const Points all = samplemap::project(samplemap::mrpt_adapter::read_log(path)).points;
    // The full set for the invariants; every 8th sample for the O(n²) reference.
    expect_valid_clustering(all, 0.05, ic(all, 0.05, 1234));
    Points subset;
    for (std::size_t i = 0; i < all.size(); i += 8)
        subset.push_back(all[i]);
    for (double r : {0.05, 0.2})
        EXPECT_EQ(ic(subset, r, 42).seeds, brute_force_ic(subset, r, 42));
}

INSTANTIATE_TEST_SUITE_P(Radish, IncrementalClusteringRealData,
                         ::testing::Values("intel", "seattle"));

}  // namespace
