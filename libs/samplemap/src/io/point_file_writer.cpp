#include "samplemap/io/point_file_writer.h"

#include <cstdint>
#include <cstdio>
#include <cstring>

namespace samplemap {
namespace {

template <class T>
void append_binary(std::string& out, T value) {
    char bytes[sizeof(T)];
    std::memcpy(bytes, &value, sizeof(T));  // x86-64 and every platform MRPT runs on: little-endian
    out.append(bytes, sizeof(T));
}

}  // namespace

std::string ply_bytes(const SampleSet& samples, const Model& model) {
    std::string out = "ply\nformat binary_little_endian 1.0\ncomment samplemap map points\n";
    out += "element vertex " + std::to_string(model.size()) + "\n";
    out +=
        "property double x\nproperty double y\nproperty double z\n"
        "property uint scan\nproperty uint beam\nproperty uint sample\nend_header\n";
    for (SampleIndex i : model) {
        append_binary(out, samples.points[i].x());
        append_binary(out, samples.points[i].y());
        append_binary(out, 0.0);
        append_binary(out, samples.origins[i].scan);
        append_binary(out, samples.origins[i].beam);
        append_binary(out, static_cast<std::uint32_t>(i));
    }
    return out;
}

std::string xy_text(const std::vector<Eigen::Vector2d>& points) {
    std::string out;
    char line[64];
    for (const Eigen::Vector2d& p : points) {
        const int n = std::snprintf(line, sizeof line, "%.17g %.17g\n", p.x(), p.y());
        out.append(line, static_cast<std::size_t>(n));
    }
    return out;
}

}  // namespace samplemap
