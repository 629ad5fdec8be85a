// The exports `reduce` writes beside the map: PLY, text and a PNG picture.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "samplemap/types.h"

namespace rawlog_reducer {

/// Binary little-endian PLY: double x, y, z (= 0); uint scan, beam, sample.
std::string ply_bytes(const samplemap::SampleSet& samples, const samplemap::Model& model);

/// "x y" per line.
std::string xy_text(const samplemap::SampleSet& samples, const samplemap::Model& model);

/// A top-down picture: every sample in light grey, the map's samples as dark dots, north up;
/// at most `max_side` pixels along the longer side.
std::string map_png(const samplemap::SampleSet& samples, const samplemap::Model& model,
                    int max_side = 2048);

/// The formats --export knows ("ply", "txt", "png").
const std::vector<std::string>& export_format_list();
/// The same as one phrase for help texts.
std::string export_formats();
/// The bytes of the map in `format`, one of export_format_list().
std::string export_bytes(const std::string& format, const samplemap::SampleSet& samples,
                         const samplemap::Model& model);

}  // namespace rawlog_reducer
