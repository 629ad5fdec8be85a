// The file formats pictures and charts are written in; one drawing serves all three.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace samplemap {

/// PNG is a raster sized in pixels; SVG and PDF are vector pages sized in points (1/72 inch).
enum class FigureFormat { Png, Svg, Pdf };

/// "png", "svg" or "pdf" (lower case, as file extensions are); nullopt for anything else.
std::optional<FigureFormat> parse_figure_format(const std::string& name);

/// "png", "svg" or "pdf": the format's name and file extension.
const char* figure_format_name(FigureFormat format);

/// An 8-bit sRGB colour.
struct Rgb {
    std::uint8_t r = 0, g = 0, b = 0;
};

inline bool operator==(Rgb a, Rgb b) {
    return a.r == b.r && a.g == b.g && a.b == b.b;
}
inline bool operator!=(Rgb a, Rgb b) {
    return !(a == b);
}

}  // namespace samplemap
