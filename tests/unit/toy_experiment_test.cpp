// The toy experiment of thesis Sec. 2.1.2 (Figs. 2.4-2.6): 8 distinct samples, all
// C(8,4) = 70 models of 4 of them, evaluated with the log-likelihood (Eq. 2.7) and the sum of
// squared error (Eq. 2.8).
//
// The thesis does not give its 8 points, so these are designed to have a known answer: four
// tight pairs, 0.1 m apart, at the corners of a 1 m square, each pair lying along the square's
// diagonal (an inner point 0.05 m nearer the centre than the pair's middle, an outer one
// 0.05 m farther). A good 4-point model keeps one point of every pair. Which one barely
// matters: with σ = 0.25 m the other pairs are 4σ away, and their faint tails make the four
// inner points (nearer the other pairs) the unique maximum-likelihood model. All 16
// one-per-pair models share the same squared error — the thesis's remark that small
// differences in LL are not reflected in E.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include "samplemap/evaluation/likelihood.h"
#include "samplemap/evaluation/squared_error.h"

namespace {

using Points = std::vector<Eigen::Vector2d>;

constexpr double kSigma = 0.25;

/// Points 2p (inner) and 2p + 1 (outer) form pair p.
Points toy_points() {
    Points points;
    for (const double sx : {-1.0, 1.0})
        for (const double sy : {-1.0, 1.0}) {
            const Eigen::Vector2d corner(0.5 * sx, 0.5 * sy);
            const Eigen::Vector2d outward = corner.normalized();
            points.push_back(corner - 0.05 * outward);
            points.push_back(corner + 0.05 * outward);
        }
    return points;
}

struct Evaluated {
    std::vector<std::size_t> chosen;  ///< indices into toy_points(), increasing
    double ll;
    double sse;
};

std::vector<Evaluated> all_models_of_four(const Points& points) {
    std::vector<Evaluated> models;
    std::vector<bool> pick(points.size(), false);
    std::fill(pick.begin(), pick.begin() + 4, true);  // prev_permutation walks all C(8,4)
    do {
        Evaluated e;
        Points model;
        for (std::size_t i = 0; i < points.size(); ++i)
            if (pick[i]) {
                e.chosen.push_back(i);
                model.push_back(points[i]);
            }
        e.ll = samplemap::log_likelihood_exact(points, model, kSigma);
        e.sse = samplemap::squared_error(points, model);
        // The fast evaluation agrees on every model.
        EXPECT_NEAR(samplemap::log_likelihood(points, model, {kSigma}).value, e.ll, 1e-12);
        models.push_back(e);
    } while (std::prev_permutation(pick.begin(), pick.end()));
    return models;
}

bool one_per_pair(const Evaluated& e) {
    for (std::size_t p = 0; p < 4; ++p)
        if (std::count_if(e.chosen.begin(), e.chosen.end(),
                          [p](std::size_t i) { return i / 2 == p; }) != 1)
            return false;
    return true;
}

TEST(ToyExperiment, MaximumLikelihoodModelKeepsOnePointOfEachPair) {
    const std::vector<Evaluated> models = all_models_of_four(toy_points());
    ASSERT_EQ(models.size(), 70u);

    const auto best =
        std::max_element(models.begin(), models.end(),
                         [](const Evaluated& a, const Evaluated& b) { return a.ll < b.ll; });
    EXPECT_EQ(best->chosen, (std::vector<std::size_t>{0, 2, 4, 6}));  // the inner points
    for (const Evaluated& e : models) {
        if (&e == &*best) continue;
        EXPECT_LT(e.ll, best->ll - 1e-9) << "the maximum is not unique";
    }

    // Every one-per-pair model beats every other model, in LL and in E.
    constexpr double kInf = std::numeric_limits<double>::infinity();
    double worst_one_per_pair = kInf, best_other = -kInf;
    double max_sse_one_per_pair = 0.0, min_sse_other = kInf;
    int count = 0;
    for (const Evaluated& e : models) {
        if (one_per_pair(e)) {
            ++count;
            worst_one_per_pair = std::min(worst_one_per_pair, e.ll);
            max_sse_one_per_pair = std::max(max_sse_one_per_pair, e.sse);
            EXPECT_NEAR(e.sse, 4 * 0.1 * 0.1, 1e-12);  // each left-out point 0.1 m from its mate
        } else {
            best_other = std::max(best_other, e.ll);
            min_sse_other = std::min(min_sse_other, e.sse);
        }
    }
    EXPECT_EQ(count, 16);
    EXPECT_GT(worst_one_per_pair, best_other);
    EXPECT_LT(max_sse_one_per_pair, min_sse_other);
}

// Fig. 2.6(b): high likelihood goes with low squared error. Wherever E differs clearly
// (by more than 10% of the larger), LL orders the two models the same way.
TEST(ToyExperiment, LikelihoodAndSquaredErrorAgreeWhereErrorsDifferClearly) {
    const std::vector<Evaluated> models = all_models_of_four(toy_points());
    int compared = 0;
    for (const Evaluated& a : models)
        for (const Evaluated& b : models) {
            if (!(a.sse < b.sse - 0.1 * b.sse)) continue;
            ++compared;
            EXPECT_GT(a.ll, b.ll) << "E " << a.sse << " < " << b.sse << " but LL " << a.ll
                                  << " <= " << b.ll;
        }
    EXPECT_GT(compared, 1000);  // most of the 70·69/2 pairs
}

}  // namespace
