// Line charts as PNG (axes, ticks, labels, a legend), so curves such as BIC_E(k) (Fig. 2.7)
// can be looked at without a plotting library.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

namespace samplemap {

struct ChartSeries {
    std::string label;                      ///< shown in the legend
    std::vector<Eigen::Vector2d> points;    ///< joined in order
    std::optional<Eigen::Vector2d> marker;  ///< a point to mark, e.g. the minimum
};

struct ChartOptions {
    int width = 960, height = 600;  ///< pixels
    std::string title, x_label, y_label;
    /// The ranges shown; nullopt: the series' extent. Lines leaving them are clipped.
    std::optional<Eigen::Vector2d> x_range, y_range;
};

/// PNG bytes of the chart. Text is drawn with a built-in 5×7 font (capitals, digits and
/// common punctuation; lower case prints as capitals). Throws std::invalid_argument for an
/// empty or non-finite range or a size below 200 × 150 pixels.
std::string line_chart_png(const std::vector<ChartSeries>& series, const ChartOptions& options);

/// Tick positions for [lo, hi]: multiples of 1, 2 or 5 × 10^e, about `count` of them.
std::vector<double> nice_ticks(double lo, double hi, int count = 6);

}  // namespace samplemap
