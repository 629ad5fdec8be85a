// Sum of squared error (Eq. 2.8) against brute force, and BIC_E (Sec. 2.2).
#include "samplemap/evaluation/squared_error.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

#include "test_data.h"

namespace {

using samplemap::test::uniform_points;

using samplemap::bic_e;
using samplemap::squared_error;
using Points = std::vector<Eigen::Vector2d>;

double brute_squared_error(const Points& data, const Points& model) {
    double total = 0.0;
    for (const Eigen::Vector2d& x : data) {
        double best = std::numeric_limits<double>::infinity();
        for (const Eigen::Vector2d& m : model)
            best = std::min(best, (x - m).squaredNorm());
        total += best;
    }
    return total;
}

TEST(SquaredError, MatchesBruteForce) {
    for (const unsigned seed : {1u, 2u, 3u}) {
        std::mt19937 rng(seed);
        const Points data = uniform_points(rng, 3000, -5.0, 25.0);  // partly outside the model
        for (const std::size_t k : {1u, 10u, 300u}) {
            const Points model = uniform_points(rng, k, 0.0, 20.0);
            const double expected = brute_squared_error(data, model);
            EXPECT_NEAR(squared_error(data, model), expected, 1e-12 * expected)
                << "seed " << seed << " k " << k;
        }
    }
}

// Models without area: all on one line, or all the same point; plus a far outlier.
TEST(SquaredError, DegenerateModels) {
    std::mt19937 rng(4);
    const Points data = uniform_points(rng, 500, 0.0, 10.0);
    Points line, same(20, Eigen::Vector2d(3.0, 3.0));
    for (int i = 0; i < 50; ++i)
        line.emplace_back(0.2 * i, 5.0);
    Points outlier = uniform_points(rng, 100, 0.0, 10.0);
    outlier.emplace_back(1e6, -1e6);
    for (const Points& model : {line, same, outlier}) {
        const double expected = brute_squared_error(data, model);
        EXPECT_NEAR(squared_error(data, model), expected, 1e-12 * expected);
    }
}

TEST(SquaredError, ZeroWhenTheModelHoldsTheData) {
    std::mt19937 rng(5);
    const Points data = uniform_points(rng, 200, 0.0, 1.0);
    EXPECT_EQ(squared_error(data, data), 0.0);
    EXPECT_EQ(squared_error({}, data), 0.0);
    EXPECT_THROW(squared_error(data, {}), std::invalid_argument);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    EXPECT_THROW(squared_error({{nan, 0.0}}, data), std::invalid_argument);
    EXPECT_THROW(squared_error(data, {{0.0, nan}}), std::invalid_argument);
}

TEST(SquaredError, BicIsWeightedErrorPlusSizePenalty) {
    EXPECT_DOUBLE_EQ(bic_e(2.0, 10, 100, 50.0), 50.0 * 2.0 + 10 * std::log(100.0));
    EXPECT_DOUBLE_EQ(bic_e(0.0, 0, 1, 100.0), 0.0);
    // For a fixed error, one more point costs ln n.
    EXPECT_NEAR(bic_e(1.5, 11, 10687, 200.0) - bic_e(1.5, 10, 10687, 200.0), std::log(10687.0),
                1e-9);
    EXPECT_THROW(bic_e(1.0, 1, 0, 1.0), std::invalid_argument);
}

}  // namespace
