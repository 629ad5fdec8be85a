#include "map_exports.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "printf_text.h"
#include "samplemap/mrpt/scene_export.h"
#include "samplemap/output/map_picture.h"

namespace rawlog_reducer {
namespace {

template <class T>
void append_binary(std::string& out, T value) {
    char bytes[sizeof(T)];
    std::memcpy(bytes, &value, sizeof(T));  // x86-64 and every platform MRPT runs on: little-endian
    out.append(bytes, sizeof(T));
}

}  // namespace

std::string ply_bytes(const samplemap::SampleSet& samples, const samplemap::Model& model) {
    std::string out = "ply\nformat binary_little_endian 1.0\ncomment samplemap map points\n";
    out += format("element vertex %zu\n", model.size());
    out +=
        "property double x\nproperty double y\nproperty double z\n"
        "property uint scan\nproperty uint beam\nproperty uint sample\nend_header\n";
    for (samplemap::SampleIndex i : model) {
        append_binary(out, samples.points[i].x());
        append_binary(out, samples.points[i].y());
        append_binary(out, 0.0);
        append_binary(out, samples.origins[i].scan);
        append_binary(out, samples.origins[i].beam);
        append_binary(out, static_cast<std::uint32_t>(i));
    }
    return out;
}

std::string xy_text(const samplemap::SampleSet& samples, const samplemap::Model& model) {
    std::string out;
    for (samplemap::SampleIndex i : model)
        out += format("%.17g %.17g\n", samples.points[i].x(), samples.points[i].y());
    return out;
}

std::string map_figure(const samplemap::SampleSet& samples, const samplemap::Model& model,
                       samplemap::FigureFormat format) {
    samplemap::MapPictureOptions options;
    options.format = format;
    return samplemap::map_picture(samples.points, samplemap::model_points(samples.points, model),
                                  options);
}

const std::vector<std::string>& export_format_list() {
    static const std::vector<std::string> formats = {"ply", "txt", "png", "svg", "pdf", "3dscene"};
    return formats;
}

std::string export_formats() {
    return "ply (binary; x, y, z, scan, beam, sample), txt (x y), png, svg or pdf (the map "
           "over all samples, with axes in metres and a scale bar), and 3dscene (OUT.3Dscene, "
           "an mrpt::opengl scene for SceneViewer3D)";
}

std::string export_extension(const std::string& format) {
    return format == "3dscene" ? "3Dscene" : format;
}

std::string export_bytes(const std::string& format, const samplemap::SampleSet& samples,
                         const samplemap::Model& model, const ExportOptions& options) {
    if (format == "ply") return ply_bytes(samples, model);
    if (format == "txt") return xy_text(samples, model);
    if (format == "3dscene") {
        samplemap::mrpt_adapter::SceneOptions scene;
        scene.likelihood_field = options.scene_likelihood;
        return samplemap::mrpt_adapter::scene_file_bytes(
            samplemap::model_points(samples.points, model), scene);
    }
    if (const auto figure = samplemap::parse_figure_format(format))
        return map_figure(samples, model, *figure);
    throw std::invalid_argument("unknown export format " + format);
}

}  // namespace rawlog_reducer
