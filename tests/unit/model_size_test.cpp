// The BIC_E model-size curve (Sec. 2.2): the incremental error of one farthest-point run
// against E computed from scratch, and the minimiser against brute force.
#include <gtest/gtest.h>

#include <stdexcept>

#include "optimisers/snapping.h"
#include "samplemap/evaluation/model_size.h"
#include "samplemap/evaluation/squared_error.h"
#include "samplemap/geometry/projection.h"
#include "samplemap/mrpt/log_reader.h"
#include "test_data.h"

namespace {

TEST(ModelSize, CurveMatchesErrorFromScratchOnRealData) {
    const std::string path = samplemap::test::carmen_log("seattle");
    SAMPLEMAP_REQUIRE_FILE(path);
    const auto points = samplemap::project(samplemap::mrpt_adapter::read_log(path)).points;
    const auto curve = samplemap::farthest_point_error_curve(points, 3000, 5);
    ASSERT_EQ(curve.squared_error.size(), 3000u);
    for (std::size_t k : {1u, 2u, 10u, 500u, 3000u}) {
        const samplemap::Model prefix(curve.order.begin(), curve.order.begin() + k);
        const double scratch =
            samplemap::squared_error(points, samplemap::model_points(points, prefix));
        EXPECT_NEAR(curve.squared_error[k - 1], scratch, 1e-9 * scratch + 1e-12) << "k " << k;
    }
    for (std::size_t m = 1; m < curve.squared_error.size(); ++m)
        ASSERT_LE(curve.squared_error[m], curve.squared_error[m - 1] * (1 + 1e-12)) << m;
}

TEST(ModelSize, OptimalSizeMinimisesBicAndGrowsWithAlpha) {
    const std::string path = samplemap::test::carmen_log("intel");
    SAMPLEMAP_REQUIRE_FILE(path);
    const auto points = samplemap::project(samplemap::mrpt_adapter::read_log(path)).points;
    const auto curve = samplemap::farthest_point_error_curve(points, 20000);
    std::size_t previous = 0;
    for (double alpha : {50.0, 100.0, 200.0}) {  // the values of Fig. 2.7
        const std::size_t k = samplemap::bic_optimal_size(curve, alpha, points.size());
        for (std::size_t m = 1; m <= curve.squared_error.size(); m += 97)
            ASSERT_LE(samplemap::bic_e(curve.squared_error[k - 1], k, points.size(), alpha),
                      samplemap::bic_e(curve.squared_error[m - 1], m, points.size(), alpha));
        EXPECT_GT(k, previous) << "alpha " << alpha;  // Fig. 2.7: larger alpha, larger model
        previous = k;
    }
}

TEST(ModelSize, AutoSizeIsTheBicMinimumOverHalfTheSamples) {
    const std::string path = samplemap::test::carmen_log("aces");
    SAMPLEMAP_REQUIRE_FILE(path);
    const auto points = samplemap::project(samplemap::mrpt_adapter::read_log(path)).points;
    const std::size_t n = points.size();
    const std::size_t k = samplemap::auto_map_size(points, 7);
    // Every k on the curve of half the samples, alpha 200 (the largest of Fig. 2.7).
    const auto curve = samplemap::farthest_point_error_curve(points, n / 2, 7);
    std::size_t best = 0;
    double best_bic = 0;
    for (std::size_t m = 1; m <= curve.squared_error.size(); ++m) {
        const double bic = samplemap::bic_e(curve.squared_error[m - 1], m, n, 200.0);
        if (best == 0 || bic < best_bic) {
            best = m;
            best_bic = bic;
        }
    }
    EXPECT_EQ(k, best);
    EXPECT_GT(k, 1u);  // a minimum inside the curve, neither of its ends
    EXPECT_LT(k, n / 2);
    EXPECT_THROW(samplemap::auto_map_size({}, 0), std::invalid_argument);
}

TEST(ModelSize, OptimalSizeIsOnTheCurveEvenWhenEveryBicOverflows) {
    samplemap::ErrorCurve curve;
    curve.squared_error = {4e300, 3e300, 2e300};
    EXPECT_EQ(samplemap::bic_optimal_size(curve, 1e300, 10), 1u);  // every BIC_E is inf
    EXPECT_EQ(samplemap::bic_optimal_size(curve, 1e-300, 10), 1u);
    curve.squared_error = {3.0, 1.0, 0.5};
    EXPECT_EQ(samplemap::bic_optimal_size(curve, 100.0, 10), 3u);
    curve.squared_error.clear();
    EXPECT_THROW(samplemap::bic_optimal_size(curve, 1.0, 10), std::invalid_argument);
}

}  // namespace
