// The files `reduce` writes: the map itself and its exports (PLY, text, PNG picture).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "samplemap/types.h"

namespace rawlog_reducer {

/// What produced a map, recorded in its file.
struct MapProvenance {
    std::string source;  ///< input log
    std::string method;  ///< gbs, ogs, ic, fps
    double max_range = 10.0;
    /// The reducer's settings as written: e.g. {"resolution", "0.05"}, {"origin", "0 0"}.
    std::vector<std::pair<std::string, std::string>> parameters;
};

/// The .samplemap text format (version 1): '#' comment lines, then "key value" header lines
/// (format, source, source_samples, method, max_range, the reducer's parameters, points), then
/// one line per map point: x y scan beam sample, where sample is the point's index in the
/// source's sample set.
std::string samplemap_text(const samplemap::SampleSet& samples, const samplemap::Model& model,
                           const MapProvenance& provenance);

/// Binary little-endian PLY: double x, y, z (= 0); uint scan, beam, sample.
std::string ply_bytes(const samplemap::SampleSet& samples, const samplemap::Model& model);

/// "x y" per line.
std::string xy_text(const samplemap::SampleSet& samples, const samplemap::Model& model);

/// A top-down picture: every sample in light grey, the map's samples as dark dots, north up;
/// at most `max_side` pixels along the longer side.
std::string map_png(const samplemap::SampleSet& samples, const samplemap::Model& model,
                    int max_side = 2048);

}  // namespace rawlog_reducer
