#include "experiment/charts.h"

namespace rawlog_reducer {

std::string chart_png(const Chart& c) {
    samplemap::ChartOptions o;
    o.format = samplemap::FigureFormat::Png;
    o.width = 720;
    o.height = 450;
    o.title = c.title;
    o.x_label = c.x_label;
    o.y_label = c.y_label;
    o.log_x = c.log_x;
    o.log_y = c.log_y;
    return samplemap::line_chart(c.series, o);
}

std::vector<samplemap::ChartSeries> per_reducer(const Results& r,
                                                const std::function<double(const Start&)>& y) {
    std::vector<samplemap::ChartSeries> series;
    for (const ReducerResults& red : r.reducers) {
        samplemap::ChartSeries s;
        s.label = samplemap::reduce_method_name(red.reducer);
        for (std::size_t i = 0; i < r.sizes.size(); ++i) {
            const Start& st = r.start(red.reducer, i);
            s.points.emplace_back(static_cast<double>(st.model.size()), y(st));
        }
        series.push_back(s);
    }
    return series;
}

std::vector<samplemap::ChartSeries> per_reducer_at_sizes(
    const Results& r, const std::function<double(const ReducerResults&, std::size_t size)>& y) {
    std::vector<samplemap::ChartSeries> series;
    for (const ReducerResults& red : r.reducers) {
        samplemap::ChartSeries s;
        s.label = samplemap::reduce_method_name(red.reducer);
        for (std::size_t i = 0; i < r.sizes.size(); ++i)
            s.points.emplace_back(static_cast<double>(r.sizes[i]), y(red, i));
        series.push_back(s);
    }
    return series;
}

}  // namespace rawlog_reducer
