// The experiment measures the maps `reduce` makes: on a miniature of Sieg Hall, with options
// that differ from the defaults in every key the stages read, each reducer run of the
// experiment gives the points learn() gives for the options that run records, and k-means,
// fuzzy k-means and annealing from its starts give those of learn() with that optimiser added.
#include <gtest/gtest.h>

#include <algorithm>

#include "experiment/measurements.h"
#include "samplemap/geometry/projection.h"
#include "samplemap/io/carmen_reader.h"
#include "samplemap/learning/learn.h"
#include "test_data.h"

namespace {

using samplemap::LearningOptions;
using samplemap::Optimiser;

class ExperimentStages : public ::testing::Test {
  protected:
    void SetUp() override {
        const std::string seattle = samplemap::test::carmen_log("seattle");
        SAMPLEMAP_REQUIRE_FILE(seattle);
        log_ = samplemap::read_carmen(seattle);
        log_.scans.resize(30);
        options_.max_range = 8.0;
        options_.sigma = 0.08;
        options_.epsilon = 0.03;
        options_.fuzzy_iterations = 4;
        options_.seed = 7;
        options_.threshold = 0.4;
        options_.sa_cooling = 0.8;
        options_.sa_final_temperature = 0.5;
        options_.sa_iterations = 600;
        options_.threads = 1;
        samplemap::validate(options_);
        samples_ = samplemap::project(log_, {0.0, options_.max_range});
    }

    /// The points of `model`, a model over this log's samples.
    std::vector<Eigen::Vector2d> points(const samplemap::Model& model) const {
        return samplemap::model_points(samples_.points, model);
    }

    rawlog_reducer::Results run() const {
        rawlog_reducer::Setting s;
        s.log = &log_;
        s.samples = &samples_;
        s.options = options_;
        s.progress = false;
        rawlog_reducer::ExperimentPlan plan;
        plan.resolutions = {0.2, 0.1};
        plan.compare_sigmas = {};
        plan.seeds = 2;
        plan.sa_size = 120;
        return rawlog_reducer::run_experiment(s, plan);
    }

    samplemap::ScanLog log_;
    LearningOptions options_;
    samplemap::SampleSet samples_;
};

TEST_F(ExperimentStages, EveryMapMeasuredIsTheOneReduceLearns) {
    const rawlog_reducer::Results r = run();
    ASSERT_EQ(r.reducers.size(), 4u);
    int runs = 0;
    for (const std::vector<rawlog_reducer::ReducerResults>* list : {&r.reducers, &r.sweep})
        for (const rawlog_reducer::ReducerResults& reducer : *list)
            for (const rawlog_reducer::SeededRuns& at_size : reducer.at_size)
                for (const rawlog_reducer::ReducerRun& run : at_size.runs) {
                    ++runs;
                    const samplemap::LearnedMap learned = samplemap::learn(log_, run.options);
                    EXPECT_EQ(learned.points(), points(run.model))
                        << samplemap::describe(run.options);
                    EXPECT_EQ(learned.report.parameter, run.parameter);
                    // Everything the user set reaches the reducer; the experiment varies only
                    // the reducer, its size or resolution, ogs's threshold (searched with the
                    // resolution, over the plan's thresholds), and the seed.
                    LearningOptions expected = options_;
                    expected.reducer = run.options.reducer;
                    expected.optimisers.clear();
                    expected.size = run.options.size;
                    expected.resolution = run.options.resolution;
                    expected.seed = run.options.seed;
                    if (run.options.reducer == samplemap::ReduceMethod::OccupancyGridSampling &&
                        !run.options.size.empty()) {
                        const std::vector<double>& searched =
                            rawlog_reducer::ExperimentPlan{}.ogs_thresholds;
                        EXPECT_NE(
                            std::find(searched.begin(), searched.end(), run.options.threshold),
                            searched.end());
                        expected.threshold = run.options.threshold;
                    }
                    EXPECT_TRUE(samplemap::same_recorded_options(run.options, expected))
                        << samplemap::describe(run.options);
                }
    EXPECT_GE(runs, 4 * 2 + 2 * 2);

    for (const rawlog_reducer::Start& start : r.starts) {
        LearningOptions o = r.reducer(start.reducer).first(start.size).options;
        o.optimisers = {Optimiser::KMeans};
        EXPECT_EQ(samplemap::learn(log_, o).points(), points(start.kmeans.model))
            << samplemap::describe(o);
        o.optimisers = {Optimiser::Fuzzy};
        EXPECT_EQ(samplemap::learn(log_, o).points(), points(start.fuzzy.model))
            << samplemap::describe(o);
    }

    for (const double p0 : {rawlog_reducer::kThesisAcceptance, rawlog_reducer::kGreedyAcceptance}) {
        LearningOptions o = options_;
        o.reducer = samplemap::ReduceMethod::FarthestPoint;
        o.size = std::to_string(r.sa_size);
        o.optimisers = {Optimiser::Annealing};
        o.sa_acceptance = p0;
        const rawlog_reducer::AnnealingRun& a = r.annealing_run(rawlog_reducer::kAnnealFromFps, p0);
        const samplemap::LearnedMap learned = samplemap::learn(log_, o);
        EXPECT_EQ(learned.points(), points(a.result.best)) << samplemap::describe(o);
        ASSERT_EQ(learned.report.stages.size(), 1u);
        EXPECT_EQ(learned.report.stages[0].iterations, a.result.iterations);
    }
}

}  // namespace
