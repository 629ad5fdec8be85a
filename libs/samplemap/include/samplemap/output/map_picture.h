// A top-down picture of a map over its data, for looking at maps without other tools.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace samplemap {

/// PNG bytes: the `background` points (e.g. all samples) in light grey, the `map` points as
/// dark 3×3 dots, north up, framed on the union of both; at most `max_side` pixels along the
/// longer side.
std::string map_picture_png(const std::vector<Eigen::Vector2d>& background,
                            const std::vector<Eigen::Vector2d>& map, int max_side = 2048);

}  // namespace samplemap
