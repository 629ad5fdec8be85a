// A minimal PNG encoder (8-bit RGB), so maps can be looked at without an imaging library.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace samplemap {

/// An 8-bit RGB raster, row 0 at the top.
struct RgbImage {
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgb;  ///< width · height · 3 bytes, row-major

    RgbImage(int w, int h, std::uint8_t r, std::uint8_t g, std::uint8_t b);
    void set(int x, int y, std::uint8_t r, std::uint8_t g, std::uint8_t b);  ///< clipped
};

/// The PNG file bytes of the image (zlib-compressed, no filtering).
std::string encode_png(const RgbImage& image);

}  // namespace samplemap
