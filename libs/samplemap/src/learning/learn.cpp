#include "samplemap/learning/learn.h"

#include <chrono>
#include <cstdio>
#include <numeric>

#include "samplemap/evaluation/likelihood.h"
#include "samplemap/evaluation/squared_error.h"
#include "samplemap/geometry/projection.h"
#include "samplemap/learning/stage_options.h"

namespace samplemap {
namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

std::vector<Eigen::Vector2d> LearnedMap::points() const {
    return model_points(samples.points, model);
}

const char* size_parameter_name(const std::optional<ReduceMethod>& reducer) {
    if (reducer == ReduceMethod::GridSampling || reducer == ReduceMethod::OccupancyGridSampling)
        return "resolution";
    if (reducer == ReduceMethod::IncrementalClustering) return "radius";
    return nullptr;
}

LearnedMap learn(const ScanLog& log, const LearningOptions& options,
                 const ProgressCallback& progress) {
    validate(options);
    const auto start = std::chrono::steady_clock::now();
    LearnedMap out;
    out.samples = project(log, projection_options(options));
    LearningReport& report = out.report;
    const std::size_t n = out.samples.size();
    report.samples = n;
    if (n == 0) return out;

    if (!options.reducer) {
        out.model.resize(n);
        std::iota(out.model.begin(), out.model.end(), SampleIndex{0});
    } else {
        // Resolves the size once (size=auto runs a farthest-point curve): reducer none takes
        // no size, so the target is known only here.
        ReduceOptions r = reduce_options(options, out.samples.points);
        report.target_size = r.size;
        const char* stage = reduce_method_name(*options.reducer);
        if (progress && r.size)
            r.progress = [&](int run, double parameter, std::size_t size) {
                char status[128];
                std::snprintf(status, sizeof status,
                              "searching %s for %zu samples: run %d, %.6g m -> %zu",
                              size_parameter_name(options.reducer), *r.size, run, parameter, size);
                progress({stage, status, false});
            };
        Reduction reduction;
        try {
            reduction = reduce(log, out.samples, r);
        } catch (const MemoryBudgetError& e) {
            throw OptionError("memory_budget_mb", std::string(e.what()) + "; raise it");
        } catch (const std::invalid_argument& e) {
            // gbs and ogs number their cells from the origin in 32-bit integers: an origin far
            // from the data, or a fine resolution, runs out of them. That is the options' fault
            // for this data, not an internal error, and the key to change is named.
            if (!size_parameter_name(options.reducer) ||
                options.reducer == ReduceMethod::IncrementalClustering)
                throw;
            throw OptionError(options.origin.isZero() ? "resolution" : "origin",
                              std::string(e.what()) + " (cells are counted from the origin, " +
                                  "at most 2^30 of them each way)");
        }
        out.model = std::move(reduction.model);
        report.parameter = reduction.parameter;
        report.reducer_runs = reduction.evaluations;
        if (progress) progress({stage, "", true});
    }
    report.reduce_seconds = seconds_since(start);

    OptimiseOptions o = optimise_options(options);
    for (const Optimiser optimiser : options.optimisers) {
        if (out.model.empty()) break;
        const char* stage = optimiser_name(optimiser);
        if (progress)
            o.progress = [&](std::uint64_t iteration, const std::string& status) {
                progress({stage, "iteration " + std::to_string(iteration) + ", " + status, false});
            };
        const auto stage_start = std::chrono::steady_clock::now();
        OptimiseReport r;
        try {
            out.model = optimise(out.samples.points, out.model, optimiser, o, r);
        } catch (const MemoryBudgetError& e) {  // the annealer's spatial order
            throw OptionError("memory_budget_mb", std::string(e.what()) + "; raise it");
        }
        report.stages.push_back({optimiser, r.iterations, r.log_likelihood_before,
                                 r.log_likelihood_after, seconds_since(stage_start)});
        if (progress) progress({stage, "", true});
    }

    if (!out.model.empty()) {
        const std::vector<Eigen::Vector2d> points = out.points();
        report.log_likelihood =
            log_likelihood(out.samples.points, points, likelihood_options(options)).value;
        report.squared_error = squared_error(out.samples.points, points);
        if (const auto free_space = free_space_options(options)) {
            try {
                report.free_space = learn_free_space(log, points, *free_space);
            } catch (const MemoryBudgetError& e) {
                throw OptionError("memory_budget_mb", std::string(e.what()) + "; raise it");
            } catch (const std::length_error& e) {
                throw OptionError("free_space_resolution", e.what());
            }
            if (progress) progress({"free space", "", true});
        }
    }
    report.seconds = seconds_since(start);
    return out;
}

}  // namespace samplemap
