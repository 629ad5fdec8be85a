#include "experiment/measurements.h"

#include <algorithm>
#include <cstdio>
#include <functional>
#include <string>
#include <utility>

#include "evaluation/memory.h"
#include "experiment/stage_runs.h"
#include "experiment/thesis.h"
#include "printf_text.h"
#include "samplemap/evaluation/likelihood.h"
#include "samplemap/learning/stage_options.h"

namespace rawlog_reducer {

using samplemap::ReduceMethod;

void Setting::say(const std::string& what) const {
    if (progress)
        std::fprintf(stderr, "experiment: %4.0f s: %s\n", seconds_since(start), what.c_str());
}

double Setting::log_likelihood(const samplemap::Model& model, double sigma) const {
    samplemap::LearningOptions o = options;
    o.sigma = sigma;
    return samplemap::log_likelihood(samples->points,
                                     samplemap::model_points(samples->points, model),
                                     samplemap::likelihood_options(o))
        .value;
}

namespace {

const std::vector<double> kSweepSigmas = {0.005, 0.01, 0.02, 0.03, 0.05, 0.075,
                                          0.1,   0.15, 0.2,  0.3,  0.5};

/// A reducer without randomness runs once, the others over the plan's seeds.
int seeds_of(ReduceMethod reducer, const ExperimentPlan& plan) {
    return is_seeded(reducer) ? plan.seeds : 1;
}

/// Sec. 5.1: gbs at each resolution gives the reference sizes.
ReducerResults gbs_at_resolutions(const Setting& s, const std::vector<double>& resolutions) {
    ReducerResults gbs;
    gbs.reducer = ReduceMethod::GridSampling;
    for (const double resolution : resolutions) {
        s.say(format("gbs at %g m", resolution));
        samplemap::LearningOptions o = reducer_options(s, gbs.reducer);
        o.resolution = resolution;
        gbs.at_size.push_back({{run_reducer(s, o)}});
    }
    return gbs;
}

/// `reducers` tuned to (or run at) each of `sizes`.
std::vector<ReducerResults> reducers_at_sizes(const Setting& s, const ExperimentPlan& plan,
                                              const std::vector<ReduceMethod>& reducers,
                                              const std::vector<std::size_t>& sizes) {
    std::vector<ReducerResults> out;
    for (const ReduceMethod reducer : reducers)
        out.push_back({reducer, {}});
    for (const std::size_t k : sizes) {
        std::string names;
        for (const ReduceMethod reducer : reducers)
            names += (names.empty() ? "" : ", ") + std::string(reduce_method_name(reducer));
        s.say(format("%s at k = %zu", names.c_str(), k));
        for (ReducerResults& r : out) {
            samplemap::LearningOptions o = reducer_options(s, r.reducer);
            o.size = std::to_string(k);
            r.at_size.push_back(run_seeds(s, o, seeds_of(r.reducer, plan)));
        }
    }
    return out;
}

Start optimised_start(const Setting& s, const ExperimentPlan& plan, const ReducerResults& reducer,
                      std::size_t size) {
    Start start;
    start.reducer = reducer.reducer;
    start.size = size;
    start.model = reducer.first(size).model;
    start.ll = s.log_likelihood(start.model, s.options.sigma);
    s.say(format("k-means and fuzzy k-means from %s, k = %zu",
                 samplemap::reduce_method_name(start.reducer), start.model.size()));
    start.kmeans = run_optimiser(s, start.model, samplemap::Optimiser::KMeans, s.options.sigma);
    start.fuzzy = run_optimiser(s, start.model, samplemap::Optimiser::Fuzzy, s.options.sigma);
    for (const double sigma : plan.compare_sigmas) {
        start.ll_compare.push_back(s.log_likelihood(start.model, sigma));
        start.kmeans_compare.push_back(s.log_likelihood(start.kmeans.model, sigma));
        start.fuzzy_compare.push_back(
            run_optimiser(s, start.model, samplemap::Optimiser::Fuzzy, sigma));
    }
    return start;
}

/// Sec. 5.4: annealing from an fps model and from its k-means and fuzzy k-means results.
std::vector<AnnealingRun> annealing_runs(const Setting& s, std::size_t sa_size) {
    s.say(format("simulated annealing from fps, k = %zu", sa_size));
    samplemap::LearningOptions o = reducer_options(s, ReduceMethod::FarthestPoint);
    o.size = std::to_string(sa_size);
    const samplemap::Model fps = run_reducer(s, o).model;
    const OptimiserRun km = run_optimiser(s, fps, samplemap::Optimiser::KMeans, s.options.sigma);
    const OptimiserRun fz = run_optimiser(s, fps, samplemap::Optimiser::Fuzzy, s.options.sigma);
    std::vector<AnnealingRun> runs;
    for (const double p0 : {kThesisAcceptance, kGreedyAcceptance})
        for (const auto& [name, model] :
             {std::pair<const char*, const samplemap::Model*>{kAnnealFromFps, &fps},
              {kAnnealFromKMeans, &km.model},
              {kAnnealFromFuzzy, &fz.model}}) {
            s.say(format("annealing from %s, p0 = %.2f", name, p0));
            runs.push_back(run_annealing(s, name, *model, p0));
        }
    return runs;
}

}  // namespace

Results run_experiment(const Setting& s, const ExperimentPlan& plan,
                       const std::function<void(const std::vector<std::size_t>&)>& check_sizes) {
    Results r;
    r.n = s.samples->size();
    const samplemap::BoundingBox box = samplemap::bounding_box(s.samples->points);
    r.area = box.extent().x() * box.extent().y();
    r.resolutions = plan.resolutions;
    std::sort(r.resolutions.begin(), r.resolutions.end(), std::greater<>());
    r.resolutions.erase(std::unique(r.resolutions.begin(), r.resolutions.end()),
                        r.resolutions.end());

    ReducerResults gbs = gbs_at_resolutions(s, r.resolutions);
    for (std::size_t i = 0; i < r.resolutions.size(); ++i)
        r.sizes.push_back(gbs.first(i).model.size());
    if (check_sizes) check_sizes(r.sizes);
    std::vector<ReduceMethod> tuned;
    for (const ReduceMethod reducer : kThesisReducers)
        if (reducer != ReduceMethod::GridSampling) tuned.push_back(reducer);
    std::vector<ReducerResults> at_sizes = reducers_at_sizes(s, plan, tuned, r.sizes);
    for (const ReduceMethod reducer : kThesisReducers)
        r.reducers.push_back(reducer == ReduceMethod::GridSampling ? gbs
                                                                   : results_of(at_sizes, reducer));

    // Fig. 5.4: two sizes below the reference sizes, where the spread grows, then those.
    const std::vector<std::size_t> below = {std::max<std::size_t>(1, r.sizes.front() / 4),
                                            std::max<std::size_t>(1, r.sizes.front() / 2)};
    r.sweep = reducers_at_sizes(s, plan, kSeededReducers, below);
    r.sweep_sizes = below;
    for (std::size_t i = 0; i < r.sizes.size(); ++i) {
        r.sweep_sizes.push_back(r.sizes[i]);
        for (ReducerResults& swept : r.sweep)
            swept.at_size.push_back(r.reducer(swept.reducer).at_size[i]);
    }

    for (const ReducerResults& reducer : r.reducers)
        for (std::size_t size = 0; size < r.sizes.size(); ++size)
            r.starts.push_back(optimised_start(s, plan, reducer, size));
    s.say("k-means and fuzzy k-means again from their own results");
    const Start& smallest_gbs = r.start(ReduceMethod::GridSampling, 0);
    r.kmeans_again =
        run_optimiser(s, smallest_gbs.kmeans.model, samplemap::Optimiser::KMeans, s.options.sigma);
    r.fuzzy_again =
        run_optimiser(s, smallest_gbs.fuzzy.model, samplemap::Optimiser::Fuzzy, s.options.sigma);

    r.sa_size = plan.sa_size;
    r.annealing = annealing_runs(s, r.sa_size);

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
    const Start& g0 = r.start(ReduceMethod::GridSampling, 0);
    const Start& f0 = r.start(ReduceMethod::FarthestPoint, 0);
    for (const double sigma : r.sweep_sigmas)
        r.sigma_ll.push_back({s.log_likelihood(g0.model, sigma), s.log_likelihood(f0.model, sigma),
                              s.log_likelihood(g0.kmeans.model, sigma),
                              s.log_likelihood(f0.kmeans.model, sigma)});
    return r;
}

}  // namespace rawlog_reducer
