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

/// The shape of a series' markers.
enum class MarkerShape { Circle, Square, TriangleUp, Diamond, TriangleDown, Plus, Cross, Star };

/// How a series is told apart: the colour of its line and markers, and the markers' shape.
struct ChartStyle {
    Rgb colour;
    MarkerShape shape;
};

/// The most series one chart draws: each has a style no other has, and the legend fits beside
/// or below the plot of any chart from 720 × 450 on.
constexpr std::size_t kMaxChartSeries = 24;

/// The style of the k-th series: colours from a colour-blind-safe palette of nine (Paul Tol's
/// "muted"), shapes from eight, so the first eight series differ in both and no two of the
/// first 72 share both.
ChartStyle chart_style(std::size_t k);

struct ChartSeries {
    std::string label;  ///< shown in the legend (cut short, with "…", when too wide for it)
    /// Joined in order; a non-finite point, or one at or below 0 on a log axis, breaks the line.
    /// Marked in the series' shape at each point, or every so often when they are many.
    std::vector<Eigen::Vector2d> points;
    std::optional<Eigen::Vector2d> marker;  ///< a point to mark larger, e.g. the minimum
    std::string marker_label;               ///< written beside the marker, e.g. "k* = 4168"
};

struct ChartOptions {
    FigureFormat format = FigureFormat::Png;
    int width = 960, height = 600;  ///< pixels for PNG, points for SVG and PDF
    std::string title, x_label, y_label;
    /// The ranges shown; nullopt: the series' extent. Lines leaving them are clipped.
    std::optional<Eigen::Vector2d> x_range, y_range;
    bool log_x = false, log_y = false;  ///< logarithmic axes (ticks from log_ticks)
};

/// The file bytes of the chart; series k is drawn in chart_style(k), and the legend lies
/// outside the plot, to its right or, when too wide for that, below it. Throws
/// std::invalid_argument for more than kMaxChartSeries series, a legend that does not fit, an
/// empty or non-finite range, a range reaching 0 or below on a log axis, or a size outside
/// 200 × 150 to 16384 × 16384.
std::string line_chart(const std::vector<ChartSeries>& series, const ChartOptions& options);

/// Tick positions for [lo, hi]: multiples of 1, 2 or 5 × 10^e, about `count` of them; none
/// for an empty or non-finite range.
std::vector<double> nice_ticks(double lo, double hi, int count = 6);

/// Tick positions for a logarithmic axis over [lo, hi] (0 < lo < hi): the powers of ten in it
/// (every second or more when there are many decades), or 1, 2, 5 × 10^e when it spans less
/// than three of them; none for an invalid range.
std::vector<double> log_ticks(double lo, double hi);

}  // namespace samplemap
