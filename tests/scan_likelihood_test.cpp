// The scan likelihood against the obvious evaluation: every map point visited, the mixture of
// Eq. 2.4 summed term by term.
#include "samplemap/scan_likelihood.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "samplemap/bounding_box.h"
#include "test_data.h"

namespace samplemap {
namespace {

/// ln[(1 - w)/k Σ_i N(x; μ_i, σ²I) [|x - μ_i| <= cσ] + w/A] by brute force; with
/// truncate = false every component counts.
double reference_log_density(const std::vector<Eigen::Vector2d>& map, const Eigen::Vector2d& x,
                             const ScanLikelihoodOptions& o, double area, bool truncate) {
    double sum = 0;
    for (const Eigen::Vector2d& mu : map) {
        const double d2 = (x - mu).squaredNorm();
        if (truncate && d2 > o.cutoff * o.sigma * o.cutoff * o.sigma) continue;
        sum += std::exp(-d2 / (2 * o.sigma * o.sigma)) / (2 * M_PI * o.sigma * o.sigma);
    }
    return std::log((1 - o.outlier_weight) * sum / map.size() + o.outlier_weight / area);
}

TEST(ScanLikelihood, EqualsTheBruteForceMixtureOnIntel) {
    SAMPLEMAP_REQUIRE_FILE(test::carmen_log("intel"));
    const auto& samples = test::carmen_samples("intel");
    const std::vector<Eigen::Vector2d> map = test::every_nth(samples, 20);
    const ScanLikelihoodOptions options;
    const ScanLikelihood likelihood(map, options);
    const BoundingBox box = bounding_box(map);
    const double margin = options.cutoff * options.sigma;
    EXPECT_DOUBLE_EQ(likelihood.outlier_area(),
                     (box.extent().x() + 2 * margin) * (box.extent().y() + 2 * margin));

    // Query at held-out samples (on walls) and at random places (mostly free space).
    std::mt19937 rng(7);
    std::vector<Eigen::Vector2d> queries = test::every_nth(samples, 1500, 3);
    for (const auto& p : test::uniform_points(rng, 100, -15, 15))
        queries.push_back(p);
    // Each dropped term is below (1 - w)/k · e^(-c²/2)/(2πσ²), and at most k are dropped.
    const double dropped_bound = (1 - options.outlier_weight) *
                                 std::exp(-options.cutoff * options.cutoff / 2) /
                                 (2 * M_PI * options.sigma * options.sigma);
    int truncated_somewhere = 0;
    for (const Eigen::Vector2d& x : queries) {
        const double fast = likelihood.log_density(x);
        const double truncated =
            reference_log_density(map, x, options, likelihood.outlier_area(), true);
        EXPECT_NEAR(fast, truncated, 1e-12 * std::max(1.0, std::abs(truncated)));
        const double full =
            reference_log_density(map, x, options, likelihood.outlier_area(), false);
        EXPECT_GE(full, fast - 1e-12);
        EXPECT_LE(std::exp(full), std::exp(fast) + dropped_bound * (1 + 1e-12));
        truncated_somewhere += full > fast;
    }
    EXPECT_GT(truncated_somewhere, 0);  // the bound was put to the test
}

TEST(ScanLikelihood, SumsTheEndPointsAtTheRobotPose) {
    std::mt19937 rng(3);
    const std::vector<Eigen::Vector2d> map = test::uniform_points(rng, 500, 0, 10);
    const ScanLikelihood likelihood(map, {});
    const std::vector<Eigen::Vector2d> end_points = test::uniform_points(rng, 40, -3, 3);
    const Pose2 pose{4.0, 5.0, 0.7};
    double expected = 0;
    for (const Eigen::Vector2d& z : end_points) {
        const Pose2 world = compose(pose, Pose2{z.x(), z.y(), 0.0});
        expected += likelihood.log_density({world.x, world.y});
    }
    EXPECT_NEAR(likelihood.log_likelihood(end_points, pose), expected, 1e-9);
}

TEST(ScanLikelihood, AnEndPointFarFromTheMapCostsExactlyTheOutlierFloor) {
    const std::vector<Eigen::Vector2d> map = {{0, 0}, {1, 0}, {0, 1}};
    ScanLikelihoodOptions options;
    options.outlier_weight = 0.1;
    const ScanLikelihood likelihood(map, options);
    EXPECT_DOUBLE_EQ(likelihood.log_density({50, 50}), std::log(0.1 / likelihood.outlier_area()));
    EXPECT_GT(likelihood.log_density({0, 0}), likelihood.log_density({0.5, 0.5}));
}

TEST(ScanLikelihood, EmptyMapCarriesNoInformation) {
    const ScanLikelihood likelihood({}, {});
    EXPECT_EQ(likelihood.log_likelihood({{1, 2}, {3, 4}}, {}), 0.0);
}

TEST(ScanLikelihood, RejectsImpossibleOptions) {
    ScanLikelihoodOptions options;
    options.sigma = 0;
    EXPECT_THROW(ScanLikelihood({}, options), std::invalid_argument);
    options = {};
    options.outlier_weight = 0;
    EXPECT_THROW(ScanLikelihood({}, options), std::invalid_argument);
    options = {};
    options.cutoff = std::nan("");
    EXPECT_THROW(ScanLikelihood({}, options), std::invalid_argument);
}

}  // namespace
}  // namespace samplemap
