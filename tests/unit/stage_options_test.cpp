// The translation of LearningOptions into the stages' options (learning/stage_options.h):
// every key reaches each stage that uses it, under the stage's name for it.
#include <gtest/gtest.h>

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "samplemap/learning/stage_options.h"

namespace {

using samplemap::LearningOptions;

/// Everything the translation makes from one LearningOptions, for data of kSamples samples.
struct Stages {
    samplemap::ProjectionOptions projection;
    samplemap::ReduceOptions reduce;
    samplemap::OptimiseOptions optimise;
    std::optional<samplemap::FreeSpaceOptions> free_space;
};

constexpr std::size_t kSamples = 1000;

/// kSamples points: the translation reads only their count, but size=auto reads them all.
const std::vector<Eigen::Vector2d>& samples() {
    static const std::vector<Eigen::Vector2d> points(kSamples, Eigen::Vector2d::Zero());
    return points;
}

Stages translate(const LearningOptions& o) {
    return {samplemap::projection_options(o), samplemap::reduce_options(o, samples()),
            samplemap::optimise_options(o), samplemap::free_space_options(o)};
}

bool same(const samplemap::MemoryBudget& budget, std::uint64_t mib) {
    return budget.bytes == mib << 20;
}

/// Per key: a value other than its default, and whether the stages carry that value.
struct Case {
    std::string text;
    std::function<bool(const Stages&)> carried;
};

const std::map<std::string, Case>& cases() {
    static const std::map<std::string, Case> table = {
        {"sigma",
         {"0.125",
          [](const Stages& s) {
              return s.optimise.fuzzy.sigma == 0.125 && s.optimise.annealing.sigma == 0.125 &&
                     s.optimise.likelihood.sigma == 0.125;
          }}},
        {"max_range",
         {"7.5",
          [](const Stages& s) {
              return s.projection.min_range == 0.0 && s.projection.max_range == 7.5 &&
                     s.reduce.ranges.min_range == 0.0 && s.reduce.ranges.max_range == 7.5 &&
                     s.free_space->ranges.max_range == 7.5;
          }}},
        {"reducer",
         {"ogs",
          [](const Stages& s) {
              return s.reduce.method == samplemap::ReduceMethod::OccupancyGridSampling;
          }}},
        {"resolution", {"0.25", [](const Stages& s) { return s.reduce.frame.resolution == 0.25; }}},
        {"origin",
         {"1.5,-2",
          [](const Stages& s) { return s.reduce.frame.origin == Eigen::Vector2d(1.5, -2.0); }}},
        {"radius", {"0.375", [](const Stages& s) { return s.reduce.radius == 0.375; }}},
        {"threshold", {"0.75", [](const Stages& s) { return s.reduce.threshold == 0.75; }}},
        {"size", {"10%", [](const Stages& s) { return s.reduce.size == std::size_t{100}; }}},
        {"epsilon", {"0.003", [](const Stages& s) { return s.optimise.fuzzy.epsilon == 0.003; }}},
        {"fuzzy_rule",
         {"alg42",
          [](const Stages& s) { return s.optimise.fuzzy.rule == samplemap::FuzzyRule::Alg42; }}},
        {"fuzzy_acceleration",
         {"squarem",
          [](const Stages& s) {
              return s.optimise.fuzzy.acceleration == samplemap::FuzzyAcceleration::Squarem;
          }}},
        {"fuzzy_iterations",
         {"17", [](const Stages& s) { return s.optimise.fuzzy.iterations == 17; }}},
        {"sa_cooling",
         {"0.5", [](const Stages& s) { return s.optimise.annealing.cooling == 0.5; }}},
        {"sa_steps", {"33", [](const Stages& s) { return s.optimise.annealing.steps == 33; }}},
        {"sa_final_temperature",
         {"0.5", [](const Stages& s) { return s.optimise.annealing.final_temperature == 0.5; }}},
        {"sa_acceptance",
         {"0.25", [](const Stages& s) { return s.optimise.annealing.acceptance == 0.25; }}},
        {"sa_proposal",
         {"local",
          [](const Stages& s) {
              return s.optimise.annealing.proposal == samplemap::AnnealingProposal::Local;
          }}},
        {"sa_iterations",
         {"4321", [](const Stages& s) { return s.optimise.annealing.iterations == 4321; }}},
        {"sa_seconds",
         {"2.5", [](const Stages& s) { return s.optimise.annealing.seconds == 2.5; }}},
        {"seed",
         {"99",
          [](const Stages& s) { return s.reduce.seed == 99 && s.optimise.annealing.seed == 99; }}},
        {"free_space", {"off", [](const Stages& s) { return !s.free_space; }}},
        {"free_space_resolution",
         {"0.125",
          [](const Stages& s) { return s.free_space && s.free_space->resolution == 0.125; }}},
        {"threads",
         {"3",
          [](const Stages& s) {
              return s.optimise.kmeans.threads == 3 && s.optimise.fuzzy.threads == 3 &&
                     s.optimise.likelihood.threads == 3;
          }}},
        {"memory_budget_mb",
         {"77",
          [](const Stages& s) {
              return same(s.reduce.memory, 77) && same(s.optimise.annealing.memory, 77) &&
                     same(s.free_space->memory, 77);
          }}},
    };
    return table;
}

TEST(StageOptions, EveryKeyReachesTheStagesThatUseIt) {
    for (const samplemap::LearningOptionKey& key : samplemap::learning_option_keys()) {
        // The optimiser chain is the order learn() runs the stages in, not an option of one.
        if (key.key == "optimisers") continue;
        const auto c = cases().find(key.key);
        ASSERT_NE(c, cases().end()) << key.key << " has no case here: which stage uses it?";
        const LearningOptions defaults;
        EXPECT_FALSE(c->second.carried(translate(defaults)))
            << key.key << ": " << c->second.text << " is its default; choose another value";
        LearningOptions changed;
        samplemap::set_learning_option(changed, key.key, c->second.text);
        samplemap::validate(changed);
        EXPECT_TRUE(c->second.carried(translate(changed))) << key.key << " was not carried";
    }
}

TEST(StageOptions, TheDefaultsAreTheStagesOwn) {
    // A stage's default is what its key's default translates to, so a stage run without
    // options learns what learn() learns from the default options.
    const Stages s = translate(LearningOptions{});
    const samplemap::ReduceOptions reduce;
    EXPECT_EQ(s.reduce.frame.resolution, reduce.frame.resolution);
    EXPECT_EQ(s.reduce.radius, reduce.radius);
    EXPECT_EQ(s.reduce.threshold, reduce.threshold);
    EXPECT_EQ(s.reduce.ranges.max_range, reduce.ranges.max_range);
    EXPECT_EQ(s.reduce.memory.bytes, reduce.memory.bytes);
    EXPECT_EQ(s.projection.max_range, samplemap::ProjectionOptions{}.max_range);
    const samplemap::FuzzyKMeansOptions fuzzy;
    EXPECT_EQ(s.optimise.fuzzy.sigma, fuzzy.sigma);
    EXPECT_EQ(s.optimise.fuzzy.epsilon, fuzzy.epsilon);
    EXPECT_EQ(s.optimise.fuzzy.rule, fuzzy.rule);
    EXPECT_EQ(s.optimise.fuzzy.iterations, fuzzy.iterations);
    const samplemap::AnnealingOptions annealing;
    EXPECT_EQ(s.optimise.annealing.sigma, annealing.sigma);
    EXPECT_EQ(s.optimise.annealing.cooling, annealing.cooling);
    EXPECT_EQ(s.optimise.annealing.steps, annealing.steps);
    EXPECT_EQ(s.optimise.annealing.final_temperature, annealing.final_temperature);
    EXPECT_EQ(s.optimise.annealing.acceptance, annealing.acceptance);
    EXPECT_EQ(s.optimise.annealing.iterations, annealing.iterations);
    EXPECT_EQ(s.optimise.annealing.seconds, annealing.seconds);
    EXPECT_EQ(s.optimise.annealing.memory.bytes, annealing.memory.bytes);
    EXPECT_EQ(s.optimise.likelihood.sigma, samplemap::LikelihoodOptions{}.sigma);
    const samplemap::FreeSpaceOptions free_space;
    ASSERT_TRUE(s.free_space.has_value());
    EXPECT_EQ(s.free_space->resolution, free_space.resolution);
    EXPECT_EQ(s.free_space->ranges.max_range, free_space.ranges.max_range);
    EXPECT_EQ(s.free_space->memory.bytes, free_space.memory.bytes);
}

TEST(StageOptions, ASizeBeyondTheDataNamesSize) {
    LearningOptions o;
    o.size = std::to_string(kSamples + 1);
    try {
        samplemap::reduce_options(o, samples());
        FAIL() << "no error";
    } catch (const samplemap::OptionError& e) {
        EXPECT_EQ(e.key(), "size");
        EXPECT_EQ(e.problem(), "asks for 1001 samples but the data has only 1000");
    }
    o.size = "100%";
    EXPECT_EQ(samplemap::target_size(o, samples()), kSamples);
    o.size.clear();
    EXPECT_EQ(samplemap::target_size(o, samples()), std::nullopt);
}

TEST(StageOptions, AutoSizeNeedsSamplesAndNamesSize) {
    LearningOptions o;
    o.size = "auto";
    try {
        samplemap::target_size(o, {});
        FAIL() << "no error";
    } catch (const samplemap::OptionError& e) {
        EXPECT_EQ(e.key(), "size");
        EXPECT_EQ(e.problem(), "auto needs samples; the data has none");
    }
    EXPECT_EQ(samplemap::target_size(o, samples()), std::size_t{1});  // all alike: one point
}

TEST(StageOptions, ReducerNoneHasNoReducerOptions) {
    LearningOptions o;
    o.reducer.reset();
    EXPECT_THROW(samplemap::reduce_options(o, samples()), std::invalid_argument);
}

}  // namespace
