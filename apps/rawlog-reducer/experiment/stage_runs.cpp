#include "experiment/stage_runs.h"

#include <algorithm>
#include <stdexcept>
#include <utility>

#include "experiment/verdict.h"
#include "samplemap/learning/stage_options.h"
#include "samplemap/reducers/reduce.h"

namespace rawlog_reducer {

samplemap::LearningOptions reducer_options(const Setting& s, samplemap::ReduceMethod reducer) {
    samplemap::LearningOptions o = s.options;
    o.reducer = reducer;
    o.optimisers.clear();
    return o;
}

ReducerRun run_reducer(const Setting& s, const samplemap::LearningOptions& options) {
    const samplemap::ReduceMethod method = *options.reducer;
    ReducerRun run;
    run.options = options;
    auto t = Clock::now();
    const samplemap::Reduction searched = samplemap::reduce(
        *s.log, *s.samples, samplemap::reduce_options(options, s.samples->points));
    run.search_seconds = seconds_since(t);
    run.model = searched.model;
    run.parameter = searched.parameter;
    run.search_runs = searched.evaluations;
    // The run at the parameter found, repeated for the timing claims (fps: its run is the
    // search, so the search is repeated); each repetition must give the same model.
    samplemap::LearningOptions at = options;
    const bool run_is_search =
        options.size.empty() || method == samplemap::ReduceMethod::FarthestPoint;
    if (!run_is_search) {
        at.size.clear();
        if (method == samplemap::ReduceMethod::IncrementalClustering)
            at.radius = searched.parameter;
        else
            at.resolution = searched.parameter;
    }
    if (run_is_search) run.repeated_seconds.push_back(run.search_seconds);
    while (static_cast<int>(run.repeated_seconds.size()) < kTimingRepetitions) {
        t = Clock::now();
        const samplemap::Model again =
            samplemap::reduce(*s.log, *s.samples, samplemap::reduce_options(at, s.samples->points))
                .model;
        run.repeated_seconds.push_back(seconds_since(t));
        if (again != run.model)
            throw std::logic_error("a reducer gave another model at the parameter it found");
    }
    run.seconds = spread_of(run.repeated_seconds).low;
    run.log_likelihood = s.log_likelihood(run.model, options.sigma);
    return run;
}

SeededRuns run_seeds(const Setting& s, const samplemap::LearningOptions& options, int seeds) {
    SeededRuns r;
    samplemap::LearningOptions seeded = options;
    for (int i = 0; i < seeds; ++i, ++seeded.seed)
        r.runs.push_back(run_reducer(s, seeded));
    return r;
}

OptimiserRun run_optimiser(const Setting& s, const samplemap::Model& start,
                           samplemap::Optimiser optimiser, const OptimiserSettings& settings) {
    samplemap::LearningOptions o = s.options;
    o.sigma = settings.sigma;
    if (settings.epsilon > 0) o.epsilon = settings.epsilon;
    if (settings.rule) o.fuzzy_rule = *settings.rule;
    OptimiserRun run;
    for (int i = 0; i < std::max(1, settings.repetitions); ++i) {
        samplemap::OptimiseReport report;
        const auto t = Clock::now();
        samplemap::Model model = samplemap::optimise(s.samples->points, start, optimiser,
                                                     samplemap::optimise_options(o), report);
        run.repeated_seconds.push_back(seconds_since(t));
        if (i > 0 && model != run.model)
            throw std::logic_error("an optimiser gave another model from the same start");
        run.model = std::move(model);
        run.iterations = report.iterations;
        run.before = report.log_likelihood_before;
        run.after = report.log_likelihood_after;
    }
    run.seconds = spread_of(run.repeated_seconds).low;
    return run;
}

AnnealingRun run_annealing(const Setting& s, const std::string& name, const samplemap::Model& start,
                           double p0) {
    AnnealingRun run;
    run.start = name;
    run.acceptance = p0;
    samplemap::LearningOptions o = s.options;
    o.sa_acceptance = p0;
    samplemap::AnnealingOptions a = samplemap::annealing_options(o);
    a.progress = [&run](std::uint64_t iteration, double, double ll) {
        run.curve.emplace_back(static_cast<double>(iteration), ll);
    };
    const auto t = Clock::now();
    run.result = samplemap::simulated_annealing(s.samples->points, start, a);
    run.seconds = seconds_since(t);
    run.schedule_length =
        samplemap::schedule_length(run.result.initial_temperature, start.size(), a);
    run.curve.insert(run.curve.begin(), Eigen::Vector2d(0.0, run.result.initial_log_likelihood));
    run.fresh_ll = s.log_likelihood(run.result.best, s.options.sigma);
    return run;
}

}  // namespace rawlog_reducer
