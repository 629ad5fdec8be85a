// Farthest-point sampling (thesis Sec. 3.3, Alg. 3.4).
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "samplemap/types.h"

namespace samplemap {

struct FarthestPointOptions {
    std::size_t size = 0;  ///< k, the number of samples to select (at most the data's size)
    /// The first sample; when absent, one drawn uniformly with `seed` (Alg. 3.4, line 1).
    std::int64_t first = -1;
    std::uint64_t seed = 0;
    /// Side of the bucket grid, metres; 0 picks one from the data's extent and size. Affects
    /// speed only, never the result.
    double cell_size = 0.0;
    /// Also record E(D|X) (Eq. 2.8) after every addition: the error curve of Sec. 2.2 from one
    /// run, accumulated from the distances that shrink (so exact up to rounding).
    bool record_squared_error = false;
    /// With record_squared_error: asked after each E is recorded, with the curve so far; true
    /// ends the run there (a size search that knows no later model can win).
    std::function<bool(const std::vector<double>& squared_error)> stop;
};

struct FarthestPointResult {
    Model order;  ///< selected samples, in the order they were added
    /// Squared distance of each selected sample to the model before it was added (∞ for the
    /// first): the farthest-point radius, non-increasing.
    std::vector<double> squared_radius;
    /// With record_squared_error: squared_error[m] = E of the first m + 1 selected samples.
    std::vector<double> squared_error;
};

/// Exactly the sequence of the naive O(nk) loop of Alg. 3.4: each step adds the sample with the
/// largest squared distance to its nearest model sample, the lowest index among equal ones,
/// never one already selected. Buckets with a per-bucket maximum and a tournament tree over
/// buckets mean a step only rescans the buckets whose samples can get closer to the new point.
/// Throws std::invalid_argument when size exceeds the data or `first` is out of range.
FarthestPointResult farthest_point_sampling(const std::vector<Eigen::Vector2d>& points,
                                            const FarthestPointOptions& options);

}  // namespace samplemap
