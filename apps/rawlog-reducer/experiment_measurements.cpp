#include "experiment_measurements.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <stdexcept>
#include <utility>

#include "evaluation/memory.h"
#include "experiment_statistics.h"
#include "experiment_thesis.h"
#include "printf_text.h"
#include "samplemap/evaluation/likelihood.h"
#include "samplemap/reducers/reduce.h"

namespace rawlog_reducer {

void Setting::say(const std::string& what) const {
    if (progress)
        std::fprintf(stderr, "experiment: %4.0f s: %s\n", seconds_since(start), what.c_str());
}

double Setting::log_likelihood(const samplemap::Model& model, double sigma) const {
    samplemap::LikelihoodOptions o;
    o.sigma = sigma;
    o.threads = options.threads;
    return samplemap::log_likelihood(samples->points,
                                     samplemap::model_points(samples->points, model), o)
        .value;
}

namespace {

samplemap::ReduceOptions reduce_options(const Setting& s, samplemap::ReduceMethod method) {
    samplemap::ReduceOptions o;
    o.method = method;
    o.ranges = {0.0, s.options.max_range};
    return o;
}

ReducerRun run_gbs(const Setting& s, double resolution) {
    samplemap::ReduceOptions o = reduce_options(s, samplemap::ReduceMethod::GridSampling);
    o.frame.resolution = resolution;
    ReducerRun run;
    const auto t = Clock::now();
    run.model = samplemap::reduce(*s.log, *s.samples, o).model;
    run.seconds = run.search_seconds = seconds_since(t);
    run.parameter = resolution;
    run.search_runs = 1;
    run.log_likelihood = s.log_likelihood(run.model, s.options.sigma);
    return run;
}

/// ic, ogs: the size search for `size`, then one run at the parameter found, timed; fps: one
/// run of `size`.
ReducerRun run_sized(const Setting& s, samplemap::ReduceMethod method, std::size_t size,
                     std::uint64_t seed) {
    samplemap::ReduceOptions o = reduce_options(s, method);
    o.seed = seed;
    o.size = size;
    ReducerRun run;
    auto t = Clock::now();
    const samplemap::Reduction searched = samplemap::reduce(*s.log, *s.samples, o);
    run.search_seconds = seconds_since(t);
    run.model = searched.model;
    run.parameter = searched.parameter;
    run.search_runs = searched.evaluations;
    if (method == samplemap::ReduceMethod::FarthestPoint) {
        run.seconds = run.search_seconds;
    } else {
        o.size.reset();
        if (method == samplemap::ReduceMethod::IncrementalClustering)
            o.radius = searched.parameter;
        else
            o.frame.resolution = searched.parameter;
        t = Clock::now();
        const samplemap::Model again = samplemap::reduce(*s.log, *s.samples, o).model;
        run.seconds = seconds_since(t);
        if (again != run.model)
            throw std::logic_error("a reducer gave another model at the parameter it found");
    }
    run.log_likelihood = s.log_likelihood(run.model, s.options.sigma);
    return run;
}

SeededRuns run_seeds(const Setting& s, samplemap::ReduceMethod method, std::size_t size,
                     int seeds) {
    SeededRuns r;
    for (int seed = 0; seed < seeds; ++seed)
        r.runs.push_back(run_sized(s, method, size, static_cast<std::uint64_t>(seed)));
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

AnnealingRun run_annealing(const Setting& s, const std::string& name, const samplemap::Model& start,
                           double acceptance) {
    AnnealingRun run;
    run.start = name;
    run.acceptance = acceptance;
    samplemap::AnnealingOptions o;
    o.sigma = s.options.sigma;
    o.cooling = 0.95;
    o.final_temperature = 0.05;
    o.initial_acceptance = acceptance;
    o.max_iterations = s.options.sa_iterations;
    o.seed = 0;
    o.progress = [&run](std::uint64_t iteration, double, double ll) {
        run.curve.emplace_back(static_cast<double>(iteration), ll);
    };
    const auto t = Clock::now();
    run.result = samplemap::simulated_annealing(s.samples->points, start, o);
    run.seconds = seconds_since(t);
    run.curve.insert(run.curve.begin(), Eigen::Vector2d(0.0, run.result.initial_log_likelihood));
    run.fresh_ll = s.log_likelihood(run.result.best, s.options.sigma);
    return run;
}

const std::vector<double> kSweepSigmas = {0.005, 0.01, 0.02, 0.03, 0.05, 0.075,
                                          0.1,   0.15, 0.2,  0.3,  0.5};

}  // namespace

std::uint64_t schedule_length(double t0, std::size_t m) {
    std::uint64_t steps = 0;
    for (double t = t0; t >= 0.05; t *= 0.95)
        ++steps;
    return steps * m;
}

Results run_experiment(const Setting& s, const ExperimentPlan& plan) {
    Results r;
    r.n = s.samples->size();
    const samplemap::BoundingBox box = samplemap::bounding_box(s.samples->points);
    r.area = box.extent().x() * box.extent().y();
    r.resolutions = plan.resolutions;
    std::sort(r.resolutions.begin(), r.resolutions.end(), std::greater<>());
    r.resolutions.erase(std::unique(r.resolutions.begin(), r.resolutions.end()),
                        r.resolutions.end());
    const int sizes = static_cast<int>(r.resolutions.size());

    for (const double resolution : r.resolutions) {
        s.say(format("gbs at %g m", resolution));
        r.gbs.push_back(run_gbs(s, resolution));
        r.sizes.push_back(r.gbs.back().model.size());
    }
    for (const std::size_t k : r.sizes) {
        s.say(format("ogs, ic, fps at k = %zu", k));
        r.ogs.push_back(run_sized(s, samplemap::ReduceMethod::OccupancyGridSampling, k, 0));
        r.ic.push_back(run_seeds(s, samplemap::ReduceMethod::IncrementalClustering, k, plan.seeds));
        r.fps.push_back(run_seeds(s, samplemap::ReduceMethod::FarthestPoint, k, plan.seeds));
    }
    // Fig. 5.4: the reference sizes and two below them, where the spread grows.
    r.sweep_sizes = {std::max<std::size_t>(1, r.sizes.front() / 4),
                     std::max<std::size_t>(1, r.sizes.front() / 2)};
    for (std::size_t i = 0; i < r.sweep_sizes.size(); ++i) {
        s.say(format("ic, fps at k = %zu", r.sweep_sizes[i]));
        r.sweep_ic.push_back(run_seeds(s, samplemap::ReduceMethod::IncrementalClustering,
                                       r.sweep_sizes[i], plan.seeds));
        r.sweep_fps.push_back(
            run_seeds(s, samplemap::ReduceMethod::FarthestPoint, r.sweep_sizes[i], plan.seeds));
    }
    for (std::size_t i = 0; i < r.sizes.size(); ++i) {
        r.sweep_sizes.push_back(r.sizes[i]);
        r.sweep_ic.push_back(r.ic[i]);
        r.sweep_fps.push_back(r.fps[i]);
    }

    for (int reducer = 0; reducer < kReducerCount; ++reducer)
        for (int size = 0; size < sizes; ++size) {
            const auto i = static_cast<std::size_t>(size);
            Start start;
            start.reducer = reducer;
            start.size = size;
            start.model = reducer == 0   ? r.gbs[i].model
                          : reducer == 1 ? r.ic[i].runs.front().model
                          : reducer == 2 ? r.fps[i].runs.front().model
                                         : r.ogs[i].model;
            start.ll = s.log_likelihood(start.model, s.options.sigma);
            s.say(format("k-means and fuzzy k-means from %s, k = %zu",
                         samplemap::reduce_method_name(kReducers[reducer]), start.model.size()));
            start.kmeans =
                run_optimiser(s, start.model, samplemap::Optimiser::KMeans, s.options.sigma);
            start.fuzzy =
                run_optimiser(s, start.model, samplemap::Optimiser::Fuzzy, s.options.sigma);
            for (const double sigma : plan.compare_sigmas) {
                start.ll_compare.push_back(s.log_likelihood(start.model, sigma));
                start.kmeans_compare.push_back(s.log_likelihood(start.kmeans.model, sigma));
                start.fuzzy_compare.push_back(
                    run_optimiser(s, start.model, samplemap::Optimiser::Fuzzy, sigma));
            }
            r.starts.push_back(std::move(start));
        }
    s.say("k-means and fuzzy k-means again from their own results");
    r.kmeans_again =
        run_optimiser(s, r.start(0, 0).kmeans.model, samplemap::Optimiser::KMeans, s.options.sigma);
    r.fuzzy_again =
        run_optimiser(s, r.start(0, 0).fuzzy.model, samplemap::Optimiser::Fuzzy, s.options.sigma);

    r.sa_size = plan.sa_size;
    s.say(format("simulated annealing from fps, k = %zu", r.sa_size));
    const samplemap::Model fps =
        run_sized(s, samplemap::ReduceMethod::FarthestPoint, r.sa_size, 0).model;
    const OptimiserRun km = run_optimiser(s, fps, samplemap::Optimiser::KMeans, s.options.sigma);
    const OptimiserRun fz = run_optimiser(s, fps, samplemap::Optimiser::Fuzzy, s.options.sigma);
    for (const double p0 : {std::exp(-1.0), 0.01})
        for (const auto& [name, model] :
             {std::pair<const char*, const samplemap::Model*>{"fps", &fps},
              {"k-means(fps)", &km.model},
              {"fuzzy(fps)", &fz.model}}) {
            s.say(format("annealing from %s, p0 = %.2f", name, p0));
            r.annealing.push_back(run_annealing(s, name, *model, p0));
        }

    s.say("memory of grids");
    for (const double resolution : r.resolutions) {
        GridMemory g;
        g.resolution = resolution;
        g.counting = samplemap::grid_cells(box, resolution);
        measure_grids(*s.log, box, s.options.max_range, g);
        r.grids.push_back(g);
    }

    s.say("likelihood against sigma");
    r.sweep_sigmas = kSweepSigmas;
    const Start& g0 = r.start(0, 0);
    const Start& f0 = r.start(2, 0);
    for (const double sigma : r.sweep_sigmas)
        r.sigma_ll.push_back({s.log_likelihood(g0.model, sigma), s.log_likelihood(f0.model, sigma),
                              s.log_likelihood(g0.kmeans.model, sigma),
                              s.log_likelihood(f0.kmeans.model, sigma)});
    return r;
}

}  // namespace rawlog_reducer
