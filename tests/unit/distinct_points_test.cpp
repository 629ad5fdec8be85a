// append_new_points(): a set of distinct points takes only points it does not hold, compared
// with a plain search of everything held so far.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "geometry/distinct_points.h"

namespace {

using samplemap::append_new_points;

/// The obvious O(n·k) version.
std::vector<Eigen::Vector2d> appended_by_search(std::vector<Eigen::Vector2d> held,
                                                const std::vector<Eigen::Vector2d>& candidates) {
    for (const Eigen::Vector2d& p : candidates)
        if (std::find(held.begin(), held.end(), p) == held.end()) held.push_back(p);
    return held;
}

TEST(DistinctPoints, AppendsInOrderWhatNeitherTheSetNorAnEarlierCandidateHolds) {
    std::mt19937 rng(7);
    // Coordinates from a small lattice, so that repeats are frequent.
    std::uniform_int_distribution<int> cell(-6, 6);
    const auto some = [&](std::size_t n) {
        std::vector<Eigen::Vector2d> points;
        for (std::size_t i = 0; i < n; ++i)
            points.emplace_back(0.25 * cell(rng), 0.1 * cell(rng));
        return points;
    };
    for (int round = 0; round < 20; ++round) {
        std::vector<Eigen::Vector2d> held = some(40);
        // Repeats inside `held` stay: appending never removes a point.
        const std::vector<Eigen::Vector2d> candidates = some(80);
        const std::vector<Eigen::Vector2d> expected = appended_by_search(held, candidates);
        const std::size_t before = held.size();
        EXPECT_EQ(append_new_points(held, candidates), expected.size() - before);
        EXPECT_EQ(held, expected);
    }
}

TEST(DistinctPoints, EqualValuesAreTheSamePointNearOnesAreNot) {
    std::vector<Eigen::Vector2d> held = {{0.0, 1.0}, {2.5, -3.0}};
    EXPECT_EQ(append_new_points(held, {{-0.0, 1.0}, {2.5, -3.0}}), 0u);  // -0 == 0
    const double next = std::nextafter(2.5, 3.0);
    EXPECT_EQ(append_new_points(held, {{next, -3.0}, {next, -3.0}}), 1u);
    ASSERT_EQ(held.size(), 3u);
    EXPECT_EQ(held[2], Eigen::Vector2d(next, -3.0));
    EXPECT_EQ(append_new_points(held, {}), 0u);
    std::vector<Eigen::Vector2d> none;
    EXPECT_EQ(append_new_points(none, {{1, 1}, {1, 1}, {2, 1}}), 2u);
    EXPECT_EQ(none, (std::vector<Eigen::Vector2d>{{1, 1}, {2, 1}}));
}

}  // namespace
