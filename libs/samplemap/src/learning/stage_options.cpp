#include "samplemap/learning/stage_options.h"

#include <stdexcept>
#include <string>

#include "reducers/size_targeting.h"
#include "samplemap/evaluation/model_size.h"

namespace samplemap {

MemoryBudget memory_budget(const LearningOptions& options) {
    return MemoryBudget::mebibytes(options.memory_budget_mb);
}

ProjectionOptions projection_options(const LearningOptions& options) {
    ProjectionOptions p;
    p.min_range = 0.0;
    p.max_range = options.max_range;
    return p;
}

std::optional<std::size_t> target_size(const LearningOptions& options,
                                       const std::vector<Eigen::Vector2d>& points) {
    if (options.size.empty()) return std::nullopt;
    if (options.size == defaults::auto_size) {
        if (points.empty()) throw OptionError("size", "auto needs samples; the data has none");
        return auto_map_size(points, options.seed);
    }
    const std::size_t samples = points.size();
    const std::optional<std::size_t> size = parse_map_size(options.size, samples);
    if (!size) validate(options);  // refuses the text in the option table's words
    if (!size) throw std::logic_error("target_size: a size validate() accepts but cannot parse");
    if (*size > samples)
        throw OptionError("size", "asks for " + std::to_string(*size) +
                                      " samples but the data has only " + std::to_string(samples));
    return size;
}

ReduceOptions reduce_options(const LearningOptions& options,
                             const std::vector<Eigen::Vector2d>& samples) {
    if (!options.reducer)
        throw std::invalid_argument("reduce_options: reducer none keeps every sample");
    ReduceOptions r;
    r.method = *options.reducer;
    r.frame.resolution = options.resolution;
    r.frame.origin = options.origin;
    r.radius = options.radius;
    r.threshold = options.threshold;
    r.seed = options.seed;
    r.ranges = projection_options(options);
    r.memory = memory_budget(options);
    r.size = target_size(options, samples);
    return r;
}

KMeansOptions kmeans_options(const LearningOptions& options) {
    KMeansOptions k;
    k.threads = options.threads;
    return k;
}

FuzzyKMeansOptions fuzzy_kmeans_options(const LearningOptions& options) {
    FuzzyKMeansOptions f;
    f.sigma = options.sigma;
    f.epsilon = options.epsilon;
    f.rule = options.fuzzy_rule;
    f.acceleration = options.fuzzy_acceleration;
    f.iterations = options.fuzzy_iterations;
    f.threads = options.threads;
    return f;
}

AnnealingOptions annealing_options(const LearningOptions& options) {
    AnnealingOptions a;
    a.sigma = options.sigma;
    a.cooling = options.sa_cooling;
    a.steps = options.sa_steps;
    a.final_temperature = options.sa_final_temperature;
    a.acceptance = options.sa_acceptance;
    a.proposal = options.sa_proposal;
    a.iterations = options.sa_iterations;
    a.seconds = options.sa_seconds;
    a.seed = options.seed;
    a.memory = memory_budget(options);
    return a;
}

LikelihoodOptions likelihood_options(const LearningOptions& options) {
    LikelihoodOptions l;
    l.sigma = options.sigma;
    l.threads = options.threads;
    return l;
}

OptimiseOptions optimise_options(const LearningOptions& options) {
    OptimiseOptions o;
    o.kmeans = kmeans_options(options);
    o.fuzzy = fuzzy_kmeans_options(options);
    o.annealing = annealing_options(options);
    o.likelihood = likelihood_options(options);
    return o;
}

std::optional<FreeSpaceOptions> free_space_options(const LearningOptions& options) {
    if (!options.free_space) return std::nullopt;
    FreeSpaceOptions f;
    f.resolution = options.free_space_resolution;
    f.ranges = projection_options(options);
    f.memory = memory_budget(options);
    return f;
}

}  // namespace samplemap
