// Writing a map's points in the formats read_point_file() reads back (point_file_reader.h).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "samplemap/types.h"

namespace samplemap {

/// Binary little-endian PLY: double x, y, z (= 0); uint scan, beam, sample: each map point with
/// the sample it is.
std::string ply_bytes(const SampleSet& samples, const Model& model);

/// "x y" per line, every coordinate with 17 significant digits, so it reads back to the bit.
std::string xy_text(const std::vector<Eigen::Vector2d>& points);

}  // namespace samplemap
