// Line charts (axes, ticks, labels, a legend, marked points, linear or logarithmic axes), so
// curves such as BIC_E(k) (Fig. 2.7) or memory against resolution (Fig. 5.15) can be looked
// at without a plotting program.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "samplemap/output/figure.h"

namespace samplemap {

struct ChartSeries {
    std::string label;  ///< shown in the legend
    /// Joined in order; a non-finite point, or one at or below 0 on a log axis, breaks the line.
    std::vector<Eigen::Vector2d> points;
    std::optional<Eigen::Vector2d> marker;  ///< a point to mark, e.g. the minimum
    std::string marker_label;               ///< written beside the marker, e.g. "k* = 4168"
};

enum class LegendCorner { TopLeft, TopRight, BottomLeft, BottomRight };

struct ChartOptions {
    FigureFormat format = FigureFormat::Png;
    int width = 960, height = 600;  ///< pixels for PNG, points for SVG and PDF
    std::string title, x_label, y_label;
    /// The ranges shown; nullopt: the series' extent. Lines leaving them are clipped.
    std::optional<Eigen::Vector2d> x_range, y_range;
    bool log_x = false, log_y = false;  ///< logarithmic axes (ticks from log_ticks)
    LegendCorner legend = LegendCorner::BottomRight;
};

/// The file bytes of the chart; series k is drawn in chart_colour(k). Throws
/// std::invalid_argument for an empty or non-finite range, a range reaching 0 or below on a
/// log axis, or a size outside 200 × 150 to 16384 × 16384.
std::string line_chart(const std::vector<ChartSeries>& series, const ChartOptions& options);

/// The colour of the k-th series (a palette of six, repeating).
Rgb chart_colour(std::size_t k);

/// Tick positions for [lo, hi]: multiples of 1, 2 or 5 × 10^e, about `count` of them; none
/// for an empty or non-finite range.
std::vector<double> nice_ticks(double lo, double hi, int count = 6);

/// Tick positions for a logarithmic axis over [lo, hi] (0 < lo < hi): the powers of ten in it
/// (every second or more when there are many decades), or 1, 2, 5 × 10^e when it spans less
/// than three of them; none for an invalid range.
std::vector<double> log_ticks(double lo, double hi);

}  // namespace samplemap
