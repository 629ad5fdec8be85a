// One entry point for the four reducers of Chapter 3, with size targeting.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "samplemap/defaults.h"
#include "samplemap/geometry/grid_frame.h"
#include "samplemap/geometry/memory_budget.h"
#include "samplemap/geometry/projection.h"
#include "samplemap/types.h"

namespace samplemap {

enum class ReduceMethod {
    GridSampling,
    OccupancyGridSampling,
    IncrementalClustering,
    FarthestPoint
};

/// "gbs", "ogs", "ic", "fps" (the names the command line uses); nullopt for anything else.
std::optional<ReduceMethod> parse_reduce_method(const std::string& name);
const char* reduce_method_name(ReduceMethod method);

struct ReduceOptions {
    ReduceMethod method = ReduceMethod::GridSampling;
    GridFrame frame;                         ///< gbs, ogs: cell size and grid origin
    double radius = defaults::radius;        ///< ic: r_max
    double threshold = defaults::threshold;  ///< ogs: ψ
    std::uint64_t seed = 0;                  ///< ic, fps: chooses the first sample
    ProjectionOptions ranges;                ///< ogs: the range filter the samples were made with
    MemoryBudget memory;                     ///< gbs, ogs, ic: for their cell grids
    /// The wanted number of samples: fps takes it directly (and needs it); gbs, ogs and ic
    /// search their resolution or radius for it.
    std::optional<std::size_t> size;
    std::function<void(int, double, std::size_t)> progress;  ///< per size-search evaluation
};

struct Reduction {
    Model model;
    /// The resolution (gbs, ogs) or radius (ic) used — found by the search when a size was
    /// asked for; 0 for fps.
    double parameter = 0.0;
    int evaluations = 1;  ///< reducer runs
};

/// Runs the chosen reducer on `samples` (= project(log, options.ranges)); `log` is only read
/// by occupancy grid sampling. Throws std::invalid_argument for impossible options and
/// MemoryBudgetError for a grid beyond options.memory.
Reduction reduce(const ScanLog& log, const SampleSet& samples, const ReduceOptions& options);

}  // namespace samplemap
