// k-means (Alg. 4.1) against the plain Lloyd loop, and snapping back to distinct samples.
#include <gtest/gtest.h>

#include <random>
#include <set>

#include "optimisers/snapping.h"
#include "samplemap/evaluation/likelihood.h"
#include "samplemap/evaluation/squared_error.h"
#include "samplemap/geometry/projection.h"
#include "samplemap/mrpt/log_reader.h"
#include "samplemap/optimisers/kmeans.h"
#include "test_data.h"

namespace {

using Points = std::vector<Eigen::Vector2d>;

struct Lloyd {
    Points means;
    std::vector<std::uint32_t> assignment;
    int iterations = 0;
};

// Alg. 4.1 as written: every sample against every mean, the lowest index on ties; the same
// iteration count as samplemap::kmeans (mean updates until no assignment changes).
Lloyd brute_force_lloyd(const Points& data, Points means, int max_iterations = 100000) {
    Lloyd r;
    r.assignment.assign(data.size(), 0);
    const auto assign = [&] {
        std::size_t changed = 0;
        for (std::size_t i = 0; i < data.size(); ++i) {
            std::uint32_t best = 0;
            double best_d2 = std::numeric_limits<double>::infinity();
            for (std::size_t j = 0; j < means.size(); ++j) {
                const double dx = means[j].x() - data[i].x(), dy = means[j].y() - data[i].y();
                const double d2 = dx * dx + dy * dy;
                if (d2 < best_d2) {
                    best_d2 = d2;
                    best = static_cast<std::uint32_t>(j);
                }
            }
            changed += best != r.assignment[i];
            r.assignment[i] = best;
        }
        return changed;
    };
    assign();
    while (r.iterations < max_iterations) {
        Points sums(means.size(), Eigen::Vector2d::Zero());
        std::vector<std::size_t> counts(means.size(), 0);
        for (std::size_t i = 0; i < data.size(); ++i) {
            sums[r.assignment[i]] += data[i];
            ++counts[r.assignment[i]];
        }
        bool moved = false;
        for (std::size_t j = 0; j < means.size(); ++j) {
            if (counts[j] == 0) continue;
            const Eigen::Vector2d m = sums[j] / static_cast<double>(counts[j]);
            moved |= m != means[j];
            means[j] = m;
        }
        ++r.iterations;
        if (!moved || assign() == 0) break;
    }
    r.means = means;
    return r;
}

TEST(KMeans, HandExample) {
    // Two clusters around (0, 0) and (10, 0); the means start inside the left one.
    const Points data = {{-1, 0}, {1, 0}, {0, 1}, {9, 0}, {11, 0}, {10, 1}};
    const auto r = samplemap::kmeans(data, {{0, 0}, {1, 0}});
    EXPECT_EQ(r.assignment, (std::vector<std::uint32_t>{0, 0, 0, 1, 1, 1}));
    EXPECT_NEAR(r.means[0].y(), 1.0 / 3, 1e-12);
    EXPECT_NEAR(r.means[1].x(), 10.0, 1e-12);
}

TEST(KMeans, EmptyClusterKeepsItsMean) {
    const Points data = {{0, 0}, {1, 0}};
    const auto r = samplemap::kmeans(data, {{0.5, 0}, {100, 100}});
    EXPECT_EQ(r.means[1], Eigen::Vector2d(100, 100));
    EXPECT_EQ(r.means[0], Eigen::Vector2d(0.5, 0));
}

TEST(KMeans, MatchesBruteForceOnRandomClusters) {
    std::mt19937 rng(8);
    std::normal_distribution<double> g(0.0, 0.3);
    std::uniform_real_distribution<double> u(0.0, 20.0);
    Points data;
    for (int c = 0; c < 40; ++c) {
        const Eigen::Vector2d centre(u(rng), u(rng));
        for (int i = 0; i < 50; ++i)
            data.push_back(centre + Eigen::Vector2d(g(rng), g(rng)));
    }
    const Points initial = samplemap::test::every_nth(data, 37);
    const auto fast = samplemap::kmeans(data, initial);
    const auto slow = brute_force_lloyd(data, initial);
    EXPECT_EQ(fast.iterations, slow.iterations);
    EXPECT_EQ(fast.assignment, slow.assignment);
    EXPECT_EQ(fast.means, slow.means);
}

class KMeansRealData : public ::testing::TestWithParam<const char*> {};

TEST_P(KMeansRealData, MatchesBruteForceLloyd) {
    const std::string path = samplemap::test::carmen_log(GetParam());
    SAMPLEMAP_REQUIRE_FILE(path);
    const Points data = samplemap::test::every_nth(samplemap::test::carmen_samples(GetParam()), 8);
    for (std::size_t step : {25u, 60u}) {
        const Points initial = samplemap::test::every_nth(data, step, 3);
        const auto fast = samplemap::kmeans(data, initial);
        const auto slow = brute_force_lloyd(data, initial);
        EXPECT_EQ(fast.iterations, slow.iterations) << "k " << initial.size();
        EXPECT_EQ(fast.assignment, slow.assignment);
        EXPECT_EQ(fast.means, slow.means);
        samplemap::KMeansOptions one_thread;
        one_thread.threads = 1;
        EXPECT_EQ(samplemap::kmeans(data, initial, one_thread).means, fast.means);
    }
}

// SSE never rises (Lloyd's guarantee); the log-likelihood at σ = 5 cm is checked too, which
// k-means does not promise in general but does here, as the thesis observes (Fig. 4.2).
TEST_P(KMeansRealData, ErrorFallsAndLikelihoodRisesEveryIteration) {
    const std::string path = samplemap::test::carmen_log(GetParam());
    SAMPLEMAP_REQUIRE_FILE(path);
    const Points data = samplemap::test::every_nth(samplemap::test::carmen_samples(GetParam()), 16);
    const Points initial = samplemap::test::every_nth(data, 30, 1);
    double sse = samplemap::squared_error(data, initial);
    double ll = samplemap::log_likelihood(data, initial).value;
    const int iterations = samplemap::kmeans(data, initial).iterations;
    for (int t = 1; t <= iterations; ++t) {
        samplemap::KMeansOptions o;
        o.iterations = t;
        const Points means = samplemap::kmeans(data, initial, o).means;
        const double sse_t = samplemap::squared_error(data, means);
        const double ll_t = samplemap::log_likelihood(data, means).value;
        EXPECT_LE(sse_t, sse * (1 + 1e-12)) << "iteration " << t;
        EXPECT_GE(ll_t, ll - 1e-9 * std::abs(ll)) << "iteration " << t;
        sse = sse_t;
        ll = ll_t;
    }
}

INSTANTIATE_TEST_SUITE_P(Radish, KMeansRealData, ::testing::Values("intel", "seattle"));

TEST(Snapping, TakesTheNearestFreeSample) {
    const Points samples = {{0, 0}, {1, 0}, {2, 0}, {3, 0}};
    // Three means at the same spot near sample 1: they get 1, then 0 and 2 (equally near: the
    // lower index first), in order.
    const Points means = {{1.1, 0}, {1.1, 0}, {1.1, 0}};
    EXPECT_EQ(samplemap::snap_to_distinct_samples(samples, means), (samplemap::Model{1, 2, 0}));
    EXPECT_THROW(samplemap::snap_to_distinct_samples(samples, Points(5, {0, 0})),
                 std::invalid_argument);
}

TEST(Snapping, GivesDistinctSamplesOnRealData) {
    const std::string path = samplemap::test::carmen_log("intel");
    SAMPLEMAP_REQUIRE_FILE(path);
    const Points data = samplemap::test::carmen_samples("intel");
    Points means = samplemap::test::every_nth(data, 10);
    means.insert(means.end(), means.begin(), means.begin() + 500);  // collapsed means
    const auto model = samplemap::snap_to_distinct_samples(data, means);
    ASSERT_EQ(model.size(), means.size());
    EXPECT_EQ(std::set<samplemap::SampleIndex>(model.begin(), model.end()).size(), model.size());
    // A mean standing on a free sample gets exactly that sample.
    EXPECT_EQ(data[model[0]], means[0]);
}

}  // namespace
