// A 5×7 pixel font for chart labels (internal to the library).
#pragma once

#include <cstdint>
#include <string>

#include "samplemap/output/png_writer.h"

namespace samplemap {

struct Rgb {
    std::uint8_t r = 0, g = 0, b = 0;
};

/// Glyphs are 5 pixels wide with 1 pixel between them, 7 pixels tall, times `scale`.
constexpr int kGlyphWidth = 5, kGlyphHeight = 7, kGlyphAdvance = 6;

/// Draws `text` with its top-left corner at (x, y); lower case prints as capitals, and a
/// character the font lacks as a box. `vertical` turns the text a quarter counter-clockwise
/// (reading upwards, for a y-axis label), (x, y) then being its bottom-left corner.
void draw_text(RgbImage& image, int x, int y, const std::string& text, Rgb colour, int scale = 1,
               bool vertical = false);

inline int text_width(const std::string& text, int scale = 1) {
    return text.empty() ? 0 : (static_cast<int>(text.size()) * kGlyphAdvance - 1) * scale;
}

}  // namespace samplemap
