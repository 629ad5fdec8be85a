// Reading back the figures samplemap writes: PNG pixels (through cairo) and SVG elements
// (through expat), so tests check what a viewer would see rather than bytes.
#pragma once

#include <cairo.h>
#include <expat.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include "samplemap/output/figure.h"

namespace samplemap::test {

/// The pixels of a PNG, row 0 at the top; width 0 when the bytes are not a PNG.
struct Pixels {
    int width = 0, height = 0;
    std::vector<Rgb> rgb;

    Rgb at(int x, int y) const { return rgb[static_cast<std::size_t>(y) * width + x]; }
};

inline bool near(Rgb a, Rgb b, int tolerance = 24) {
    return std::abs(a.r - b.r) <= tolerance && std::abs(a.g - b.g) <= tolerance &&
           std::abs(a.b - b.b) <= tolerance;
}

inline Pixels decode_png(const std::string& png) {
    struct Reader {
        const std::string& bytes;
        std::size_t at = 0;
    } reader{png};
    const auto read = [](void* closure, unsigned char* data, unsigned int length) {
        Reader& r = *static_cast<Reader*>(closure);
        if (r.bytes.size() - r.at < length) return CAIRO_STATUS_READ_ERROR;
        std::memcpy(data, r.bytes.data() + r.at, length);
        r.at += length;
        return CAIRO_STATUS_SUCCESS;
    };
    cairo_surface_t* image = cairo_image_surface_create_from_png_stream(read, &reader);
    Pixels p;
    if (cairo_surface_status(image) == CAIRO_STATUS_SUCCESS) {
        cairo_surface_flush(image);
        p.width = cairo_image_surface_get_width(image);
        p.height = cairo_image_surface_get_height(image);
        const unsigned char* data = cairo_image_surface_get_data(image);
        const int stride = cairo_image_surface_get_stride(image);
        for (int y = 0; y < p.height; ++y)
            for (int x = 0; x < p.width; ++x) {
                std::uint32_t v;  // native-endian 0xAARRGGBB (opaque: no premultiplying)
                std::memcpy(&v, data + static_cast<std::size_t>(y) * stride + 4 * x, 4);
                p.rgb.push_back({static_cast<std::uint8_t>(v >> 16),
                                 static_cast<std::uint8_t>(v >> 8), static_cast<std::uint8_t>(v)});
            }
    }
    cairo_surface_destroy(image);
    return p;
}

/// What an SVG holds, read by expat: whether it parsed, its root, and per fill colour how many
/// <path> elements outside <defs> (i.e. drawn, not glyph outlines) are filled with it.
struct SvgContents {
    bool parsed = false;
    std::string root;
    std::vector<std::pair<Rgb, int>> path_fills;
    int images = 0;  ///< <image> elements, defined or drawn
    /// Every drawn <path>: its fill and stroke colours ("" when none) and its points (the
    /// coordinates of its d attribute, in pairs), `closed` when it has a Z.
    struct Path {
        std::string fill, stroke;
        std::vector<std::pair<double, double>> points;
        bool closed = false;
    };
    std::vector<Path> paths;

    int paths_filled_with(Rgb colour) const {
        for (const auto& [c, n] : path_fills)
            if (c == colour) return n;
        return 0;
    }
};

/// "rgb(7.843137%,7.843137%,62.745098%)", "rgb(20,20,160)" or "#1414a0"; false otherwise.
inline bool parse_svg_colour(std::string text, Rgb& out) {
    text.erase(std::remove(text.begin(), text.end(), ' '), text.end());
    double v[3];
    if (text.size() == 7 && text[0] == '#') {
        unsigned r, g, b;
        if (std::sscanf(text.c_str(), "#%2x%2x%2x", &r, &g, &b) != 3) return false;
        out = {std::uint8_t(r), std::uint8_t(g), std::uint8_t(b)};
        return true;
    }
    const bool percent = text.find('%') != std::string::npos;
    if (percent ? std::sscanf(text.c_str(), "rgb(%lf%%,%lf%%,%lf%%)", &v[0], &v[1], &v[2]) != 3
                : std::sscanf(text.c_str(), "rgb(%lf,%lf,%lf)", &v[0], &v[1], &v[2]) != 3)
        return false;
    const auto channel = [&](double x) {
        return static_cast<std::uint8_t>(std::lround(percent ? x * 2.55 : x));
    };
    out = {channel(v[0]), channel(v[1]), channel(v[2])};
    return true;
}

inline SvgContents read_svg(const std::string& svg) {
    struct State {
        SvgContents contents;
        int defs_depth = 0;
    } state;
    XML_Parser parser = XML_ParserCreate(nullptr);
    XML_SetUserData(parser, &state);
    XML_SetElementHandler(
        parser,
        [](void* data, const XML_Char* name, const XML_Char** attributes) {
            State& s = *static_cast<State*>(data);
            if (s.contents.root.empty()) s.contents.root = name;
            const std::string element = name;
            if (element == "defs" || s.defs_depth > 0) ++s.defs_depth;
            if (element == "image") ++s.contents.images;
            if (element != "path" || s.defs_depth > 0) return;
            std::string fill, stroke, d;
            const auto style_value = [](const std::string& style, const std::string& name) {
                std::string found;
                for (std::size_t at = style.find(name + ":"); at != std::string::npos;
                     at = style.find(name + ":", at + 1))
                    if (at == 0 || style[at - 1] == ';' || style[at - 1] == ' ')
                        found = style.substr(at + name.size() + 1,
                                             style.find(';', at) - at - name.size() - 1);
                return found;
            };
            for (int i = 0; attributes[i]; i += 2) {
                const std::string key = attributes[i], value = attributes[i + 1];
                if (key == "fill") fill = value;
                if (key == "stroke") stroke = value;
                if (key == "d") d = value;
                if (key == "style") {
                    if (!style_value(value, "fill").empty()) fill = style_value(value, "fill");
                    if (!style_value(value, "stroke").empty())
                        stroke = style_value(value, "stroke");
                }
            }
            SvgContents::Path path;
            path.fill = fill == "none" ? "" : fill;
            path.stroke = stroke == "none" ? "" : stroke;
            path.closed = d.find('Z') != std::string::npos || d.find('z') != std::string::npos;
            for (char& c : d)
                if (std::isalpha(static_cast<unsigned char>(c)) || c == ',') c = ' ';
            std::istringstream numbers(d);
            double x, y;
            while (numbers >> x >> y)
                path.points.emplace_back(x, y);
            s.contents.paths.push_back(path);
            Rgb colour;
            if (!parse_svg_colour(fill, colour)) return;
            for (auto& [c, n] : s.contents.path_fills)
                if (c == colour) {
                    ++n;
                    return;
                }
            s.contents.path_fills.push_back({colour, 1});
        },
        [](void* data, const XML_Char*) {
            State& s = *static_cast<State*>(data);
            if (s.defs_depth > 0) --s.defs_depth;
        });
    state.contents.parsed =
        XML_Parse(parser, svg.data(), static_cast<int>(svg.size()), 1) == XML_STATUS_OK;
    XML_ParserFree(parser);
    return state.contents;
}

}  // namespace samplemap::test
