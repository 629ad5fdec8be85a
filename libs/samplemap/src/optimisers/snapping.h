// Back from means to samples: the last step of k-means and fuzzy k-means (Alg. 4.1 lines
// 16-19, Alg. 4.2 lines 23-26), so the optimised map is again a subset of the data.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "samplemap/types.h"

namespace samplemap {

/// Replaces each mean, in order, by its nearest sample — or, when that sample is already
/// taken by an earlier mean, by the nearest free one (the lowest index among equally near),
/// so the k indices are distinct, as a map must be. Throws std::invalid_argument when there
/// are more means than samples.
Model snap_to_distinct_samples(const std::vector<Eigen::Vector2d>& samples,
                               const std::vector<Eigen::Vector2d>& means);

}  // namespace samplemap
