// The log-likelihood (Eq. 2.7 with the 2-D normaliser): hand-computed cases, the closed form
// for one component, finiteness far from the model, and the fast evaluation against the exact
// one on subsets of real logs.
#include "samplemap/evaluation/likelihood.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numeric>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "samplemap/geometry/projection.h"
#include "samplemap/io/carmen_reader.h"
#include "test_data.h"

namespace {

using samplemap::LikelihoodOptions;
using samplemap::log_likelihood;
using samplemap::log_likelihood_exact;
using samplemap::LogLikelihood;
using Points = std::vector<Eigen::Vector2d>;

constexpr double kPi = 3.14159265358979323846;

/// Σ_i −|x_i − μ|²/(2σ²) − ln(2πσ²): Eq. 2.7 with the 2-D normaliser for k = 1.
double one_component(const Points& data, const Eigen::Vector2d& mu, double sigma) {
    double ll = 0.0;
    for (const Eigen::Vector2d& x : data)
        ll += -(x - mu).squaredNorm() / (2 * sigma * sigma) - std::log(2 * kPi * sigma * sigma);
    return ll;
}

/// `count` distinct elements of `points`, a seeded random choice.
Points random_subset(const Points& points, std::size_t count, unsigned seed) {
    std::vector<std::size_t> order(points.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::shuffle(order.begin(), order.end(), std::mt19937(seed));
    Points subset;
    for (std::size_t i = 0; i < count; ++i)
        subset.push_back(points[order[i]]);
    return subset;
}

TEST(Likelihood, OneComponentByHand) {
    // σ = 0.1: a sample on the mean has ln(1/(2π·0.01)); one 0.1 m away loses 1/2 nat.
    const Points data = {{0.0, 0.0}, {0.1, 0.0}};
    const double expected = -2 * std::log(2 * kPi * 0.01) - 0.5;
    EXPECT_NEAR(log_likelihood_exact(data, {{0.0, 0.0}}, 0.1), expected, 1e-12);
    EXPECT_NEAR(log_likelihood(data, {{0.0, 0.0}}, {0.1}).value, expected, 1e-12);
}

TEST(Likelihood, TwoComponentsByHand) {
    const Points model = {{0.0, 0.0}, {1.0, 0.0}};
    // Midway, σ = 0.5: both terms are e^(−0.25/0.5); ln[(1/(2π·0.25))·(1/2)·2e^(−1/2)].
    const double midway = -0.5 - std::log(2 * kPi * 0.25);
    EXPECT_NEAR(log_likelihood_exact({{0.5, 0.0}}, model, 0.5), midway, 1e-12);
    EXPECT_NEAR(log_likelihood({{0.5, 0.0}}, model, {0.5}).value, midway, 1e-12);
    // On one mean, σ = 1: ln[(1/(2π))·(1/2)·(1 + e^(−1/2))].
    const double on_mean = std::log((1 + std::exp(-0.5)) / (4 * kPi));
    EXPECT_NEAR(log_likelihood_exact({{0.0, 0.0}}, model, 1.0), on_mean, 1e-12);
    EXPECT_NEAR(log_likelihood({{0.0, 0.0}}, model, {1.0}).value, on_mean, 1e-12);
}

// Eq. 2.7 as printed, with the 1-D normaliser 1/(k√(2π)σ), differs by n·ln(√(2π)σ).
TEST(Likelihood, DiffersFromThePrintedEquationByAConstant) {
    const Points data = {{0.0, 0.0}, {0.3, 0.1}, {2.0, -1.0}};
    const Points model = {{0.0, 0.0}, {1.0, 0.0}};
    const double sigma = 0.4;
    double printed = 0.0;  // Eq. 2.7 term by term
    for (const Eigen::Vector2d& x : data) {
        double sum = 0.0;
        for (const Eigen::Vector2d& mu : model)
            sum += std::exp(-(x - mu).squaredNorm() / (2 * sigma * sigma));
        printed += std::log(sum / (2 * std::sqrt(2 * kPi) * sigma));
    }
    EXPECT_NEAR(log_likelihood_exact(data, model, sigma),
                printed - 3 * std::log(std::sqrt(2 * kPi) * sigma), 1e-12);
}

// A model 1 km from the data, or data 1e6 m from the model: the terms underflow e^(...) by
// far, yet the log-likelihood is finite and equals the closed form.
TEST(Likelihood, FiniteFarFromTheModel) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-5.0, 5.0);
    Points data;
    for (int i = 0; i < 100; ++i)
        data.emplace_back(u(rng), u(rng));
    data.emplace_back(1e6, 0.0);
    data.emplace_back(-1e6, 1e6);
    const Eigen::Vector2d mu(1000.0, 0.0);
    for (const double sigma : {0.05, 1.0}) {
        const double expected = one_component(data, mu, sigma);
        const double exact = log_likelihood_exact(data, {mu}, sigma);
        const LogLikelihood fast = log_likelihood(data, {mu}, {sigma});
        ASSERT_TRUE(std::isfinite(exact));
        ASSERT_TRUE(std::isfinite(fast.value));
        EXPECT_NEAR(exact, expected, 1e-12 * std::abs(expected));
        EXPECT_NEAR(fast.value, expected, 1e-12 * std::abs(expected));
    }
    // Several components 1 km away: the nearest anchors the sum, the rest add to it.
    Points model;
    for (int i = 0; i < 50; ++i)
        model.emplace_back(1000.0 + u(rng), u(rng));
    const double exact = log_likelihood_exact(data, model, 0.05);
    const double fast = log_likelihood(data, model, {0.05}).value;
    ASSERT_TRUE(std::isfinite(exact));
    EXPECT_NEAR(fast, exact, 1e-12 * std::abs(exact));
}

TEST(Likelihood, AutomaticCutoffMeetsItsTolerance) {
    std::mt19937 rng(12);
    std::uniform_real_distribution<double> u(0.0, 40.0);
    Points model(6970);
    for (Eigen::Vector2d& p : model)
        p = {u(rng), u(rng)};
    const Points data = {{1.0, 1.0}, {2.0, 2.0}};
    const LogLikelihood ll = log_likelihood(data, model, {0.05});
    EXPECT_NEAR(ll.cutoff, 8.54, 0.01);
    EXPECT_LE(ll.error_bound, 2 * 1e-12 * (1 + 1e-9));
    // The smallest such c: a little less breaks the tolerance.
    const double k = 6970, c = ll.cutoff - 1e-3;
    EXPECT_GT(std::log1p(k * std::exp(-c * c / 2)), 1e-12);
    EXPECT_EQ(log_likelihood(data, model, {0.05, 3.0}).cutoff, 3.0);
}

TEST(Likelihood, EdgeCasesAndBadInput) {
    const Points model = {{0.0, 0.0}};
    EXPECT_EQ(log_likelihood_exact({}, model, 0.1), 0.0);
    EXPECT_EQ(log_likelihood({}, model, {0.1}).value, 0.0);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (const double sigma : {0.0, -0.1, nan, std::numeric_limits<double>::infinity()}) {
        EXPECT_THROW(log_likelihood_exact({{0.0, 0.0}}, model, sigma), std::invalid_argument);
        EXPECT_THROW(log_likelihood({{0.0, 0.0}}, model, {sigma}), std::invalid_argument);
    }
    EXPECT_THROW(log_likelihood_exact({{0.0, 0.0}}, {}, 0.1), std::invalid_argument);
    EXPECT_THROW(log_likelihood({{0.0, 0.0}}, {}, {0.1}), std::invalid_argument);
    EXPECT_THROW(log_likelihood({{0.0, 0.0}}, model, {0.1, -1.0}), std::invalid_argument);
    EXPECT_THROW(log_likelihood({{nan, 0.0}}, model, {0.1}), std::invalid_argument);
    EXPECT_THROW(log_likelihood_exact({{0.0, 0.0}}, {{nan, 0.0}}, 0.1), std::invalid_argument);
}

struct RealCase {
    const char* log;
    std::size_t model_size;
    double sigma;
};

class FastVsExact : public testing::TestWithParam<RealCase> {};

// Random subsets of a real log: 20,000 data samples, a model of other random samples.
TEST_P(FastVsExact, AgreeWithinTheBound) {
    const RealCase& p = GetParam();
    SAMPLEMAP_REQUIRE_FILE(samplemap::test::carmen_log(p.log));
    const Points& all = samplemap::test::carmen_samples(p.log);
    for (const unsigned seed : {1u, 2u}) {
        SCOPED_TRACE(testing::Message() << "seed " << seed);
        const Points data = random_subset(all, 20000, seed);
        const Points model = random_subset(all, p.model_size, 100 + seed);
        const double exact = log_likelihood_exact(data, model, p.sigma);
        const LogLikelihood fast = log_likelihood(data, model, {p.sigma});
        ASSERT_TRUE(std::isfinite(exact));
        EXPECT_LE(std::abs(fast.value - exact), 1e-9 * std::abs(exact));
        EXPECT_LE(std::abs(fast.value - exact), fast.error_bound);
        // A small c drops terms of real weight; the fast value can only be lower, by at most
        // the (now loose) bound.
        const LogLikelihood rough = log_likelihood(data, model, {p.sigma, 2.5});
        EXPECT_LE(rough.value, exact + 1e-9 * std::abs(exact));
        EXPECT_LE(exact - rough.value, rough.error_bound);
    }
}

INSTANTIATE_TEST_SUITE_P(
    Radish, FastVsExact,
    testing::Values(RealCase{"intel", 200, 0.05}, RealCase{"intel", 2000, 0.05},
                    RealCase{"intel", 200, 0.2}, RealCase{"intel", 2000, 0.2},
                    RealCase{"seattle", 200, 0.05}, RealCase{"seattle", 2000, 0.05},
                    RealCase{"seattle", 200, 0.2}, RealCase{"seattle", 2000, 0.2}),
    [](const testing::TestParamInfo<RealCase>& info) {
        return std::string(info.param.log) + "_k" + std::to_string(info.param.model_size) +
               "_sigma" + std::to_string(static_cast<int>(info.param.sigma * 100)) + "cm";
    });

}  // namespace

namespace {

TEST(LogLikelihood, SameValueForAnyThreadCount) {
    std::mt19937 rng(21);
    const Points data = samplemap::test::uniform_points(rng, 20000, 0.0, 10.0);
    const Points model = samplemap::test::every_nth(data, 40);
    samplemap::LikelihoodOptions options;
    options.sigma = 0.1;
    const double one = samplemap::log_likelihood(data, model, options).value;
    for (int threads : {2, 3, 0}) {
        options.threads = threads;
        EXPECT_EQ(samplemap::log_likelihood(data, model, options).value, one) << threads;
    }
}

}  // namespace
