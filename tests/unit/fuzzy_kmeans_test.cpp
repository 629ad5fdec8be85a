// Fuzzy k-means (Alg. 4.2, Eq. 4.20-4.21): hand examples, exact EM on subsets of real logs,
// EM's monotone log-likelihood, independence of the thread count, and the three stopping rules
// (global, Alg. 4.2's as printed, per independent part) against plain versions of them.
#include "samplemap/optimisers/fuzzy_kmeans.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "samplemap/evaluation/likelihood.h"
#include "samplemap/geometry/projection.h"
#include "samplemap/io/carmen_reader.h"
#include "test_data.h"

namespace {

using samplemap::fuzzy_kmeans;
using samplemap::FuzzyKMeansOptions;
using samplemap::FuzzyKMeansResult;
using Points = std::vector<Eigen::Vector2d>;

/// Sets p[j] to p(x|ω_j) relative to the largest of them, exp(−(d_j² − d*²)·inv) with d* the
/// distance to the nearest mean, and returns η(x) relative to the same term (their sum).
double relative_densities(const Eigen::Vector2d& x, const Points& means, double inv,
                          std::vector<double>& p) {
    double nearest = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < means.size(); ++j) {
        p[j] = (x - means[j]).squaredNorm();
        nearest = std::min(nearest, p[j]);
    }
    double eta = 0.0;
    for (double& pj : p) {
        pj = std::exp(-(pj - nearest) * inv);
        eta += pj;
    }
    return eta;
}

/// Alg. 4.2 with all n·k terms and std::exp, for `iterations` mean updates. Each sample's η_i is
/// taken relative to its largest term, which cancels in P(ω_j|x_i) = p(x_i|ω_j)/η_i (Eq. 4.20)
/// and keeps η_i from underflowing; a mean whose posteriors all underflow keeps its place.
Points exact_em(const Points& data, Points means, double sigma, int iterations) {
    const double inv = 1.0 / (2 * sigma * sigma);
    std::vector<double> p(means.size());
    for (int iteration = 0; iteration < iterations; ++iteration) {
        std::vector<Eigen::Vector3d> sums(means.size(), Eigen::Vector3d::Zero());
        for (const Eigen::Vector2d& x : data) {
            const double eta = relative_densities(x, means, inv, p);
            for (std::size_t j = 0; j < means.size(); ++j)
                sums[j] += (p[j] / eta) * Eigen::Vector3d(1.0, x.x(), x.y());
        }
        for (std::size_t j = 0; j < means.size(); ++j)
            if (sums[j].x() > 0.0) means[j] = sums[j].tail<2>() / sums[j].x();
    }
    return means;
}

double max_distance(const Points& a, const Points& b) {
    double d = 0.0;
    for (std::size_t j = 0; j < a.size(); ++j)
        d = std::max(d, (a[j] - b[j]).norm());
    return d;
}

FuzzyKMeansOptions fixed_iterations(double sigma, int iterations) {
    FuzzyKMeansOptions options;
    options.sigma = sigma;
    options.epsilon = 0.0;  // never below: runs `iterations`
    options.iterations = iterations;
    return options;
}

/// Fuzzy k-means with the stopping rule per part, plainly: every E-step over all n·k terms with
/// std::exp (exact EM as exact_em), the credits of Alg. 4.2's truncation (the terms of at least
/// e^(−c²/2) times the nearest one), the parts the credits link (union-find over the running
/// means), a stopped part woken when a sample credits it together with a running mean or another
/// stopped part, and each running part stopped when none of its means moved by epsilon.
struct PerPartResult {
    Points means;
    int iterations = 0;
};

PerPartResult per_part_em(const Points& data, Points means, double sigma, double cutoff,
                          double epsilon, int max_iterations) {
    const std::size_t k = means.size();
    const double inv = 1.0 / (2 * sigma * sigma), min_weight = std::exp(-0.5 * cutoff * cutoff);
    constexpr std::size_t kRunning = std::numeric_limits<std::size_t>::max();
    std::vector<std::size_t> part(k, kRunning);  // kRunning or the lowest index of the stopped part
    std::vector<std::size_t> parent(k);
    const auto root = [&](std::size_t j) {
        while (parent[j] != j)
            j = parent[j];
        return j;
    };
    std::vector<double> p(k), shift(k, 0.0);
    PerPartResult r;
    while (r.iterations < max_iterations) {
        std::vector<Eigen::Vector3d> sums(k, Eigen::Vector3d::Zero());
        for (std::size_t j = 0; j < k; ++j)
            parent[j] = j;
        for (const Eigen::Vector2d& x : data) {
            const double eta = relative_densities(x, means, inv, p);
            std::vector<std::size_t> credited;
            for (std::size_t j = 0; j < k; ++j)
                if (p[j] >= min_weight) {
                    credited.push_back(j);
                    sums[j] += (p[j] / eta) * Eigen::Vector3d(1.0, x.x(), x.y());
                }
            std::vector<std::size_t> stopped;
            bool running = false;
            for (const std::size_t j : credited) {
                if (part[j] == kRunning)
                    running = true;
                else
                    stopped.push_back(part[j]);
            }
            std::sort(stopped.begin(), stopped.end());
            stopped.erase(std::unique(stopped.begin(), stopped.end()), stopped.end());
            if (!stopped.empty() && (running || stopped.size() > 1))
                for (std::size_t& q : part)
                    if (std::binary_search(stopped.begin(), stopped.end(), q)) q = kRunning;
            for (const std::size_t j : credited) {
                const std::size_t a = root(j), b = root(credited.front());
                parent[std::max(a, b)] = std::min(a, b);
            }
        }
        if (r.iterations > 0) {  // the parts of this E-step; the shifts of the last M-step
            std::vector<double> part_shift(k, 0.0);
            for (std::size_t j = 0; j < k; ++j)
                if (part[j] == kRunning)
                    part_shift[root(j)] = std::max(part_shift[root(j)], shift[j]);
            bool running = false;
            for (std::size_t j = 0; j < k; ++j)
                if (part[j] == kRunning) {
                    if (part_shift[root(j)] < epsilon)
                        part[j] = root(j);
                    else
                        running = true;
                }
            if (!running) break;
        }
        for (std::size_t j = 0; j < k; ++j) {
            shift[j] = 0.0;
            if (part[j] != kRunning || sums[j].x() == 0.0) continue;
            const Eigen::Vector2d updated = sums[j].tail<2>() / sums[j].x();
            shift[j] = (updated - means[j]).norm();
            means[j] = updated;
        }
        ++r.iterations;
    }
    r.means = std::move(means);
    return r;
}

/// Fuzzy k-means with the global rule or Alg. 4.2's, plainly: every E-step over all n·k terms
/// with std::exp (exact EM as exact_em), crediting the terms of at least e^(−c²/2) times the
/// nearest one (the truncation of fuzzy_kmeans()), then every mean's update; under Alg42 an
/// update shorter than epsilon is not taken (lines 17-18). Stops after the first iteration in
/// which no update was epsilon or longer.
PerPartResult plain_rule_em(const Points& data, Points means, double sigma, double cutoff,
                            double epsilon, samplemap::FuzzyRule rule, int max_iterations) {
    const std::size_t k = means.size();
    const double inv = 1.0 / (2 * sigma * sigma), min_weight = std::exp(-0.5 * cutoff * cutoff);
    std::vector<double> p(k);
    PerPartResult r;
    while (r.iterations < max_iterations) {
        std::vector<Eigen::Vector3d> sums(k, Eigen::Vector3d::Zero());
        for (const Eigen::Vector2d& x : data) {
            const double eta = relative_densities(x, means, inv, p);
            for (std::size_t j = 0; j < k; ++j)
                if (p[j] >= min_weight)
                    sums[j] += (p[j] / eta) * Eigen::Vector3d(1.0, x.x(), x.y());
        }
        int changes = 0;
        for (std::size_t j = 0; j < k; ++j) {
            if (sums[j].x() == 0.0) continue;
            const Eigen::Vector2d updated = sums[j].tail<2>() / sums[j].x();
            const bool change = (updated - means[j]).norm() >= epsilon;
            changes += change;
            if (change || rule == samplemap::FuzzyRule::Global) means[j] = updated;
        }
        ++r.iterations;
        if (changes == 0) break;
    }
    r.means = std::move(means);
    return r;
}

/// About 5,000 samples spread over a real log, and a model of every tenth of them.
std::pair<Points, Points> five_thousand_samples(const char* log) {
    const Points& all = samplemap::test::carmen_samples(log);
    Points data = samplemap::test::every_nth(all, all.size() / 5000);
    Points initial = samplemap::test::every_nth(data, 10, 3);
    return {std::move(data), std::move(initial)};
}

/// The samples of `points` within `radius` of `centre`.
Points within(const Points& points, const Eigen::Vector2d& centre, double radius) {
    Points out;
    for (const Eigen::Vector2d& p : points)
        if ((p - centre).norm() <= radius) out.push_back(p);
    return out;
}

/// `points` turned by `angle` about the origin and moved by `shift`.
Points moved(const Points& points, double angle, const Eigen::Vector2d& shift) {
    const Eigen::Rotation2Dd turn(angle);
    Points out;
    for (const Eigen::Vector2d& p : points)
        out.push_back(turn * p + shift);
    return out;
}

/// Alg. 4.2 with its global stopping rule (line 17) taken literally: the iterations of a run
/// that never stops (epsilon 0), up to the first in which no mean at all moved by epsilon.
FuzzyKMeansResult global_rule(const Points& data, const Points& initial,
                              FuzzyKMeansOptions options) {
    struct Stop {};
    const double epsilon = options.epsilon;
    int stop = 0;
    options.epsilon = 0.0;
    options.progress = [&](int iteration, double, double shift) {
        if (shift < epsilon) {
            stop = iteration;
            throw Stop{};
        }
    };
    try {
        fuzzy_kmeans(data, initial, options);
    } catch (const Stop&) {
    }
    EXPECT_GT(stop, 0) << "no stop within " << options.iterations << " iterations";
    options.progress = nullptr;
    options.iterations = stop;
    return fuzzy_kmeans(data, initial, options);
}

// One component per cluster, 11 m apart: every posterior is 1 (or exactly 0, beyond the
// cutoff), so the first M-step lands on the centroids and the second moves nothing. A mean
// that no sample reaches keeps its place.
TEST(FuzzyKMeans, OneMeanPerClusterGoesToItsCentroid) {
    Points data;
    for (const Eigen::Vector2d& centre : {Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(10.0, 5.0)})
        for (const Eigen::Vector2d& offset :
             {Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(0.02, 0.01), Eigen::Vector2d(-0.02, -0.01),
              Eigen::Vector2d(0.01, -0.03), Eigen::Vector2d(-0.01, 0.03)})
            data.push_back(centre + offset);
    const Eigen::Vector2d far(1000.0, -1000.0);
    const FuzzyKMeansResult r = fuzzy_kmeans(data, {{0.04, -0.02}, {9.97, 5.03}, far});
    ASSERT_EQ(r.means.size(), 3u);
    EXPECT_NEAR(r.means[0].x(), 0.0, 1e-15);
    EXPECT_NEAR(r.means[0].y(), 0.0, 1e-15);
    EXPECT_NEAR(r.means[1].x(), 10.0, 1e-14);
    EXPECT_NEAR(r.means[1].y(), 5.0, 1e-14);
    EXPECT_EQ(r.means[2], far);
    EXPECT_EQ(r.iterations, 2);
    EXPECT_TRUE(r.converged);
    ASSERT_EQ(r.log_likelihood.size(), 3u);
    EXPECT_GT(r.log_likelihood[1], r.log_likelihood[0]);
    EXPECT_EQ(r.log_likelihood[2], r.log_likelihood[1]);
}

// Two points ∓1 on a line and two means: by symmetry the means stay at ∓a, and Eq. 4.21 gives
// a = P·1 − (1 − P)·1 with P = 1/(1 + e^(−2a/σ²)) the posterior of the nearer mean (Eq. 4.20),
// that is a = tanh(a/σ²): for σ = 0.5, a = 0.99932...
TEST(FuzzyKMeans, TwoMeansReachTheFixedPointOfEq421) {
    const double sigma = 0.5;
    FuzzyKMeansOptions options;
    options.sigma = sigma;
    options.epsilon = 1e-13;
    const FuzzyKMeansResult r =
        fuzzy_kmeans({{-1.0, 0.0}, {1.0, 0.0}}, {{-0.5, 0.0}, {0.3, 0.0}}, options);
    EXPECT_TRUE(r.converged);
    const double a = r.means[1].x();
    EXPECT_NEAR(a, std::tanh(a / (sigma * sigma)), 1e-12);
    EXPECT_NEAR(a, 0.99933, 1e-5);
    EXPECT_NEAR(r.means[0].x(), -a, 1e-12);
    EXPECT_NEAR(r.means[0].y(), 0.0, 1e-15);
    EXPECT_NEAR(r.means[1].y(), 0.0, 1e-15);
}

TEST(FuzzyKMeans, EdgeCasesAndBadInput) {
    const Points model = {{0.0, 0.0}, {1.0, 0.0}};
    // No data: no weight anywhere, so nothing moves and the first iteration stops.
    const FuzzyKMeansResult empty = fuzzy_kmeans({}, model);
    EXPECT_EQ(empty.means, model);
    EXPECT_EQ(empty.iterations, 1);
    EXPECT_TRUE(empty.converged);
    EXPECT_EQ(empty.log_likelihood, std::vector<double>(2, 0.0));
    // No iterations: the initial means and their log-likelihood.
    FuzzyKMeansOptions none;
    none.iterations = 0;
    const FuzzyKMeansResult zero = fuzzy_kmeans({{0.1, 0.0}}, model, none);
    EXPECT_EQ(zero.means, model);
    EXPECT_EQ(zero.iterations, 0);
    EXPECT_FALSE(zero.converged);
    ASSERT_EQ(zero.log_likelihood.size(), 1u);
    EXPECT_EQ(zero.log_likelihood[0], samplemap::log_likelihood({{0.1, 0.0}}, model).value);

    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    const Points data = {{0.0, 0.0}};
    EXPECT_THROW(fuzzy_kmeans(data, {}), std::invalid_argument);
    EXPECT_THROW(fuzzy_kmeans({{nan, 0.0}}, model), std::invalid_argument);
    EXPECT_THROW(fuzzy_kmeans(data, {{0.0, inf}}), std::invalid_argument);
    const auto with = [](auto set) {
        FuzzyKMeansOptions o;
        set(o);
        return o;
    };
    for (const double bad : {0.0, -1.0, nan, inf})
        EXPECT_THROW(fuzzy_kmeans(data, model, with([&](auto& o) { o.sigma = bad; })),
                     std::invalid_argument);
    for (const double bad : {-1e-9, nan, inf}) {
        EXPECT_THROW(fuzzy_kmeans(data, model, with([&](auto& o) { o.epsilon = bad; })),
                     std::invalid_argument);
        EXPECT_THROW(fuzzy_kmeans(data, model, with([&](auto& o) { o.cutoff = bad; })),
                     std::invalid_argument);
    }
    EXPECT_THROW(fuzzy_kmeans(data, model, with([](auto& o) { o.iterations = -1; })),
                 std::invalid_argument);
    EXPECT_THROW(fuzzy_kmeans(data, model, with([](auto& o) { o.threads = -1; })),
                 std::invalid_argument);
}

struct ExactCase {
    const char* log;
    std::size_t data_size;
    std::size_t model_size;
    double sigma;
};

class FuzzyKMeansVsExactEM : public testing::TestWithParam<ExactCase> {};

// A subset of a real log, a model of every (n/k)-th of its samples, ten iterations: the means
// of the truncated EM and of the exact one agree to a micrometre, and the log-likelihood of
// the result is the exact one's.
TEST_P(FuzzyKMeansVsExactEM, AgreesToAMicrometre) {
    const ExactCase& p = GetParam();
    SAMPLEMAP_REQUIRE_FILE(samplemap::test::carmen_log(p.log));
    const Points& all = samplemap::test::carmen_samples(p.log);
    const Points data = samplemap::test::every_nth(all, all.size() / p.data_size);
    const Points initial = samplemap::test::every_nth(data, data.size() / p.model_size, 3);
    constexpr int kIterations = 10;
    const FuzzyKMeansResult fast =
        fuzzy_kmeans(data, initial, fixed_iterations(p.sigma, kIterations));
    ASSERT_EQ(fast.iterations, kIterations);
    const Points exact = exact_em(data, initial, p.sigma, kIterations);
    EXPECT_LE(max_distance(fast.means, exact), 1e-6);
    EXPECT_GT(max_distance(fast.means, initial), 1e-3);  // the means did move
    const double ll_exact = samplemap::log_likelihood_exact(data, fast.means, p.sigma);
    EXPECT_NEAR(fast.log_likelihood.back(), ll_exact, 1e-9 * std::abs(ll_exact));
}

INSTANTIATE_TEST_SUITE_P(Radish, FuzzyKMeansVsExactEM,
                         testing::Values(ExactCase{"intel", 10000, 100, 0.05},
                                         ExactCase{"intel", 10000, 1000, 0.05},
                                         ExactCase{"intel", 20000, 1000, 0.1},
                                         ExactCase{"seattle", 10000, 100, 0.1},
                                         ExactCase{"seattle", 10000, 1000, 0.05},
                                         ExactCase{"seattle", 20000, 1000, 0.1}),
                         [](const testing::TestParamInfo<ExactCase>& info) {
                             const ExactCase& p = info.param;
                             return std::string(p.log) + "_n" + std::to_string(p.data_size) + "_k" +
                                    std::to_string(p.model_size) + "_sigma" +
                                    std::to_string(static_cast<int>(p.sigma * 100)) + "cm";
                         });

// EM never lowers the likelihood (Dempster et al., 1977), up to the rounding of the sums and
// the terms the truncation omits (at most 1e-12 nats per sample, |LL|/n ≈ 4 nats here, so
// 1e-12·|LL| leaves room for both). The values reported are log_likelihood()'s for the same
// means.
TEST(FuzzyKMeans, LogLikelihoodNeverDecreases) {
    for (const char* log : {"intel", "seattle"}) {
        SCOPED_TRACE(log);
        SAMPLEMAP_REQUIRE_FILE(samplemap::test::carmen_log(log));
        const Points data = samplemap::test::every_nth(samplemap::test::carmen_samples(log), 4);
        const Points initial = samplemap::test::every_nth(data, 20, 7);
        int calls = 0;
        FuzzyKMeansOptions options;
        options.iterations = 60;
        options.progress = [&](int iteration, double, double) { EXPECT_EQ(iteration, ++calls); };
        const FuzzyKMeansResult r = fuzzy_kmeans(data, initial, options);
        ASSERT_EQ(r.log_likelihood.size(), static_cast<std::size_t>(r.iterations) + 1);
        EXPECT_EQ(calls, r.iterations);
        for (std::size_t t = 1; t < r.log_likelihood.size(); ++t)
            EXPECT_GE(r.log_likelihood[t],
                      r.log_likelihood[t - 1] - 1e-12 * std::abs(r.log_likelihood[t - 1]))
                << "iteration " << t;
        EXPECT_GT(r.log_likelihood.back(), r.log_likelihood.front() + 1.0);
        const samplemap::LogLikelihood before = samplemap::log_likelihood(data, initial);
        const samplemap::LogLikelihood after = samplemap::log_likelihood(data, r.means);
        EXPECT_EQ(r.cutoff, before.cutoff);
        EXPECT_NEAR(r.log_likelihood.front(), before.value, 1e-12 * std::abs(before.value));
        EXPECT_NEAR(r.log_likelihood.back(), after.value, 1e-12 * std::abs(after.value));
    }
}

// Chunks of a fixed size added in a fixed order: the same bits for any thread count.
TEST(FuzzyKMeans, SameResultForAnyThreadCount) {
    SAMPLEMAP_REQUIRE_FILE(samplemap::test::carmen_log("intel"));
    const Points& data = samplemap::test::carmen_samples("intel");
    const Points initial = samplemap::test::every_nth(data, 50);
    FuzzyKMeansOptions options = fixed_iterations(0.05, 4);
    options.threads = 1;
    const FuzzyKMeansResult one = fuzzy_kmeans(data, initial, options);
    for (const int threads : {2, 3}) {
        options.threads = threads;
        const FuzzyKMeansResult r = fuzzy_kmeans(data, initial, options);
        EXPECT_EQ(r.means, one.means) << threads << " threads";
        EXPECT_EQ(r.log_likelihood, one.log_likelihood) << threads << " threads";
    }
}

// The E-step visits the samples tile by tile (tiles of half a cutoff radius, at most 1025 a
// side): on clusters strewn over 410 km of one line (a box of no height, whose tiles are 400 m
// wide), in an order unlike the tiles', it still credits every sample once, as exact EM does.
TEST(FuzzyKMeans, TiledSamplesOfADegenerateExtentAgreeWithExactEM) {
    Points data, initial;
    for (int cluster = 0; cluster < 6; ++cluster) {
        const double at = (cluster % 2 == 0 ? 1.0 : -1.0) * 1e4 * cluster * cluster;
        for (int i = 0; i < 40; ++i)
            data.push_back({at + 0.004 * ((i * 7) % 40), 3.0});
        initial.push_back({at + 0.01, 3.0});
        initial.push_back({at + 0.12, 3.0});
    }
    constexpr int kIterations = 6;
    const FuzzyKMeansResult fast = fuzzy_kmeans(data, initial, fixed_iterations(0.05, kIterations));
    const Points exact = exact_em(data, initial, 0.05, kIterations);
    EXPECT_LE(max_distance(fast.means, exact), 1e-9);
    EXPECT_GT(max_distance(fast.means, initial), 1e-2);  // the means did move
    const double ll_exact = samplemap::log_likelihood_exact(data, fast.means, 0.05);
    EXPECT_NEAR(fast.log_likelihood.back(), ll_exact, 1e-9 * std::abs(ll_exact));
}

// Parts stop, are skipped and wake in the same iterations for any thread count.
TEST(FuzzyKMeans, SamePartsStopForAnyThreadCount) {
    SAMPLEMAP_REQUIRE_FILE(samplemap::test::carmen_log("seattle"));
    const Points data = samplemap::test::every_nth(samplemap::test::carmen_samples("seattle"), 4);
    const Points initial = samplemap::test::every_nth(data, 20, 1);
    FuzzyKMeansOptions options;
    options.rule = samplemap::FuzzyRule::PerPart;
    options.epsilon = 2e-3;
    options.threads = 1;
    const FuzzyKMeansResult one = fuzzy_kmeans(data, initial, options);
    ASSERT_TRUE(one.converged);
    ASSERT_LT(one.sample_evaluations, data.size() * (one.iterations + 1u));  // parts stopped
    for (const int threads : {2, 3}) {
        options.threads = threads;
        const FuzzyKMeansResult r = fuzzy_kmeans(data, initial, options);
        EXPECT_EQ(r.means, one.means) << threads << " threads";
        EXPECT_EQ(r.log_likelihood, one.log_likelihood) << threads << " threads";
        EXPECT_EQ(r.sample_evaluations, one.sample_evaluations) << threads << " threads";
    }
}

// Alg. 4.2, line 17: iterations go on while some mean moves by epsilon or more, and the
// iteration in which none does is the last. The shift reported is the largest move.
TEST(FuzzyKMeans, StopsWhenNoMeanMovesByEpsilon) {
    SAMPLEMAP_REQUIRE_FILE(samplemap::test::carmen_log("seattle"));
    const Points data = samplemap::test::every_nth(samplemap::test::carmen_samples("seattle"), 8);
    const Points initial = samplemap::test::every_nth(data, 10);
    for (const samplemap::FuzzyRule rule :
         {samplemap::FuzzyRule::Global, samplemap::FuzzyRule::PerPart}) {
        SCOPED_TRACE(static_cast<int>(rule));
        FuzzyKMeansOptions options;
        options.rule = rule;
        options.epsilon = 1e-3;
        std::vector<double> shifts;
        options.progress = [&](int, double, double shift) { shifts.push_back(shift); };
        const FuzzyKMeansResult r = fuzzy_kmeans(data, initial, options);
        ASSERT_TRUE(r.converged);
        ASSERT_GE(r.iterations, 3);
        ASSERT_EQ(shifts.size(), static_cast<std::size_t>(r.iterations));
        for (int t = 0; t + 1 < r.iterations; ++t)
            EXPECT_GE(shifts[t], options.epsilon) << "iteration " << t + 1;
        EXPECT_LT(shifts.back(), options.epsilon);

        // The same run cut one iteration short: its means are those before the last update (of the
        // parts that were still running then; the others had stopped in both runs).
        FuzzyKMeansOptions shorter = options;
        shorter.progress = nullptr;
        shorter.iterations = r.iterations - 1;
        const FuzzyKMeansResult before = fuzzy_kmeans(data, initial, shorter);
        EXPECT_FALSE(before.converged);
        EXPECT_DOUBLE_EQ(max_distance(r.means, before.means), shifts.back());
        EXPECT_EQ(std::vector<double>(r.log_likelihood.begin(), r.log_likelihood.end() - 1),
                  before.log_likelihood);
    }
}

// The fast path skips the samples of stopped parts while no running mean can reach them, keeps
// their terms for the log-likelihood, and wakes parts that meet again: on a real log of many
// parts, the same means and iterations as the plain per-part EM above (which evaluates all
// terms of every sample in every iteration), and the log-likelihood of the exact evaluation.
TEST(FuzzyKMeans, PerPartRuleAgreesWithThePlainOne) {
    for (const char* log : {"seattle", "intel"}) {
        SCOPED_TRACE(log);
        SAMPLEMAP_REQUIRE_FILE(samplemap::test::carmen_log(log));
        const auto [data, initial] = five_thousand_samples(log);
        FuzzyKMeansOptions options;
        options.rule = samplemap::FuzzyRule::PerPart;
        options.epsilon = 1e-3;
        const FuzzyKMeansResult fast = fuzzy_kmeans(data, initial, options);
        ASSERT_TRUE(fast.converged);
        EXPECT_LT(fast.sample_evaluations, data.size() * (fast.iterations + 1u));  // parts stopped
        const PerPartResult plain = per_part_em(data, initial, options.sigma, fast.cutoff,
                                                options.epsilon, options.iterations);
        EXPECT_EQ(fast.iterations, plain.iterations);
        EXPECT_LE(max_distance(fast.means, plain.means), 1e-6);
        const double exact = samplemap::log_likelihood_exact(data, fast.means, options.sigma);
        EXPECT_NEAR(fast.log_likelihood.back(), exact, 1e-9 * std::abs(exact));
    }
}

// The global rule and Alg. 4.2's on real logs of many parts: the same iterations and means as
// the plain versions above, and the log-likelihood of the exact evaluation. Under Alg42 some
// means keep their place in the last iterations, so the two rules end apart.
TEST(FuzzyKMeans, GlobalAndAlg42RulesAgreeWithThePlainOnes) {
    for (const char* log : {"seattle", "intel"}) {
        SCOPED_TRACE(log);
        SAMPLEMAP_REQUIRE_FILE(samplemap::test::carmen_log(log));
        const auto [data, initial] = five_thousand_samples(log);
        std::map<samplemap::FuzzyRule, Points> ends;
        for (const samplemap::FuzzyRule rule :
             {samplemap::FuzzyRule::Global, samplemap::FuzzyRule::Alg42}) {
            SCOPED_TRACE(static_cast<int>(rule));
            FuzzyKMeansOptions options;
            options.rule = rule;
            options.epsilon = 1e-3;
            const FuzzyKMeansResult fast = fuzzy_kmeans(data, initial, options);
            ASSERT_TRUE(fast.converged);
            const PerPartResult plain = plain_rule_em(data, initial, options.sigma, fast.cutoff,
                                                      options.epsilon, rule, options.iterations);
            EXPECT_EQ(fast.iterations, plain.iterations);
            EXPECT_GE(fast.iterations, 3);
            EXPECT_LE(max_distance(fast.means, plain.means), 1e-6);
            const double exact = samplemap::log_likelihood_exact(data, fast.means, options.sigma);
            EXPECT_NEAR(fast.log_likelihood.back(), exact, 1e-9 * std::abs(exact));
            ends[rule] = fast.means;
        }
        EXPECT_GT(
            max_distance(ends[samplemap::FuzzyRule::Global], ends[samplemap::FuzzyRule::Alg42]),
            1e-4);
    }
}

// An accelerated run's last log-likelihood is the exact one of its means, and where it stopped
// a plain step moves no mean by epsilon either.
void expect_exact_and_stopped(const Points& data, const FuzzyKMeansResult& fast,
                              const FuzzyKMeansOptions& options) {
    const double exact = samplemap::log_likelihood_exact(data, fast.means, options.sigma);
    EXPECT_NEAR(fast.log_likelihood.back(), exact, 1e-9 * std::abs(exact));
    FuzzyKMeansOptions one = fixed_iterations(options.sigma, 1);
    one.cutoff = fast.cutoff;
    EXPECT_LT(max_distance(fuzzy_kmeans(data, fast.means, one).means, fast.means), options.epsilon);
}

// The run gives the same means and log-likelihoods on one thread as on three.
void expect_same_for_one_and_three_threads(const Points& data, const Points& initial,
                                           FuzzyKMeansOptions options) {
    options.threads = 1;
    const FuzzyKMeansResult one_thread = fuzzy_kmeans(data, initial, options);
    options.threads = 3;
    const FuzzyKMeansResult three_threads = fuzzy_kmeans(data, initial, options);
    EXPECT_EQ(one_thread.means, three_threads.means);
    EXPECT_EQ(one_thread.log_likelihood, three_threads.log_likelihood);
}

// SQUAREM under the global rule: its log-likelihood never drops (the safeguard), it stops on a
// plain step whose largest move is below epsilon (a further plain step moves less than epsilon
// too), run to a tight epsilon it ends at a fixed point of plain EM in fewer iterations, and its
// result does not depend on the thread count.
TEST(FuzzyKMeans, AcceleratedGlobalRuleKeepsTheStopAndEndsAtAFixedPoint) {
    for (const char* log : {"seattle", "intel"}) {
        SCOPED_TRACE(log);
        SAMPLEMAP_REQUIRE_FILE(samplemap::test::carmen_log(log));
        const auto [data, initial] = five_thousand_samples(log);
        FuzzyKMeansOptions options;
        options.epsilon = 1e-3;
        options.acceleration = samplemap::FuzzyAcceleration::Squarem;
        std::vector<double> shifts;
        options.progress = [&](int, double, double shift) { shifts.push_back(shift); };
        const FuzzyKMeansResult fast = fuzzy_kmeans(data, initial, options);
        ASSERT_TRUE(fast.converged);
        ASSERT_EQ(fast.log_likelihood.size(), fast.iterations + 1u);
        ASSERT_EQ(shifts.size(), static_cast<std::size_t>(fast.iterations));
        EXPECT_LT(shifts.back(), options.epsilon);
        for (std::size_t t = 1; t < fast.log_likelihood.size(); ++t)
            EXPECT_GE(fast.log_likelihood[t],
                      fast.log_likelihood[t - 1] - 1e-12 * std::abs(fast.log_likelihood[t - 1]))
                << "iteration " << t;
        expect_exact_and_stopped(data, fast, options);

        FuzzyKMeansOptions tight;
        tight.epsilon = 1e-8;
        tight.iterations = 100000;
        const FuzzyKMeansResult plain_end = fuzzy_kmeans(data, initial, tight);
        tight.acceleration = samplemap::FuzzyAcceleration::Squarem;
        const FuzzyKMeansResult fast_end = fuzzy_kmeans(data, initial, tight);
        ASSERT_TRUE(plain_end.converged);
        ASSERT_TRUE(fast_end.converged);
        EXPECT_LT(fast_end.iterations, plain_end.iterations);
        // A fixed point of plain EM, though not always plain iteration's: an extrapolation can
        // cross into another basin (on both logs here some mean ends decimetres apart).
        FuzzyKMeansOptions one_more = fixed_iterations(options.sigma, 1);
        one_more.cutoff = fast_end.cutoff;
        EXPECT_LT(max_distance(fuzzy_kmeans(data, fast_end.means, one_more).means, fast_end.means),
                  tight.epsilon);

        expect_same_for_one_and_three_threads(data, initial, tight);
    }
}

// An accelerated run under the global rule, against plain iteration of the same rule (the
// reference), on 5,000-sample pieces of seattle and intel at epsilon 1 cm and 1 mm: it stops on
// an EM step that moves no mean by epsilon (a further plain step moves less than epsilon too),
// takes that step, reaches at least plain iteration's log-likelihood, and its result does not
// depend on the thread count. If `monotone`, the recorded log-likelihoods never fall. (How many
// E-steps it saves is measured in bench/fuzzy_building_bench.cpp.)
void expect_rule_kept_and_plain_likelihood_reached(samplemap::FuzzyAcceleration acceleration,
                                                   bool monotone) {
    for (const char* log : {"seattle", "intel"}) {
        SCOPED_TRACE(log);
        SAMPLEMAP_REQUIRE_FILE(samplemap::test::carmen_log(log));
        const auto [data, initial] = five_thousand_samples(log);
        for (const double epsilon : {1e-2, 1e-3}) {
            SCOPED_TRACE(epsilon);
            FuzzyKMeansOptions options;
            options.epsilon = epsilon;
            options.iterations = 100000;
            const FuzzyKMeansResult plain = fuzzy_kmeans(data, initial, options);
            options.acceleration = acceleration;
            std::vector<double> shifts;
            options.progress = [&](int, double, double shift) { shifts.push_back(shift); };
            const FuzzyKMeansResult fast = fuzzy_kmeans(data, initial, options);
            ASSERT_TRUE(plain.converged);
            ASSERT_TRUE(fast.converged);
            ASSERT_EQ(fast.log_likelihood.size(), fast.iterations + 1u);
            ASSERT_EQ(shifts.size(), static_cast<std::size_t>(fast.iterations));
            EXPECT_LT(shifts.back(), options.epsilon);
            EXPECT_GE(fast.log_likelihood.back(), plain.log_likelihood.back());
            if (monotone) {
                for (std::size_t t = 1; t < fast.log_likelihood.size(); ++t)
                    EXPECT_GE(fast.log_likelihood[t], fast.log_likelihood[t - 1])
                        << "iteration " << t;
            }
            expect_exact_and_stopped(data, fast, options);

            options.progress = nullptr;
            expect_same_for_one_and_three_threads(data, initial, options);
        }
    }
}

// L-BFGS's line search may try points below the last accepted one, each an iteration.
TEST(FuzzyKMeans, QuasiNewtonGlobalRuleKeepsTheStopAndReachesPlainLikelihood) {
    expect_rule_kept_and_plain_likelihood_reached(samplemap::FuzzyAcceleration::QuasiNewton, false);
}

// SQUAREM with a step length per tile of means: a rejected extrapolation records the point the
// run stays at, so the recorded log-likelihoods never fall.
TEST(FuzzyKMeans, LocalSquaremGlobalRuleKeepsTheStopAndReachesPlainLikelihood) {
    expect_rule_kept_and_plain_likelihood_reached(samplemap::FuzzyAcceleration::LocalSquarem, true);
}

/// Pieces of real logs, each a single part (every mean shares samples with the others,
/// transitively): the samples within 2.5 m of a sample in the middle of the log.
struct Piece {
    Points data;
    Points initial;
};

Piece piece(const char* log) {
    const Points& all = samplemap::test::carmen_samples(log);
    Piece p;
    p.data = within(all, all[all.size() / 2], 2.5);
    p.data = samplemap::test::every_nth(p.data, std::max<std::size_t>(p.data.size() / 1500, 1));
    p.initial = samplemap::test::every_nth(p.data, 12, 5);
    return p;
}

/// σ wide enough that every mean of a piece shares samples with its neighbours; the rule per
/// part.
FuzzyKMeansOptions piece_options() {
    FuzzyKMeansOptions options;
    options.rule = samplemap::FuzzyRule::PerPart;
    options.sigma = 0.2;
    options.epsilon = 5e-3;
    return options;
}

// Where all the means form one part, the rule per part is Alg. 4.2's global rule, bit for bit:
// no sample is skipped before the last iteration.
TEST(FuzzyKMeans, OnOnePartTheRuleIsTheGlobalOne) {
    for (const char* log : {"intel", "seattle"}) {
        SCOPED_TRACE(log);
        SAMPLEMAP_REQUIRE_FILE(samplemap::test::carmen_log(log));
        const Piece p = piece(log);
        FuzzyKMeansOptions options = piece_options();
        const FuzzyKMeansResult r = fuzzy_kmeans(p.data, p.initial, options);
        ASSERT_TRUE(r.converged);
        EXPECT_GE(r.iterations, 5);
        EXPECT_EQ(r.sample_evaluations, p.data.size() * (r.iterations + 1u));
        const FuzzyKMeansResult global = global_rule(p.data, p.initial, options);
        EXPECT_EQ(r.iterations, global.iterations);
        EXPECT_EQ(r.means, global.means);
        EXPECT_EQ(r.log_likelihood, global.log_likelihood);
    }
}

// Parts that share no sample are independent EMs: in one run, each stops when the global rule
// would stop it alone, and from then on its samples are not evaluated. Three pieces far apart
// (one turned), each alone under the global rule with the same cutoff, against their union.
TEST(FuzzyKMeans, EachPartStopsAsItWouldAlone) {
    SAMPLEMAP_REQUIRE_FILE(samplemap::test::carmen_log("intel"));
    SAMPLEMAP_REQUIRE_FILE(samplemap::test::carmen_log("seattle"));
    Piece intel = piece("intel"), seattle = piece("seattle");
    Piece turned;
    turned.data = moved(intel.data, 0.3, {0.0, 500.0});
    turned.initial = moved(intel.initial, 0.3, {0.0, 500.0});
    seattle.data = moved(seattle.data, 0.0, {500.0, 0.0});
    seattle.initial = moved(seattle.initial, 0.0, {500.0, 0.0});
    Points data, initial;
    for (const Piece* p : std::initializer_list<const Piece*>{&intel, &seattle, &turned}) {
        data.insert(data.end(), p->data.begin(), p->data.end());
        initial.insert(initial.end(), p->initial.begin(), p->initial.end());
    }
    FuzzyKMeansOptions options = piece_options();
    const FuzzyKMeansResult together = fuzzy_kmeans(data, initial, options);
    ASSERT_TRUE(together.converged);

    options.cutoff = together.cutoff;
    std::size_t first = 0, evaluations = 0;
    int iterations = 0;
    for (const Piece* p : std::initializer_list<const Piece*>{&intel, &seattle, &turned}) {
        const FuzzyKMeansResult alone = global_rule(p->data, p->initial, options);
        const Points part(
            together.means.begin() + static_cast<std::ptrdiff_t>(first),
            together.means.begin() + static_cast<std::ptrdiff_t>(first + p->initial.size()));
        EXPECT_LE(max_distance(part, alone.means), 1e-9) << "piece from mean " << first;
        EXPECT_GT(max_distance(part, p->initial), 1e-3);  // the means did move
        first += p->initial.size();
        evaluations += p->data.size() * (alone.iterations + 1u);
        iterations = std::max(iterations, alone.iterations);
    }
    EXPECT_EQ(together.iterations, iterations);
    EXPECT_EQ(together.sample_evaluations, evaluations);
    EXPECT_LT(together.sample_evaluations, data.size() * (together.iterations + 1u));
}

}  // namespace
