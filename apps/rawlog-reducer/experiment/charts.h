// The experiment report's charts: line charts as PNG, and series drawn per reducer.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "experiment/results.h"
#include "samplemap/output/line_chart.h"

namespace rawlog_reducer {

/// A chart of the report: its PNG file name, title, axes and series.
struct Chart {
    std::string file, title, x_label, y_label;
    std::vector<samplemap::ChartSeries> series;
    bool log_x = false, log_y = false;
};

/// The chart's PNG bytes, 720 × 450.
std::string chart_png(const Chart& c);

/// Series of one value per start, against the model size, one per reducer.
std::vector<samplemap::ChartSeries> per_reducer(const Results& r,
                                                const std::function<double(const Start&)>& y);

/// Series of `y(reducer, size index)` against the reference sizes, one per reducer.
std::vector<samplemap::ChartSeries> per_reducer_at_sizes(
    const Results& r, const std::function<double(const ReducerResults&, std::size_t size)>& y);

}  // namespace rawlog_reducer
