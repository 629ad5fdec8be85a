// Adding points to a set of distinct points: a learned map is a subset X of the samples D
// (Ch. 3), distinct samples, so a point equal to one the set holds adds nothing to it.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

namespace samplemap {

/// Appends to `held`, in their order, the points of `candidates` that equal (coordinate by
/// coordinate, as doubles: 0 and -0 are equal) no point of `held` nor an earlier candidate;
/// returns how many were appended. The points must be finite.
std::size_t append_new_points(std::vector<Eigen::Vector2d>& held,
                              const std::vector<Eigen::Vector2d>& candidates);

}  // namespace samplemap
