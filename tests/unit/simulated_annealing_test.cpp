// Simulated annealing (Alg. 4.3): the tracked log-likelihood against fresh and exact
// evaluations (Eq. 2.7), the schedule (Sec. 4.2.1, Eq. 4.24), determinism and a case whose
// optimum is known.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <set>

#include "optimisers/snapping.h"
#include "samplemap/evaluation/likelihood.h"
#include "samplemap/geometry/projection.h"
#include "samplemap/io/carmen_reader.h"
#include "samplemap/optimisers/simulated_annealing.h"
#include "samplemap/reducers/reduce.h"
#include "test_data.h"

namespace {

using Points = std::vector<Eigen::Vector2d>;
using samplemap::AnnealingOptions;
using samplemap::AnnealingProposal;
using samplemap::AnnealingResult;
using samplemap::Model;

double fresh_log_likelihood(const Points& samples, const Model& model, double sigma) {
    return samplemap::log_likelihood(samples, samplemap::model_points(samples, model), {sigma})
        .value;
}

double exact_log_likelihood(const Points& samples, const Model& model, double sigma) {
    return samplemap::log_likelihood_exact(samples, samplemap::model_points(samples, model), sigma);
}

void expect_valid_model(const Model& model, std::size_t k, std::size_t n) {
    EXPECT_EQ(model.size(), k);
    EXPECT_EQ(std::set<samplemap::SampleIndex>(model.begin(), model.end()).size(), k);
    EXPECT_TRUE(std::all_of(model.begin(), model.end(), [n](auto s) { return s < n; }));
}

/// Points uniform in a disc (from the engine's raw output, the same on every platform).
void add_disc(Points& points, std::mt19937& rng, const Eigen::Vector2d& centre, double radius,
              int count) {
    const auto unit = [&rng] { return static_cast<double>(rng()) / 4294967296.0; };
    while (count > 0) {
        const Eigen::Vector2d u(2.0 * unit() - 1.0, 2.0 * unit() - 1.0);
        if (u.squaredNorm() > 1.0) continue;
        points.push_back(centre + radius * u);
        --count;
    }
}

/// Three clusters (the third far from the initial model, so its samples' nearest model points
/// lie beyond any fixed search radius), four lone outliers up to 11 m away, and ten repeated
/// points, whose equal terms tie for a sample's anchor.
Points clusters_with_outliers() {
    std::mt19937 rng(3);
    Points points;
    add_disc(points, rng, {0.0, 0.0}, 0.3, 80);
    add_disc(points, rng, {1.5, 0.0}, 0.4, 60);
    add_disc(points, rng, {0.0, 3.0}, 0.2, 50);
    for (const Eigen::Vector2d& p : {Eigen::Vector2d(10.0, 4.0), Eigen::Vector2d(-8.0, 1.0),
                                     Eigen::Vector2d(0.7, 1.4), Eigen::Vector2d(2.0, 2.0)})
        points.push_back(p);
    for (int i = 0; i < 10; ++i)
        points.push_back(points[i]);
    return points;
}

/// Every twelfth sample of the first two clusters (0, 12, ..., 132).
Model initial_in_first_clusters() {
    Model model;
    for (samplemap::SampleIndex s = 0; model.size() < 12; s += 12)
        model.push_back(s);
    return model;
}

struct Seattle {
    Points samples;
    Model fps;  ///< k = 4500 by farthest-point sampling, seed 0 (Sec. 5.4)
};

const Seattle& seattle() {
    static const Seattle data = [] {
        const samplemap::ScanLog log =
            samplemap::read_carmen(samplemap::test::carmen_log("seattle"));
        Seattle s;
        const samplemap::SampleSet set = samplemap::project(log);
        samplemap::ReduceOptions o;
        o.method = samplemap::ReduceMethod::FarthestPoint;
        o.size = 4500;
        s.fps = samplemap::reduce(log, set, o).model;
        s.samples = set.points;
        return s;
    }();
    return data;
}

void expect_tracked_likelihoods_fresh(const Points& samples, const Model& initial,
                                      const AnnealingResult& r, double sigma) {
    expect_valid_model(r.best, initial.size(), samples.size());
    expect_valid_model(r.final_model, initial.size(), samples.size());
    const double initial_ll = fresh_log_likelihood(samples, initial, sigma);
    const double best = fresh_log_likelihood(samples, r.best, sigma);
    const double last = fresh_log_likelihood(samples, r.final_model, sigma);
    // The required 1e-6 relative, with a wide margin: the search's sums carry only rounding.
    EXPECT_NEAR(r.initial_log_likelihood, initial_ll, 1e-10 * std::abs(initial_ll));
    EXPECT_NEAR(r.best_log_likelihood, best, 1e-10 * std::abs(best));
    EXPECT_NEAR(r.final_log_likelihood, last, 1e-10 * std::abs(last));
    EXPECT_GE(r.best_log_likelihood, r.initial_log_likelihood);
    EXPECT_GE(r.best_log_likelihood, r.final_log_likelihood);
}

TEST(SimulatedAnnealing, SeattleTrackedLikelihoodsMatchFreshEvaluation) {
    SAMPLEMAP_REQUIRE_FILE(samplemap::test::carmen_log("seattle"));
    const Seattle& s = seattle();
    for (const AnnealingProposal proposal :
         {AnnealingProposal::Uniform, AnnealingProposal::Local}) {
        AnnealingOptions o;
        o.iterations = 4000;
        o.proposal = proposal;
        const AnnealingResult r = samplemap::simulated_annealing(s.samples, s.fps, o);
        EXPECT_EQ(r.iterations, 4000u);
        EXPECT_GT(r.accepted, 0u);
        EXPECT_GT(r.initial_temperature, 0.0);
        expect_tracked_likelihoods_fresh(s.samples, s.fps, r, o.sigma);
        EXPECT_GT(r.best_log_likelihood, r.initial_log_likelihood);
    }
}

TEST(SimulatedAnnealing, SeattleSameSeedSameModelOtherSeedOtherModel) {
    SAMPLEMAP_REQUIRE_FILE(samplemap::test::carmen_log("seattle"));
    const Seattle& s = seattle();
    AnnealingOptions o;
    o.iterations = 2000;
    o.seed = 7;
    const AnnealingResult first = samplemap::simulated_annealing(s.samples, s.fps, o);
    const AnnealingResult again = samplemap::simulated_annealing(s.samples, s.fps, o);
    EXPECT_EQ(first.best, again.best);
    EXPECT_EQ(first.final_model, again.final_model);
    EXPECT_EQ(first.best_log_likelihood, again.best_log_likelihood);
    EXPECT_EQ(first.final_log_likelihood, again.final_log_likelihood);
    EXPECT_EQ(first.initial_temperature, again.initial_temperature);
    EXPECT_EQ(first.accepted, again.accepted);
    o.seed = 8;
    const AnnealingResult other = samplemap::simulated_annealing(s.samples, s.fps, o);
    EXPECT_NE(first.best, other.best);
    EXPECT_NE(first.best_log_likelihood, other.best_log_likelihood);
}

// Without a temperature step completed, the final LL is the initial one plus the ΔLL of every
// accepted move: after each prefix of one run it must equal the exact O(nk) evaluation.
TEST(SimulatedAnnealing, EveryMoveMatchesExactLikelihood) {
    const Points samples = clusters_with_outliers();
    const Model initial = initial_in_first_clusters();
    for (const AnnealingProposal proposal :
         {AnnealingProposal::Uniform, AnnealingProposal::Local}) {
        AnnealingOptions o;
        o.proposal = proposal;
        o.initial_temperature = 300.0;  // accepts most moves, and rejects some
        o.steps = 1000;
        o.seed = 5;
        std::uint64_t accepted = 0;
        for (std::uint64_t moves = 1; moves <= 150; ++moves) {
            o.iterations = moves;
            const AnnealingResult r = samplemap::simulated_annealing(samples, initial, o);
            ASSERT_EQ(r.iterations, moves);
            const double exact = exact_log_likelihood(samples, r.final_model, o.sigma);
            ASSERT_NEAR(r.final_log_likelihood, exact, 1e-10 * std::abs(exact)) << moves;
            expect_valid_model(r.final_model, initial.size(), samples.size());
            accepted = r.accepted;
        }
        EXPECT_GT(accepted, 50u);
        EXPECT_LT(accepted, 150u);
    }
}

// Samples 0.35 m = 7σ apart: each sum is its anchor's term and neighbours' terms of e^-24.5
// or less (all within reach for c = 12). Subtracting the anchor's term from such a sum would
// leave little but rounding: a sum that loses its anchor must be recomputed, also when the
// anchor is a point that an earlier move added.
TEST(SimulatedAnnealing, SumsThatLoseTheirAnchorKeepTheirSmallTerms) {
    Points samples;
    for (int x = 0; x < 10; ++x)
        for (int y = 0; y < 10; ++y)
            samples.emplace_back(0.35 * x, 0.35 * y);
    Model initial;
    for (samplemap::SampleIndex s = 0; s < 100; s += 3)
        initial.push_back(s);
    AnnealingOptions o;
    o.cutoff = 12.0;
    o.initial_temperature = 50.0;
    o.steps = 1000;
    for (std::uint64_t moves = 1; moves <= 200; ++moves) {
        o.iterations = moves;
        const AnnealingResult r = samplemap::simulated_annealing(samples, initial, o);
        const double exact = exact_log_likelihood(samples, r.final_model, o.sigma);
        ASSERT_NEAR(r.final_log_likelihood, exact, 1e-9) << moves;
    }
}

// The tracked LL is within the truncation bound of the exact one for any cutoff, as the fast
// likelihood is (likelihood.h): here c = 3, where that bound is far from negligible.
TEST(SimulatedAnnealing, SmallCutoffStaysWithinTruncationBound) {
    const Points samples = clusters_with_outliers();
    const Model initial = initial_in_first_clusters();
    AnnealingOptions o;
    o.cutoff = 3.0;
    o.steps = 50;
    const AnnealingResult r = samplemap::simulated_annealing(samples, initial, o);
    const double bound = static_cast<double>(samples.size()) *
                         std::log1p(static_cast<double>(initial.size()) * std::exp(-4.5));
    for (const auto& [model, tracked] : {std::pair(r.best, r.best_log_likelihood),
                                         std::pair(r.final_model, r.final_log_likelihood)}) {
        const double exact = exact_log_likelihood(samples, model, o.sigma);
        EXPECT_LE(tracked, exact + 1e-9 * std::abs(exact));
        EXPECT_GE(tracked, exact - bound - 1e-9 * std::abs(exact));
    }
}

TEST(SimulatedAnnealing, SyntheticRunToTheEndOfTheSchedule) {
    const Points samples = clusters_with_outliers();
    const Model initial = initial_in_first_clusters();
    for (const AnnealingProposal proposal :
         {AnnealingProposal::Uniform, AnnealingProposal::Local}) {
        AnnealingOptions o;
        o.proposal = proposal;
        const AnnealingResult r = samplemap::simulated_annealing(samples, initial, o);
        expect_tracked_likelihoods_fresh(samples, initial, r, o.sigma);
        EXPECT_GT(r.best_log_likelihood, r.initial_log_likelihood);
    }
}

// Two clusters 5 m apart, k = 2, both model points starting in one: the best model has one in
// each, and is the best of all 780 pairs.
TEST(SimulatedAnnealing, FindsTheOptimumOfTwoClusters) {
    std::mt19937 rng(11);
    Points samples;
    add_disc(samples, rng, {0.0, 0.0}, 0.15, 20);
    add_disc(samples, rng, {5.0, 0.0}, 0.15, 20);
    AnnealingOptions o;
    o.steps = 100;
    const Model initial = {3, 17};
    const AnnealingResult r = samplemap::simulated_annealing(samples, initial, o);
    expect_valid_model(r.best, 2, samples.size());
    ASSERT_EQ(r.best.size(), 2u);
    EXPECT_NE(r.best[0] < 20, r.best[1] < 20);

    double optimum = -std::numeric_limits<double>::infinity();
    for (samplemap::SampleIndex i = 0; i < samples.size(); ++i)
        for (samplemap::SampleIndex j = i + 1; j < samples.size(); ++j)
            optimum = std::max(optimum, exact_log_likelihood(samples, {i, j}, o.sigma));
    EXPECT_NEAR(r.best_log_likelihood, optimum, 1e-9 * std::abs(optimum));
    EXPECT_NEAR(exact_log_likelihood(samples, r.best, o.sigma), optimum, 1e-9 * std::abs(optimum));
}

// Eq. 4.24: t0 = 1, α = 0.5, t_f = 0.1 gives temperatures 1, 0.5, 0.25, 0.125, so 4·m moves.
TEST(SimulatedAnnealing, ScheduleLengthFollowsEq424) {
    const Points samples = clusters_with_outliers();
    AnnealingOptions o;
    o.initial_temperature = 1.0;
    o.cooling = 0.5;
    o.final_temperature = 0.1;
    o.steps = 7;
    std::vector<double> temperatures;
    std::vector<std::uint64_t> iterations;
    o.progress = [&](std::uint64_t iteration, double temperature, double) {
        iterations.push_back(iteration);
        temperatures.push_back(temperature);
    };
    const AnnealingResult r =
        samplemap::simulated_annealing(samples, initial_in_first_clusters(), o);
    EXPECT_EQ(r.iterations, 28u);
    EXPECT_EQ(samplemap::schedule_length(1.0, 12, o), 28u);
    o.steps = 0;  // m = k = 12
    EXPECT_EQ(samplemap::schedule_length(1.0, 12, o), 48u);
    EXPECT_EQ(r.initial_temperature, 1.0);
    EXPECT_EQ(temperatures, (std::vector<double>{1.0, 0.5, 0.25, 0.125}));
    EXPECT_EQ(iterations, (std::vector<std::uint64_t>{7, 14, 21, 28}));
}

// schedule_length() follows the annealer's own temperatures: a run with t0 chosen from its
// trial moves, m = k, makes exactly that many moves; a schedule that never ends is refused.
TEST(SimulatedAnnealing, ScheduleLengthIsTheMovesOfAWholeRun) {
    const Points samples = clusters_with_outliers();
    const Model initial = initial_in_first_clusters();
    AnnealingOptions o;
    const AnnealingResult r = samplemap::simulated_annealing(samples, initial, o);
    EXPECT_GT(r.iterations, initial.size());
    EXPECT_EQ(samplemap::schedule_length(r.initial_temperature, initial.size(), o), r.iterations);
    EXPECT_EQ(samplemap::schedule_length(o.final_temperature / 2, initial.size(), o), 0u);

    o.steps = std::numeric_limits<std::size_t>::max() / 2;
    EXPECT_EQ(samplemap::schedule_length(1.0, 1, o), std::numeric_limits<std::uint64_t>::max());
    o.cooling = 1.0;
    EXPECT_THROW(samplemap::schedule_length(1.0, 1, o), std::invalid_argument);
    o.cooling = 0.5;
    EXPECT_THROW(samplemap::schedule_length(std::numeric_limits<double>::infinity(), 1, o),
                 std::invalid_argument);
}

// t0 = mean worse ΔLL / ln(1/p0) over the same trial moves, whatever p0.
TEST(SimulatedAnnealing, InitialTemperatureScalesWithAcceptance) {
    const Points samples = clusters_with_outliers();
    AnnealingOptions o;
    o.iterations = 100;  // the default trial moves (max(k, 100)) fit in the budget
    const double t_e =
        samplemap::simulated_annealing(samples, initial_in_first_clusters(), o).initial_temperature;
    o.acceptance = 0.01;
    const double t_greedy =
        samplemap::simulated_annealing(samples, initial_in_first_clusters(), o).initial_temperature;
    EXPECT_GT(t_e, 0.0);
    EXPECT_NEAR(t_greedy * std::log(100.0), t_e, 1e-12 * t_e);
}

TEST(SimulatedAnnealing, StopsAtTheTimeBudget) {
    const Points samples = clusters_with_outliers();
    const Model initial = initial_in_first_clusters();
    AnnealingOptions o;
    o.seconds = 1e-9;
    const AnnealingResult r = samplemap::simulated_annealing(samples, initial, o);
    EXPECT_EQ(r.iterations, 0u);
    EXPECT_EQ(r.best, initial);
    EXPECT_EQ(r.final_model, initial);
}

// The trial moves that choose t0 are part of the run: with m = 10^9 (the documented maximum of
// sa_steps) they would be 10^9 moves, so without the budgets this would not end.
TEST(SimulatedAnnealing, TrialMovesStayWithinTheBudgets) {
    AnnealingOptions by_iterations, by_seconds;
    by_iterations.iterations = 7;
    by_seconds.seconds = 0.2;
    for (AnnealingOptions* o : {&by_iterations, &by_seconds}) {
        o->steps = 1000000000;
        const AnnealingResult r = samplemap::simulated_annealing(clusters_with_outliers(),
                                                                 initial_in_first_clusters(), *o);
        if (o == &by_iterations) {
            EXPECT_EQ(r.trial_moves, 7u);
            EXPECT_LE(r.iterations, 7u);
        } else {
            EXPECT_GT(r.trial_moves, 0u);
            EXPECT_LT(r.trial_moves, o->steps);
            EXPECT_EQ(r.iterations, 0u);  // the budget is spent
        }
    }
}

// One model point among many samples: every sample's nearest model point is found by visiting
// the model's points rather than every cell between; the tracked sums stay exact.
TEST(SimulatedAnnealing, AOnePointModelTracksTheFreshLikelihood) {
    std::mt19937 rng(11);
    Points samples;
    add_disc(samples, rng, {0.0, 0.0}, 1.0, 300);
    add_disc(samples, rng, {40.0, 25.0}, 1.0, 300);
    AnnealingOptions o;
    o.sigma = 0.1;
    o.iterations = 200;
    const AnnealingResult r = samplemap::simulated_annealing(samples, {0}, o);
    EXPECT_EQ(r.iterations, 200u);
    expect_valid_model(r.final_model, 1, samples.size());
    EXPECT_NEAR(r.final_log_likelihood, fresh_log_likelihood(samples, r.final_model, o.sigma),
                1e-6 * std::abs(r.final_log_likelihood));
    EXPECT_NEAR(r.best_log_likelihood, exact_log_likelihood(samples, r.best, o.sigma),
                1e-6 * std::abs(r.best_log_likelihood));
}

TEST(SimulatedAnnealing, ModelOfAllSamplesCannotMove) {
    const Points samples = {{0.0, 0.0}, {1.0, 0.0}, {0.0, 1.0}};
    const AnnealingResult r = samplemap::simulated_annealing(samples, {2, 0, 1});
    EXPECT_EQ(r.iterations, 0u);
    EXPECT_EQ(r.best, (Model{2, 0, 1}));
    EXPECT_EQ(r.best_log_likelihood, r.initial_log_likelihood);
}

TEST(SimulatedAnnealing, RejectsInvalidInput) {
    const Points samples = {{0.0, 0.0}, {1.0, 0.0}, {0.0, 1.0}};
    const auto run = [&](const Model& model, const AnnealingOptions& o) {
        return samplemap::simulated_annealing(samples, model, o);
    };
    EXPECT_THROW(run({}, {}), std::invalid_argument);
    EXPECT_THROW(run({0, 0}, {}), std::invalid_argument);
    EXPECT_THROW(run({3}, {}), std::invalid_argument);
    for (const auto& edit : std::vector<void (*)(AnnealingOptions&)>{
             [](AnnealingOptions& o) { o.sigma = 0.0; },
             [](AnnealingOptions& o) { o.cutoff = -1.0; },
             [](AnnealingOptions& o) { o.cooling = 1.0; },
             [](AnnealingOptions& o) { o.final_temperature = 0.0; },
             [](AnnealingOptions& o) { o.initial_temperature = -1.0; },
             [](AnnealingOptions& o) { o.acceptance = 1.0; },
             [](AnnealingOptions& o) { o.local_radius = -1.0; }}) {
        AnnealingOptions o;
        edit(o);
        EXPECT_THROW(run({0}, o), std::invalid_argument);
    }
    EXPECT_THROW(samplemap::simulated_annealing(
                     {{0.0, 0.0}, {std::numeric_limits<double>::quiet_NaN(), 0.0}}, {0}),
                 std::invalid_argument);
}

}  // namespace
