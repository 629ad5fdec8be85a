// The exports `reduce` writes beside the map: PLY, text (samplemap/io/point_file_writer.h), a
// picture (PNG, SVG or PDF), an mrpt::opengl scene and an MRPT occupancy grid.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "samplemap/learning/learn.h"
#include "samplemap/output/figure.h"
#include "samplemap/types.h"

namespace rawlog_reducer {

/// A top-down picture in `format`: every sample in light grey, the map's samples as dark dots,
/// north up, with axes in metres and a scale bar (samplemap::map_picture).
std::string map_figure(const samplemap::SampleSet& samples, const samplemap::Model& model,
                       samplemap::FigureFormat format);

struct ExportOptions {
    /// 3dscene: also the likelihood field as a height map (SceneOptions::likelihood_field).
    bool scene_likelihood = false;
};

/// The formats --export knows: ply, txt, the picture's formats, 3dscene and gridmap.
const std::vector<std::string>& export_format_list();
/// The same as one phrase for help texts.
std::string export_formats();
/// The file name extension of `format`: the format itself, but "3Dscene" for 3dscene (the
/// extension SceneViewer3D looks for) and "gridmap.gz" for gridmap (MRPT's apps' name).
std::string export_extension(const std::string& format);
/// The bytes of the map in `format`, one of export_format_list(). gridmap needs the learned
/// free space (std::invalid_argument otherwise) and is drawn at its resolution.
std::string export_bytes(const std::string& format, const samplemap::LearnedMap& learned,
                         const ExportOptions& options = {});

}  // namespace rawlog_reducer
