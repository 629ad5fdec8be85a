#include "samplemap/reducers/reduce.h"

#include <stdexcept>

#include "enum_names.h"
#include "reducers/farthest_point_sampling.h"
#include "reducers/grid_sampling.h"
#include "reducers/incremental_clustering.h"
#include "reducers/occupancy_grid_sampling.h"
#include "reducers/size_targeting.h"

namespace samplemap {
namespace {

constexpr detail::EnumName<ReduceMethod> kMethodNames[] = {
    {ReduceMethod::GridSampling, "gbs"},
    {ReduceMethod::OccupancyGridSampling, "ogs"},
    {ReduceMethod::IncrementalClustering, "ic"},
    {ReduceMethod::FarthestPoint, "fps"}};

// The reducer as a function of its one size-controlling parameter.
Model run_with_parameter(const ScanLog& log, const SampleSet& samples, const ReduceOptions& o,
                         double parameter) {
    switch (o.method) {
        case ReduceMethod::GridSampling: {
            GridFrame frame = o.frame;
            frame.resolution = parameter;
            return grid_sampling(samples.points, frame, o.memory);
        }
        case ReduceMethod::OccupancyGridSampling: {
            OccupancyGridSamplingOptions ogs;
            ogs.frame = o.frame;
            ogs.frame.resolution = parameter;
            ogs.threshold = o.threshold;
            ogs.ranges = o.ranges;
            ogs.memory = o.memory;
            return occupancy_grid_sampling(log, samples, ogs);
        }
        case ReduceMethod::IncrementalClustering: {
            IncrementalClusteringOptions ic;
            ic.radius = parameter;
            ic.seed = o.seed;
            ic.memory = o.memory;
            return incremental_clustering(samples.points, ic).seeds;
        }
        case ReduceMethod::FarthestPoint:
            break;
    }
    throw std::logic_error("run_with_parameter: farthest-point sampling takes a size");
}

}  // namespace

std::optional<ReduceMethod> parse_reduce_method(const std::string& name) {
    return detail::enum_from_name(kMethodNames, name);
}

const char* reduce_method_name(ReduceMethod method) {
    return detail::name_of(kMethodNames, method);
}

Reduction reduce(const ScanLog& log, const SampleSet& samples, const ReduceOptions& options) {
    if (options.size && *options.size > samples.size())
        throw std::invalid_argument("asked for " + std::to_string(*options.size) +
                                    " samples but the data has only " +
                                    std::to_string(samples.size()));
    Reduction result;
    if (options.method == ReduceMethod::FarthestPoint) {
        if (!options.size) throw std::invalid_argument("farthest-point sampling needs a size");
        FarthestPointOptions fps;
        fps.size = *options.size;
        fps.seed = options.seed;
        result.model = farthest_point_sampling(samples.points, fps).order;
        return result;
    }
    const double given = options.method == ReduceMethod::IncrementalClustering
                             ? options.radius
                             : options.frame.resolution;
    if (!options.size) {
        result.model = run_with_parameter(log, samples, options, given);
        result.parameter = given;
        return result;
    }
    SizeSearchOptions search;
    search.initial = given;
    search.progress = options.progress;
    const SizeSearchResult found = search_parameter_for_size(
        [&](double p) { return run_with_parameter(log, samples, options, p).size(); },
        *options.size, search);
    result.model = run_with_parameter(log, samples, options, found.parameter);
    result.parameter = found.parameter;
    result.evaluations = found.evaluations + 1;
    return result;
}

}  // namespace samplemap
