#include "map_exports.h"

#include <stdexcept>

#include "samplemap/io/point_file_writer.h"
#include "samplemap/mrpt/occupancy_grid.h"
#include "samplemap/mrpt/scene_export.h"
#include "samplemap/output/map_picture.h"

namespace rawlog_reducer {

std::string map_figure(const samplemap::SampleSet& samples, const samplemap::Model& model,
                       samplemap::FigureFormat format) {
    samplemap::MapPictureOptions options;
    options.format = format;
    return samplemap::map_picture(samples.points, samplemap::model_points(samples.points, model),
                                  options);
}

const std::vector<std::string>& export_format_list() {
    static const std::vector<std::string> formats = {"ply", "txt",     "png",    "svg",
                                                     "pdf", "3dscene", "gridmap"};
    return formats;
}

std::string export_formats() {
    return "ply (binary; x, y, z, scan, beam, sample), txt (x y), png, svg or pdf (the map "
           "over all samples, with axes in metres and a scale bar), and 3dscene (OUT.3Dscene, "
           "an mrpt::opengl scene for SceneViewer3D), and gridmap (OUT.gridmap.gz, an MRPT "
           "COccupancyGridMap2D of the map and its free space at the free space's resolution)";
}

std::string export_extension(const std::string& format) {
    if (format == "3dscene") return "3Dscene";
    if (format == "gridmap") return "gridmap.gz";
    return format;
}

std::string export_bytes(const std::string& format, const samplemap::LearnedMap& learned,
                         const ExportOptions& options) {
    const samplemap::SampleSet& samples = learned.samples;
    const samplemap::Model& model = learned.model;
    if (format == "ply") return samplemap::ply_bytes(samples, model);
    if (format == "txt") return samplemap::xy_text(samplemap::model_points(samples.points, model));
    if (format == "3dscene") {
        samplemap::mrpt_adapter::SceneOptions scene;
        scene.likelihood_field = options.scene_likelihood;
        return samplemap::mrpt_adapter::scene_file_bytes(
            samplemap::model_points(samples.points, model), scene);
    }
    if (format == "gridmap") {
        const auto& free_space = learned.report.free_space;
        if (!free_space) throw std::invalid_argument("--export gridmap needs the free space");
        return samplemap::mrpt_adapter::gridmap_file_bytes(samplemap::mrpt_adapter::occupancy_grid(
            learned.points(), *free_space, free_space->frame().resolution));
    }
    if (const auto figure = samplemap::parse_figure_format(format))
        return map_figure(samples, model, *figure);
    throw std::invalid_argument("unknown export format " + format);
}

}  // namespace rawlog_reducer
