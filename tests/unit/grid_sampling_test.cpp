// Grid-based sampling (Alg. 3.1) against a hand-made example, a brute-force reference and the
// thesis's Sieg Hall reference sizes.
#include <gtest/gtest.h>

#include <map>
#include <random>

#include "reducers/grid_sampling.h"
#include "samplemap/geometry/projection.h"
#include "samplemap/mrpt/log_reader.h"
#include "test_data.h"

namespace {

using samplemap::GridFrame;
using samplemap::Model;
using Points = std::vector<Eigen::Vector2d>;

GridFrame frame(double resolution, Eigen::Vector2d origin = Eigen::Vector2d::Zero()) {
    GridFrame f;
    f.resolution = resolution;
    f.origin = origin;
    return f;
}

// The obvious reference: a std::map from cell to members, then the member nearest the mean.
Model brute_force_grid_sampling(const Points& points, const GridFrame& f) {
    std::map<std::pair<long, long>, std::vector<samplemap::SampleIndex>> cells;
    for (std::size_t i = 0; i < points.size(); ++i) {
        const Eigen::Vector2d q = (points[i] - f.origin) / f.resolution;
        cells[{static_cast<long>(std::floor(q.x())), static_cast<long>(std::floor(q.y()))}]
            .push_back(static_cast<samplemap::SampleIndex>(i));
    }
    Model model;
    for (const auto& [cell, members] : cells) {
        Eigen::Vector2d mean = Eigen::Vector2d::Zero();
        for (auto m : members)
            mean += points[m];
        mean /= static_cast<double>(members.size());
        auto best = members.front();
        for (auto m : members)
            if ((points[m] - mean).squaredNorm() < (points[best] - mean).squaredNorm()) best = m;
        model.push_back(best);
    }
    std::sort(model.begin(), model.end());
    return model;
}

TEST(GridSampling, PicksTheSampleNearestTheCentroid) {
    // Cell [0,1)²: centroid of the four is (0.4, 0.4); sample 2 at (0.45, 0.35) is nearest.
    // Cell [1,2)x[0,1) holds one sample, which is kept.
    const Points points = {{0.1, 0.1}, {0.9, 0.9}, {0.45, 0.35}, {0.15, 0.25}, {1.5, 0.5}};
    EXPECT_EQ(samplemap::grid_sampling(points, frame(1.0)), (Model{2, 4}));
    // Three samples near the origin and one at (0.9, 0.1). At 0.5 m the first three share a cell
    // whose centroid (0.2, 0.217) is nearest sample 2; at 1 m all four share one, nearest
    // sample 1; with the origin at x = 0.5 the cell border moves between them again.
    const Points more = {{0.1, 0.1}, {0.3, 0.3}, {0.2, 0.25}, {0.9, 0.1}};
    EXPECT_EQ(samplemap::grid_sampling(more, frame(0.5)), (Model{2, 3}));
    EXPECT_EQ(samplemap::grid_sampling(more, frame(1.0)), (Model{1}));
    EXPECT_EQ(samplemap::grid_sampling(more, frame(1.0, {0.5, 0.0})), (Model{2, 3}));
}

TEST(GridSampling, TiesGoToTheLowestIndex) {
    const Points points = {{0.25, 0.5}, {0.75, 0.5}};  // both 0.25 from the centroid
    EXPECT_EQ(samplemap::grid_sampling(points, frame(1.0)), (Model{0}));
}

TEST(GridSampling, MatchesBruteForceOnRandomPoints) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-20.0, 20.0);
    Points points(20000);
    for (auto& p : points)
        p = {u(rng), u(rng)};
    for (double r : {0.05, 0.3, 2.0, 100.0})
        EXPECT_EQ(samplemap::grid_sampling(points, frame(r, {0.013, -0.7})),
                  brute_force_grid_sampling(points, frame(r, {0.013, -0.7})))
            << r;
    // Sparse points over a huge extent take the sorting path instead of the dense one.
    points.push_back({1e5, -1e5});
    EXPECT_EQ(samplemap::grid_sampling(points, frame(0.01)),
              brute_force_grid_sampling(points, frame(0.01)));
}

TEST(GridSampling, RejectsBadResolution) {
    const Points points = {{0, 0}, {1e6, 0}};
    EXPECT_THROW(samplemap::grid_sampling(points, frame(0.0)), std::invalid_argument);
    EXPECT_THROW(samplemap::grid_sampling(points, frame(1e-12)), std::invalid_argument);
}

TEST(GridSampling, RealDataMatchesBruteForce) {
    const std::string path = samplemap::test::carmen_log("intel");
    SAMPLEMAP_REQUIRE_FILE(path);
    const auto samples = samplemap::project(samplemap::mrpt_adapter::read_log(path));
    EXPECT_EQ(samplemap::grid_sampling(samples.points, frame(0.05)),
              brute_force_grid_sampling(samples.points, frame(0.05)));
}

// Table 5.2's reference sizes for Sieg Hall: 9278 samples at 5 cm, 21290 at 2.5 cm.
TEST(GridSampling, SiegHallReferenceSizesWithinOnePercent) {
    const std::string path = samplemap::test::carmen_log("seattle");
    SAMPLEMAP_REQUIRE_FILE(path);
    const auto samples = samplemap::project(samplemap::mrpt_adapter::read_log(path));
    EXPECT_NEAR(samplemap::grid_sampling(samples.points, frame(0.05)).size(), 9278.0, 92.78);
    EXPECT_NEAR(samplemap::grid_sampling(samples.points, frame(0.025)).size(), 21290.0, 212.9);
}

}  // namespace
