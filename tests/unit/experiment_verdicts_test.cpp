// The experiment report's verdict rules (experiment/verdict.h): four outcomes, numbers that
// are all equal decide nothing, trends are tested at every step, and timings compare only
// repeated runs whose spreads are apart. Also the thesis's starting temperature, Eq. 4.24
// inverted, checked against the annealer's own count of the schedule.
#include <gtest/gtest.h>

#include <cmath>

#include "experiment/thesis.h"
#include "experiment/verdict.h"
#include "samplemap/optimisers/simulated_annealing.h"

namespace {

using rawlog_reducer::Verdict;

TEST(ExperimentVerdicts, CountsGiveAllFourOutcomes) {
    EXPECT_EQ(rawlog_reducer::by_count(16, 16), Verdict::Agree);
    EXPECT_EQ(rawlog_reducer::by_count(15, 16), Verdict::Partly);
    EXPECT_EQ(rawlog_reducer::by_count(1, 16), Verdict::Partly);
    EXPECT_EQ(rawlog_reducer::by_count(0, 16), Verdict::Disagree);
    EXPECT_EQ(rawlog_reducer::by_count(0, 0), Verdict::Inconclusive);
    EXPECT_STREQ(rawlog_reducer::verdict_name(Verdict::Agree), "agree");
    EXPECT_STREQ(rawlog_reducer::verdict_name(Verdict::Partly), "partly");
    EXPECT_STREQ(rawlog_reducer::verdict_name(Verdict::Disagree), "disagree");
    EXPECT_STREQ(rawlog_reducer::verdict_name(Verdict::Inconclusive), "inconclusive");
}

TEST(ExperimentVerdicts, CombinedVerdictsDifferOnlyAsPartly) {
    using rawlog_reducer::combined;
    EXPECT_EQ(combined({Verdict::Agree, Verdict::Agree}), Verdict::Agree);
    EXPECT_EQ(combined({Verdict::Disagree, Verdict::Disagree}), Verdict::Disagree);
    EXPECT_EQ(combined({Verdict::Agree, Verdict::Disagree}), Verdict::Partly);
    EXPECT_EQ(combined({Verdict::Agree, Verdict::Inconclusive}), Verdict::Agree);
    EXPECT_EQ(combined({Verdict::Inconclusive, Verdict::Inconclusive}), Verdict::Inconclusive);
    EXPECT_EQ(combined({}), Verdict::Inconclusive);
}

TEST(ExperimentVerdicts, AllOfSeveralFailsOnOneDisagreement) {
    using rawlog_reducer::every;
    // fps "the slowest": slower than gbs and ic, faster than ogs, is not the slowest.
    EXPECT_EQ(every({Verdict::Agree, Verdict::Agree, Verdict::Disagree}), Verdict::Disagree);
    EXPECT_EQ(every({Verdict::Agree, Verdict::Agree}), Verdict::Agree);
    EXPECT_EQ(every({Verdict::Agree, Verdict::Inconclusive}), Verdict::Inconclusive);
    EXPECT_EQ(every({}), Verdict::Inconclusive);
}

TEST(ExperimentVerdicts, EqualNumbersAreInconclusive) {
    // Sieg Hall's old claim 27: drops of 0.0 against 0.0 at every start.
    EXPECT_TRUE(rawlog_reducer::all_equal({0.0, 0.0, 0.0}));
    EXPECT_FALSE(rawlog_reducer::all_equal({0.0, 0.0, 1e-9}));
    EXPECT_EQ(rawlog_reducer::rises_at_every_step({5.0, 5.0, 5.0, 5.0}), Verdict::Inconclusive);
    EXPECT_EQ(rawlog_reducer::falls_at_every_step({5.0, 5.0, 5.0, 5.0}), Verdict::Inconclusive);
    EXPECT_EQ(rawlog_reducer::rises_at_every_step({5.0}), Verdict::Inconclusive);
}

TEST(ExperimentVerdicts, TrendsAreTestedOverEverySizeNotTwoEndPoints) {
    using rawlog_reducer::falls_at_every_step;
    using rawlog_reducer::rises_at_every_step;
    // intel's old claim 21: above at the largest size than at the smallest, yet rising then
    // falling; two end points said agree.
    EXPECT_EQ(rises_at_every_step({16855.1, 23700.0, 26700.0, 19824.4}), Verdict::Partly);
    EXPECT_EQ(rises_at_every_step({1.0, 2.0, 3.0, 4.0}), Verdict::Agree);
    EXPECT_EQ(rises_at_every_step({4.0, 3.0, 2.0, 1.0}), Verdict::Disagree);
    EXPECT_EQ(falls_at_every_step({4.0, 3.0, 2.0, 1.0}), Verdict::Agree);
    EXPECT_EQ(falls_at_every_step({4.0, 3.0, 3.0, 1.0}), Verdict::Partly);
    EXPECT_EQ(falls_at_every_step({1.0, 2.0, 3.0, 4.0}), Verdict::Disagree);
}

TEST(ExperimentVerdicts, TimingsWithOverlappingSpreadsAreInconclusive) {
    using rawlog_reducer::faster;
    const std::vector<double> fast = {0.010, 0.011, 0.012, 0.010, 0.013};
    const std::vector<double> slow = {0.020, 0.025, 0.021, 0.030, 0.022};
    const std::vector<double> noisy = {0.004, 0.011, 0.030, 0.005, 0.006};
    EXPECT_EQ(faster(fast, slow), Verdict::Agree);
    EXPECT_EQ(faster(slow, fast), Verdict::Disagree);
    EXPECT_EQ(faster(noisy, slow), Verdict::Inconclusive);
    EXPECT_EQ(faster(fast, noisy), Verdict::Inconclusive);
    // Sieg Hall's old claim 9: one timing each, 4 ms against 11 ms, decides nothing.
    EXPECT_EQ(faster({0.004}, {0.011}), Verdict::Inconclusive);
    EXPECT_EQ(faster({0.004, 0.004, 0.004, 0.004}, {0.011, 0.011, 0.011, 0.011}),
              Verdict::Inconclusive);
    const rawlog_reducer::TimeSpread s = rawlog_reducer::spread_of(noisy);
    EXPECT_EQ(s.low, 0.004);
    EXPECT_EQ(s.high, 0.030);
}

TEST(ExperimentVerdicts, TheThesisIterationsImplyItsStartingTemperature) {
    const rawlog_reducer::TemperatureRange t0 =
        rawlog_reducer::implied_initial_temperature(rawlog_reducer::kThesisSchedule);
    EXPECT_LT(t0.low, t0.high);
    // The annealer's own count (Eq. 4.24) gives 382,500 iterations inside the range, one
    // step of m fewer just below it and one more just above it.
    samplemap::AnnealingOptions a;
    a.cooling = rawlog_reducer::kThesisSchedule.cooling;
    a.steps = rawlog_reducer::kThesisSchedule.steps;
    a.final_temperature = rawlog_reducer::kThesisSchedule.final_temperature;
    const std::uint64_t m = a.steps;
    EXPECT_EQ(samplemap::schedule_length(0.5 * (t0.low + t0.high), 4500, a), 382500u);
    EXPECT_EQ(samplemap::schedule_length(t0.low * 0.999, 4500, a), 382500u - m);
    EXPECT_EQ(samplemap::schedule_length(t0.high * 1.001, 4500, a), 382500u + m);
}

}  // namespace
