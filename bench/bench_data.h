// The real log the benchmarks run on, read once per process: intel (n = 155,648), from
// $SAMPLEMAP_DATA_DIR or ../shared/datasets (run from the repository root, as bench/run does).
#pragma once

#include <cstdlib>
#include <map>
#include <string>
#include <vector>

#include "optimisers/snapping.h"
#include "samplemap/geometry/projection.h"
#include "samplemap/learning/stage_options.h"
#include "samplemap/mrpt/log_reader.h"
#include "samplemap/reducers/reduce.h"

namespace samplemap::bench {

inline std::string carmen_log_path(const std::string& name) {
    const char* dir = std::getenv("SAMPLEMAP_DATA_DIR");
    return std::string(dir ? dir : "../shared/datasets") + "/carmen/" + name + "-corrected.log.gz";
}

inline const ScanLog& intel_log() {
    static const ScanLog log = mrpt_adapter::read_log(carmen_log_path("intel"));
    return log;
}

inline const SampleSet& intel_samples() {
    static const SampleSet samples = project(intel_log(), projection_options(LearningOptions{}));
    return samples;
}

/// The points of intel's grid-sampling model (the default reducer) of (nearly) k samples: the
/// thesis's usual start.
inline const std::vector<Eigen::Vector2d>& intel_grid_model(std::size_t k) {
    static std::map<std::size_t, std::vector<Eigen::Vector2d>> cache;
    auto it = cache.find(k);
    if (it == cache.end()) {
        LearningOptions learning;
        learning.size = std::to_string(k);
        const Model model =
            reduce(intel_log(), intel_samples(), reduce_options(learning, intel_samples().points))
                .model;
        it = cache.emplace(k, model_points(intel_samples().points, model)).first;
    }
    return it->second;
}

}  // namespace samplemap::bench
