// k-means (thesis Sec. 4.1.1, Alg. 4.1): the hard-assignment approximation of maximum
// likelihood, Eq. 4.16-4.17.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include <Eigen/Core>

namespace samplemap {

struct KMeansOptions {
    int max_iterations = 10000;  ///< a safety net; Lloyd's iteration always converges
    int threads = 0;             ///< 0 = all hardware threads; results identical for any value
    /// Called after each iteration with (iteration, assignments changed).
    std::function<void(int, std::size_t)> progress;
};

struct KMeansResult {
    std::vector<Eigen::Vector2d> means;     ///< not snapped to samples (see snapping.h)
    std::vector<std::uint32_t> assignment;  ///< per sample, its nearest mean
    int iterations = 0;                     ///< mean updates until no assignment changed
};

/// Lloyd's algorithm from the given means until no assignment changes: each sample goes to its
/// nearest mean (the lowest index among equally near ones), each mean moves to the centroid of
/// its samples, and a mean without samples keeps its place. Exactly the result of the plain
/// loop; Hamerly's bounds skip the samples whose nearest mean cannot have changed and a grid
/// over the means answers the rest. Throws std::invalid_argument for an empty model.
KMeansResult kmeans(const std::vector<Eigen::Vector2d>& data, std::vector<Eigen::Vector2d> means,
                    const KMeansOptions& options = {});

}  // namespace samplemap
