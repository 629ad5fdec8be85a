#include "experiment/stage_runs.h"

#include <stdexcept>

#include "samplemap/reducers/reduce.h"
#include "samplemap/reducers/size_targeting.h"

namespace rawlog_reducer {
namespace {

samplemap::ReduceOptions reduce_options(const Setting& s, const samplemap::LearningOptions& o) {
    samplemap::ReduceOptions r;
    r.method = *o.reducer;
    r.ranges = {0.0, o.max_range};
    r.frame.resolution = o.resolution;
    r.radius = o.radius;
    r.seed = o.seed;
    if (!o.size.empty()) r.size = samplemap::parse_map_size(o.size, s.samples->size());
    return r;
}

}  // namespace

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
    const samplemap::Reduction searched =
        samplemap::reduce(*s.log, *s.samples, reduce_options(s, options));
    run.search_seconds = seconds_since(t);
    run.model = searched.model;
    run.parameter = searched.parameter;
    run.search_runs = searched.evaluations;
    if (options.size.empty() || method == samplemap::ReduceMethod::FarthestPoint) {
        run.seconds = run.search_seconds;
    } else {
        samplemap::LearningOptions at = options;
        at.size.clear();
        if (method == samplemap::ReduceMethod::IncrementalClustering)
            at.radius = searched.parameter;
        else
            at.resolution = searched.parameter;
        t = Clock::now();
        const samplemap::Model again =
            samplemap::reduce(*s.log, *s.samples, reduce_options(s, at)).model;
        run.seconds = seconds_since(t);
        if (again != run.model)
            throw std::logic_error("a reducer gave another model at the parameter it found");
    }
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
                           samplemap::Optimiser optimiser, double sigma) {
    samplemap::OptimiseOptions o;
    o.sigma = sigma;
    o.epsilon = s.options.epsilon;
    o.threads = s.options.threads;
    samplemap::OptimiseReport report;
    OptimiserRun run;
    const auto t = Clock::now();
    run.model = samplemap::optimise(s.samples->points, start, optimiser, o, report);
    run.seconds = seconds_since(t);
    run.iterations = report.iterations;
    run.before = report.log_likelihood_before;
    run.after = report.log_likelihood_after;
    return run;
}

namespace {

/// Eq. 4.24: the iterations of the schedule from t0, m per temperature while t >= t_f.
std::uint64_t schedule_length(double t0, std::size_t m) {
    std::uint64_t steps = 0;
    for (double t = t0; t >= 0.05; t *= 0.95)
        ++steps;
    return steps * m;
}

}  // namespace

AnnealingRun run_annealing(const Setting& s, const std::string& name, const samplemap::Model& start,
                           double p0) {
    AnnealingRun run;
    run.start = name;
    run.acceptance = p0;
    samplemap::AnnealingOptions o;
    o.sigma = s.options.sigma;
    o.cooling = 0.95;
    o.final_temperature = 0.05;
    o.initial_acceptance = p0;
    o.max_iterations = s.options.sa_iterations;
    o.seed = 0;
    o.progress = [&run](std::uint64_t iteration, double, double ll) {
        run.curve.emplace_back(static_cast<double>(iteration), ll);
    };
    const auto t = Clock::now();
    run.result = samplemap::simulated_annealing(s.samples->points, start, o);
    run.seconds = seconds_since(t);
    run.schedule_length = schedule_length(run.result.initial_temperature, start.size());
    run.curve.insert(run.curve.begin(), Eigen::Vector2d(0.0, run.result.initial_log_likelihood));
    run.fresh_ll = s.log_likelihood(run.result.best, s.options.sigma);
    return run;
}

}  // namespace rawlog_reducer
