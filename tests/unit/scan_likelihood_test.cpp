// The scan likelihood against the obvious evaluation: every map point visited, the mixture of
// Eq. 2.4 summed term by term.
#include "samplemap/localisation/scan_likelihood.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "geometry/bounding_box.h"
#include "samplemap/io/carmen_reader.h"
#include "test_data.h"

namespace samplemap {
namespace {

/// ln[(1 - w)/k · Σ_i K(|x - μ_i|) / ∫K + w/A] by brute force, with u = d²/2σ², u_c = c²/2,
/// K = e^(-u) - e^(-u_c)(1 + u_c - u) for u <= u_c, and ∫K integrated numerically here
/// (midpoint rule over the disc).
double reference_log_density(const std::vector<Eigen::Vector2d>& map, const Eigen::Vector2d& x,
                             const ScanLikelihoodOptions& o, double area) {
    const double r = o.cutoff * o.sigma, uc = o.cutoff * o.cutoff / 2;
    const auto kernel = [&](double d2) {
        const double u = d2 / (2 * o.sigma * o.sigma);
        return u <= uc ? std::exp(-u) - std::exp(-uc) * (1 + uc - u) : 0.0;
    };
    double mass = 0;
    const int steps = 20000;
    for (int i = 0; i < steps; ++i) {
        const double radius = (i + 0.5) * r / steps;
        mass += kernel(radius * radius) * 2 * M_PI * radius * (r / steps);
    }
    double sum = 0;
    for (const Eigen::Vector2d& mu : map)
        sum += kernel((x - mu).squaredNorm());
    return std::log((1 - o.outlier_weight) * sum / (map.size() * mass) + o.outlier_weight / area);
}

TEST(ScanLikelihood, EqualsTheBruteForceMixtureOnIntel) {
    SAMPLEMAP_REQUIRE_FILE(test::carmen_log("intel"));
    const auto& samples = test::carmen_samples("intel");
    const std::vector<Eigen::Vector2d> map = test::every_nth(samples, 20);
    ScanLikelihoodOptions options;
    options.lattice_step = 0;  // every end-point summed exactly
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
    for (const Eigen::Vector2d& x : queries) {
        const double expected = reference_log_density(map, x, options, likelihood.outlier_area());
        EXPECT_NEAR(likelihood.log_density(x), expected, 1e-8 * std::max(1.0, std::abs(expected)));
    }
}

/// End-points of every 10th beam of intel's scans as particles see them: at the corrected pose,
/// and at that pose moved by up to ±0.5 m and ±10° (seed 5), where particles spend most of a
/// filter's evaluations.
std::vector<Eigen::Vector2d> intel_end_points(bool perturbed) {
    const ScanLog log = read_carmen(test::carmen_log("intel"));
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> shift(-0.5, 0.5), turn(-0.1745, 0.1745);
    std::vector<Eigen::Vector2d> points;
    for (std::size_t s = 0; s < log.scans.size(); ++s) {
        const Scan& scan = log.scans[s];
        Pose2 robot = scan.robot_pose;
        if (perturbed)
            robot = {robot.x + shift(rng), robot.y + shift(rng), robot.theta + turn(rng)};
        const Pose2 sensor = compose(robot, scan.sensor_pose);
        for (std::size_t b = 0; b < scan.ranges.size(); b += 10) {
            const double range = scan.ranges[b];
            if (!(range > 0 && range <= 10)) continue;
            const Pose2 end = compose(sensor, Pose2{range * std::cos(scan.angles[b]),
                                                    range * std::sin(scan.angles[b]), 0.0});
            points.emplace_back(end.x, end.y);
        }
    }
    return points;
}

TEST(ScanLikelihood, TheLatticeStaysWithinAFifthOfANatOfTheExactValueOnRealScans) {
    SAMPLEMAP_REQUIRE_FILE(test::carmen_log("intel"));
    const std::vector<Eigen::Vector2d> map = test::every_nth(test::carmen_samples("intel"), 20);
    const BoundingBox box = bounding_box(map);
    for (const bool perturbed : {false, true}) {
        const std::vector<Eigen::Vector2d> queries = intel_end_points(perturbed);
        ASSERT_GT(queries.size(), 10000u);
        for (const double sigma : {0.05, 0.10, 0.20}) {
            ScanLikelihoodOptions options;  // default: the lattice, step σ/2
            options.sigma = sigma;
            const ScanLikelihood lattice(map, options);
            ASSERT_TRUE(lattice.has_lattice());
            options.lattice_step = 0;
            const ScanLikelihood exact(map, options);
            double worst = 0, sum = 0;
            for (const Eigen::Vector2d& x : queries) {
                const double error = std::abs(lattice.log_density(x) - exact.log_density(x));
                worst = std::max(worst, error);
                sum += error;
            }
            const std::string at = "sigma " + std::to_string(sigma) +
                                   (perturbed ? ", perturbed poses" : ", true poses");
            std::printf("lattice vs exact, %s: mean %.4f, worst %.3f nats per end-point\n",
                        at.c_str(), sum / queries.size(), worst);
            // Measured: mean 0.0007-0.0031, worst 0.02-0.10 nats, the worst where ln p
            // bends onto the floor at the cutoff.
            EXPECT_LE(sum / queries.size(), 0.005) << at;
            EXPECT_LE(worst, 0.2) << at;
            EXPECT_GT(worst, 0.0) << at;  // it is an approximation, and the test can see it
            // Only the tiles near map points are stored: at σ = 0.05 m, under half of the
            // whole box's nodes at 2 B each; never more than the box and its tile index.
            const double step = ScanLikelihoodOptions().lattice_step * sigma;
            const double reach = options.cutoff * sigma;
            const double nodes = ((box.extent().x() + 2 * reach) / step + 6) *
                                 ((box.extent().y() + 2 * reach) / step + 6);
            const double bytes = static_cast<double>(lattice.lattice_bytes());
            EXPECT_LT(bytes, (2 + 4.0 / 64) * nodes + 1024) << at;
            if (sigma == 0.05) {
                EXPECT_LT(bytes, 0.5 * 2 * nodes) << at;
            }
            // Far outside the map the floor is exact.
            EXPECT_EQ(lattice.log_density({1e3, -1e3}), exact.log_density({1e3, -1e3})) << at;
        }
    }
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

TEST(ScanLikelihood, SumsAnyNumberOfEndPointsAsTheirDensitiesOneByOne) {
    // log_likelihood reads the lattice four end-points at a time and the rest one by one; every
    // count, with end-points on and off the lattice, must give the densities' sum.
    std::mt19937 rng(11);
    const std::vector<Eigen::Vector2d> map = test::uniform_points(rng, 500, 0, 10);
    const ScanLikelihood likelihood(map, {});
    ASSERT_TRUE(likelihood.has_lattice());
    std::vector<Eigen::Vector2d> end_points = test::uniform_points(rng, 42, -4, 4);
    end_points.insert(end_points.begin() + 2, Eigen::Vector2d(1e3, 0));  // far off the lattice
    const Pose2 pose{4.0, 5.0, -0.3};
    double expected = 0;
    for (std::size_t count = 0; count <= end_points.size(); ++count) {
        EXPECT_NEAR(likelihood.log_likelihood(end_points.data(), count, pose), expected, 1e-9)
            << count << " end-points";
        if (count == end_points.size()) break;
        const Eigen::Vector2d& z = end_points[count];
        const Pose2 world = compose(pose, Pose2{z.x(), z.y(), 0.0});
        expected += likelihood.log_density({world.x, world.y});
    }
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

TEST(ScanLikelihood, RejectsOptionsOutsideWhatItIsMadeFor) {
    // Below a cutoff of 1 the normaliser cancels; above 10 an evaluation can take minutes.
    for (const auto& [change, key] :
         std::vector<std::pair<void (*)(ScanLikelihoodOptions&), std::string>>{
             {[](ScanLikelihoodOptions& o) { o.sigma = 0; }, "sigma"},
             {[](ScanLikelihoodOptions& o) { o.sigma = 1e-10; }, "sigma"},
             {[](ScanLikelihoodOptions& o) { o.cutoff = 0.5; }, "cutoff"},
             {[](ScanLikelihoodOptions& o) { o.cutoff = 1e6; }, "cutoff"},
             {[](ScanLikelihoodOptions& o) { o.cutoff = std::nan(""); }, "cutoff"},
             {[](ScanLikelihoodOptions& o) { o.outlier_weight = 0; }, "outlier_weight"},
             {[](ScanLikelihoodOptions& o) { o.lattice_step = 1e-9; }, "lattice_step"},
             {[](ScanLikelihoodOptions& o) { o.lattice_step = -1; }, "lattice_step"}}) {
        ScanLikelihoodOptions options;
        change(options);
        EXPECT_EQ(options.problem().rfind(key + ":", 0), 0u) << options.problem();
        EXPECT_THROW(ScanLikelihood({}, options), std::invalid_argument) << key;
    }
    EXPECT_EQ(ScanLikelihoodOptions().problem(), "");
}

TEST(ScanLikelihood, AStrayFarPointMeansExactEvaluationNotACoarseLattice) {
    std::mt19937 rng(9);
    std::vector<Eigen::Vector2d> map = test::uniform_points(rng, 2000, 0, 20);
    const ScanLikelihood normal(map, {});
    EXPECT_TRUE(normal.has_lattice());
    map.emplace_back(10000, 10000);  // 10 km away: the box would need 10^11 nodes
    const ScanLikelihood stray(map, {});
    EXPECT_FALSE(stray.has_lattice());
    EXPECT_EQ(stray.lattice_bytes(), 0u);
    ScanLikelihoodOptions exact_options;
    exact_options.lattice_step = 0;
    const ScanLikelihood exact(map, exact_options);
    for (const Eigen::Vector2d& x : test::uniform_points(rng, 50, 0, 20))
        EXPECT_EQ(stray.log_density(x), exact.log_density(x));
}

}  // namespace
}  // namespace samplemap
