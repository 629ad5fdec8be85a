// A top-down picture of a map over its data, for looking at maps without other tools.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "samplemap/output/figure.h"

namespace samplemap {

/// The colour of the map's points, and of nothing else in a map picture.
inline constexpr Rgb kMapPointColour{20, 20, 160};

struct MapPictureOptions {
    FigureFormat format = FigureFormat::Png;
    int png_long_side = 2048;            ///< PNG: pixels along the picture's longer side
    double vector_long_side_mm = 297.0;  ///< SVG, PDF: the longer side (297 mm: A4's)
};

/// The file bytes of a picture of `map` over `background` (e.g. all samples): the background
/// in light grey, the map's points as dark dots, north up, equal aspect, framed on the union
/// of both, with axes in metres, a scale bar and a cross at the origin when it is in view.
/// The picture's longer side is exactly the size the options ask for.
///
/// In SVG each map point is one <path> element filled with kMapPointColour (cairo writes it
/// as rgb(7.843137%, 7.843137%, 62.745098%), in a style or a fill attribute), so counting
/// those elements counts the map's points; the background is one embedded <image> and
/// the labels are glyphs (<use> of <symbol>s), none of them in that colour.
///
/// Non-finite points are left out; with no point left the frame is [-1, 1]² m. A single point
/// or coincident points are shown in 1 m around them. Throws std::invalid_argument for a
/// coordinate beyond ±1e9 m or a PNG side outside [200, 16384] pixels, a vector side outside
/// [50, 5000] mm.
std::string map_picture(const std::vector<Eigen::Vector2d>& background,
                        const std::vector<Eigen::Vector2d>& map,
                        const MapPictureOptions& options = {});

/// The longest of 1, 2 and 5 × 10^k metres that is at most `max_length` (> 0, finite); the
/// scale bar's length.
double scale_bar_length(double max_length);

}  // namespace samplemap
