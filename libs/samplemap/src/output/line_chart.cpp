#include "samplemap/output/line_chart.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <stdexcept>
#include <tuple>
#include <utility>
#include <vector>

#include "output/canvas.h"

namespace samplemap {
namespace {

using namespace output_detail;

constexpr Rgb kInk{30, 30, 30}, kGrid{225, 225, 225}, kWhite{255, 255, 255};
// Paul Tol's "muted" scheme in his order: told apart with any colour vision, and on white.
constexpr Rgb kPalette[] = {{204, 102, 119}, {51, 34, 136},   {221, 204, 119},
                            {17, 119, 51},   {136, 204, 238}, {136, 34, 85},
                            {68, 170, 153},  {153, 153, 51},  {170, 68, 153}};
constexpr MarkerShape kShapes[] = {
    MarkerShape::Circle,       MarkerShape::Square, MarkerShape::TriangleUp, MarkerShape::Diamond,
    MarkerShape::TriangleDown, MarkerShape::Plus,   MarkerShape::Cross,      MarkerShape::Star};
// A series with more points shown than this is marked every so often, not at each.
constexpr std::size_t kMarkEveryPointUpTo = 16;
// More ticks than this is a range no axis can label (e.g. a span far below its magnitude).
constexpr int kMaxTicks = 1000;

/// One axis: its range and whether it is logarithmic; `at` maps a value onto [0, 1].
struct Axis {
    bool log = false;
    double lo = 0, hi = 1;

    bool shows(double v) const { return std::isfinite(v) && (!log || v > 0); }
    double at(double v) const {
        return log ? (std::log10(v) - std::log10(lo)) / (std::log10(hi) - std::log10(lo))
                   : (v - lo) / (hi - lo);
    }
    std::vector<double> ticks(int count) const {
        return log ? log_ticks(lo, hi) : nice_ticks(lo, hi, count);
    }
};

Axis make_axis(bool log, const std::optional<Eigen::Vector2d>& given, double lo, double hi) {
    Axis axis{log, lo, hi};
    if (given) {
        axis.lo = given->x(), axis.hi = given->y();
    } else if (!(lo <= hi)) {  // no point to frame
        axis.lo = log ? 1 : 0, axis.hi = log ? 10 : 1;
    }
    if (!std::isfinite(axis.lo) || !std::isfinite(axis.hi) || !(axis.lo <= axis.hi))
        throw std::invalid_argument("line chart: empty or non-finite range");
    if (log && !(axis.lo > 0))
        throw std::invalid_argument("line chart: a log axis needs a range above 0");
    if (axis.lo == axis.hi) {
        if (log)
            axis.lo /= 2, axis.hi *= 2;
        else
            axis.lo -= 0.5 * std::max(1.0, std::abs(axis.lo)),
                axis.hi += 0.5 * std::max(1.0, std::abs(axis.hi));
    }
    return axis;
}

/// Liang–Barsky: cuts the segment a-b to the box [lo, hi]; false when nothing is left.
bool clip_segment(Eigen::Vector2d& a, Eigen::Vector2d& b, const Eigen::Vector2d& lo,
                  const Eigen::Vector2d& hi) {
    double t0 = 0, t1 = 1;
    const Eigen::Vector2d d = b - a;
    const double p[4] = {-d.x(), d.x(), -d.y(), d.y()};
    const double q[4] = {a.x() - lo.x(), hi.x() - a.x(), a.y() - lo.y(), hi.y() - a.y()};
    for (int i = 0; i < 4; ++i) {
        if (p[i] == 0) {
            if (q[i] < 0) return false;
            continue;
        }
        const double t = q[i] / p[i];
        if (p[i] < 0)
            t0 = std::max(t0, t);
        else
            t1 = std::min(t1, t);
        if (t0 > t1) return false;
    }
    const Eigen::Vector2d start = a;
    a = start + t0 * d;
    b = start + t1 * d;
    return true;
}

/// The least of 1, 2, 5 × 10^e that is at least `raw` (> 0).
double round_step(double raw) {
    const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
    for (const double m : {1.0, 2.0, 5.0})
        if (m * magnitude >= raw) return m * magnitude;
    return 10 * magnitude;
}

/// Adds to the path a marker of `shape` centred on (x, y), about `r` from its centre to its
/// rim.
void add_marker(cairo_t* cr, MarkerShape shape, double x, double y, double r) {
    using Corners = std::vector<std::pair<double, double>>;  // of a shape of radius 1
    const double w = 0.36;  // half the width of an arm of the plus and the cross
    Corners corners;
    switch (shape) {
        case MarkerShape::Circle:
            cairo_new_sub_path(cr);
            cairo_arc(cr, x, y, 0.9 * r, 0, 2 * M_PI);
            cairo_close_path(cr);
            return;
        case MarkerShape::Square:
            corners = {{-0.8, -0.8}, {0.8, -0.8}, {0.8, 0.8}, {-0.8, 0.8}};
            break;
        case MarkerShape::TriangleUp:  // device y grows downwards
            corners = {{0, -1}, {0.95, 0.7}, {-0.95, 0.7}};
            break;
        case MarkerShape::Diamond:
            corners = {{0, -1.05}, {0.8, 0}, {0, 1.05}, {-0.8, 0}};
            break;
        case MarkerShape::TriangleDown:
            corners = {{0, 1}, {0.95, -0.7}, {-0.95, -0.7}};
            break;
        case MarkerShape::Plus:
        case MarkerShape::Cross:
            corners = {{w, -1}, {w, -w}, {1, -w}, {1, w},   {w, w},   {w, 1},
                       {-w, 1}, {-w, w}, {-1, w}, {-1, -w}, {-w, -w}, {-w, -1}};
            if (shape == MarkerShape::Cross)  // the plus turned by 45°
                for (auto& [cx, cy] : corners)
                    std::tie(cx, cy) = std::pair((cx - cy) * M_SQRT1_2, (cx + cy) * M_SQRT1_2);
            break;
        case MarkerShape::Star:
            for (int i = 0; i < 10; ++i) {
                const double a = -M_PI / 2 + i * M_PI / 5, rim = i % 2 ? 0.45 : 1.1;
                corners.emplace_back(rim * std::cos(a), rim * std::sin(a));
            }
            break;
    }
    cairo_new_sub_path(cr);
    for (const auto& [cx, cy] : corners)
        cairo_line_to(cr, x + r * cx, y + r * cy);
    cairo_close_path(cr);
}

/// Fills a marker in `colour` with a thin white rim, so that markers on top of one another
/// and on lines stay apart.
void draw_marker(cairo_t* cr, const ChartStyle& style, double x, double y, double r, double rim) {
    add_marker(cr, style.shape, x, y, r);
    set_colour(cr, style.colour);
    cairo_fill_preserve(cr);
    set_colour(cr, kWhite);
    cairo_set_line_width(cr, rim);
    cairo_stroke(cr);
}

/// `text`, cut short with "…" (between whole UTF-8 characters) to at most `width`.
std::string fit_text(cairo_t* cr, const std::string& text, double width) {
    if (text_width(cr, text) <= width) return text;
    std::string cut = text;
    while (!cut.empty() && text_width(cr, cut + "…") > width)
        while (!cut.empty()) {  // drops one character: continuation bytes, then the lead byte
            const unsigned char c = static_cast<unsigned char>(cut.back());
            cut.pop_back();
            if ((c & 0xC0) != 0x80) break;
        }
    return cut + "…";
}

}  // namespace

ChartStyle chart_style(std::size_t k) {
    return {kPalette[k % std::size(kPalette)], kShapes[k % std::size(kShapes)]};
}

std::vector<double> nice_ticks(double lo, double hi, int count) {
    std::vector<double> ticks;
    if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi) || count < 1) return ticks;
    const double step = round_step((hi - lo) / count);
    // By index, with a little slack, so that -0.3 / 0.1 = -2.9999999999999996 still ticks -0.3.
    const double first = std::ceil(lo / step - 1e-9), last = std::floor(hi / step + 1e-9);
    if (!(last - first < kMaxTicks)) return ticks;
    for (double i = first; i <= last; ++i)
        ticks.push_back(i * step);
    return ticks;
}

std::vector<double> log_ticks(double lo, double hi) {
    std::vector<double> ticks;
    if (!(lo > 0) || !(hi > lo) || !std::isfinite(hi)) return ticks;
    const double first = std::ceil(std::log10(lo) - 1e-9), last = std::floor(std::log10(hi) + 1e-9);
    if (last - first >= 2) {
        // At most about ten labels: every 1, 2, 5, 10, ... decades, on multiples of that step.
        const double step = std::max(1.0, round_step((last - first) / 10));
        for (double e = std::ceil(first / step) * step; e <= last; e += step)
            ticks.push_back(std::pow(10.0, e));
        return ticks;
    }
    for (double e = first - 1; e <= last; ++e)
        for (const double m : {1.0, 2.0, 5.0}) {
            const double v = m * std::pow(10.0, e);
            if (v >= lo * (1 - 1e-9) && v <= hi * (1 + 1e-9)) ticks.push_back(v);
        }
    return ticks.size() >= 2 ? ticks : nice_ticks(lo, hi, 4);
}

std::string line_chart(const std::vector<ChartSeries>& series, const ChartOptions& o) {
    if (o.width < 200 || o.height < 150 || o.width > 16384 || o.height > 16384)
        throw std::invalid_argument("line chart: from 200 x 150 to 16384 x 16384 in size");
    if (series.size() > kMaxChartSeries)
        throw std::invalid_argument("line chart: more than " + std::to_string(kMaxChartSeries) +
                                    " series");
    const double inf = std::numeric_limits<double>::infinity();
    double x_lo = inf, x_hi = -inf, y_lo = inf, y_hi = -inf;
    for (const ChartSeries& s : series)
        for (const Eigen::Vector2d& p : s.points) {
            if (!std::isfinite(p.x()) || !std::isfinite(p.y()) || (o.log_x && p.x() <= 0) ||
                (o.log_y && p.y() <= 0))
                continue;
            x_lo = std::min(x_lo, p.x()), x_hi = std::max(x_hi, p.x());
            y_lo = std::min(y_lo, p.y()), y_hi = std::max(y_hi, p.y());
        }
    const Axis x_axis = make_axis(o.log_x, o.x_range, x_lo, x_hi);
    const Axis y_axis = make_axis(o.log_y, o.y_range, y_lo, y_hi);

    const double f = std::max(9.0, 0.03 * o.height);  // the font size sets every other length
    const double tick = 0.4 * f, gap = 0.35 * f, pad = 0.8 * f;
    const double width = o.width, height = o.height;
    Canvas canvas(o.format, width, height);
    cairo_t* cr = canvas.context();
    set_font(cr, f);

    // The legend: per series a stretch of line with its marker, then the label, in columns
    // beside the plot, or below it when those would take more than 45 % of the width.
    const double row = 1.4 * f, sample = 2 * f;
    std::vector<std::string> labels;
    double label_width = 0;
    for (const ChartSeries& s : series) {
        labels.push_back(fit_text(cr, s.label, 0.4 * width - sample - 3 * gap));
        label_width = std::max(label_width, text_width(cr, labels.back()));
    }
    const double entry_w = gap + sample + gap + label_width + gap;
    const std::size_t n = series.size();

    // Layout: the y ticks follow from the height, the left margin from their labels, and the
    // x ticks from the width that is left.
    const double top = pad + (o.title.empty() ? 0.5 * f : 1.2 * f + 2 * gap);
    const double axis_below = tick + gap + f + (o.x_label.empty() ? 0 : 1.5 * gap + f);
    double bottom = axis_below + pad;
    const auto rows_beside = static_cast<std::size_t>(
        std::max(1.0, std::floor((height - top - bottom - 2 * gap) / row)));
    std::size_t columns = (n + rows_beside - 1) / rows_beside;
    const bool beside = static_cast<double>(columns) * entry_w <= 0.45 * width;
    if (!beside) {
        columns = static_cast<std::size_t>(std::max(1.0, std::floor((width - 2 * pad) / entry_w)));
        bottom += gap + static_cast<double>((n + columns - 1) / columns) * row + 2 * gap;
    }
    const std::size_t rows = n == 0 ? 0 : (n + columns - 1) / columns;
    const double legend_w = static_cast<double>(columns) * entry_w,
                 legend_h = static_cast<double>(rows) * row + 2 * gap;
    const double plot_h = height - top - bottom;
    if (plot_h < 0.25 * height)
        throw std::invalid_argument("line chart: the legend of " + std::to_string(n) +
                                    " series does not fit a chart of this size");
    const std::vector<double> y_ticks =
        y_axis.ticks(std::max(2, static_cast<int>(plot_h / (3.5 * f))));
    double y_label_width = 0;
    for (const double t : y_ticks)
        y_label_width = std::max(y_label_width, text_width(cr, number_label(t)));
    const double left = pad + (o.y_label.empty() ? 0 : f + gap) + y_label_width + gap + tick;
    const double legend_room = beside && n > 0 ? 1.2 * f + legend_w : 0;
    const std::vector<double> x_ticks =
        x_axis.ticks(std::max(2, static_cast<int>((width - left - legend_room - 2 * f) / (7 * f))));
    const double last_x_label = x_ticks.empty() ? 0 : text_width(cr, number_label(x_ticks.back()));
    const double right = std::max(1.5 * f, 0.5 * last_x_label + 0.3 * f) + legend_room;
    const double plot_w = width - left - right;
    const auto px = [&](double x) { return left + x_axis.at(x) * plot_w; };
    const auto py = [&](double y) { return top + (1 - y_axis.at(y)) * plot_h; };

    set_colour(cr, kWhite);
    cairo_paint(cr);
    const double thin = std::max(1.0, f / 16);
    cairo_set_line_width(cr, thin);
    set_colour(cr, kGrid);
    for (const double t : x_ticks) {
        cairo_move_to(cr, px(t), top);
        cairo_line_to(cr, px(t), top + plot_h);
    }
    for (const double t : y_ticks) {
        cairo_move_to(cr, left, py(t));
        cairo_line_to(cr, left + plot_w, py(t));
    }
    cairo_stroke(cr);

    set_colour(cr, kInk);
    add_frame_and_ticks(cr, left, top, plot_w, plot_h, device(x_ticks, px), device(y_ticks, py),
                        tick);
    cairo_stroke(cr);
    for (const double t : x_ticks)
        draw_text(cr, number_label(t), px(t), top + plot_h + tick + gap, 0.5, 1);
    for (const double t : y_ticks)
        draw_text(cr, number_label(t), left - tick - gap, py(t), 1, 0.5);
    if (!o.x_label.empty())
        draw_text(cr, o.x_label, left + plot_w / 2, top + plot_h + tick + 2.5 * gap + f, 0.5, 1);
    if (!o.y_label.empty()) draw_vertical_text(cr, o.y_label, pad + 0.5 * f, top + plot_h / 2);
    if (!o.title.empty()) {
        set_font(cr, 1.2 * f, true);
        draw_text(cr, o.title, left + plot_w / 2, pad, 0.5, 1);
        set_font(cr, f);
    }

    const double line = std::max(1.5, f / 8), dot = 0.3 * f;
    const auto shows = [&](const Eigen::Vector2d& p) {
        return x_axis.shows(p.x()) && y_axis.shows(p.y());
    };
    const auto inside = [&](const Eigen::Vector2d& d) {
        return d.x() >= left - dot && d.x() <= left + plot_w + dot && d.y() >= top - dot &&
               d.y() <= top + plot_h + dot;
    };
    cairo_save(cr);
    cairo_rectangle(cr, left, top, plot_w, plot_h);
    cairo_clip(cr);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
    // Segments are cut to a box around the plot before cairo sees them (its fixed-point
    // coordinates overflow far outside), and points closer than half a unit to the last one
    // kept are dropped, so that a curve of many thousand points stays a small vector file.
    const Eigen::Vector2d box_lo(left - plot_w, top - plot_h),
        box_hi(left + 2 * plot_w, top + 2 * plot_h);
    std::vector<std::vector<Eigen::Vector2d>> marked(n);  // device positions of style markers
    for (std::size_t k = 0; k < n; ++k) {
        // The last point kept, and the end of the path drawn so far.
        Eigen::Vector2d previous(0, 0), pen(0, 0);
        bool has_previous = false, has_pen = false;
        std::vector<Eigen::Vector2d> in_plot;
        const auto& points = series[k].points;
        for (std::size_t i = 0; i < points.size(); ++i) {
            if (!shows(points[i])) {
                has_previous = false;
                continue;
            }
            const Eigen::Vector2d here(px(points[i].x()), py(points[i].y()));
            if (inside(here)) in_plot.push_back(here);
            const bool last_of_run = i + 1 == points.size() || !shows(points[i + 1]);
            if (!has_previous) {
                previous = here, has_previous = true;
                continue;
            }
            if ((here - previous).norm() < 0.5 && !last_of_run) continue;
            Eigen::Vector2d a = previous, b = here;
            previous = here;
            if (!clip_segment(a, b, box_lo, box_hi)) continue;
            if (!has_pen || (pen - a).norm() > 1e-9) cairo_move_to(cr, a.x(), a.y());
            cairo_line_to(cr, b.x(), b.y());
            pen = b, has_pen = true;
        }
        set_colour(cr, chart_style(k).colour);
        cairo_set_line_width(cr, line);
        cairo_stroke(cr);
        // Every point, or when they are many, one every tenth of the plot's width along the
        // line, each series starting elsewhere so that lines on top of one another show all.
        if (in_plot.size() <= kMarkEveryPointUpTo) {
            marked[k] = in_plot;
            continue;
        }
        const double spacing = plot_w / 10;
        double next = spacing * (static_cast<double>(k % std::size(kShapes)) + 0.5) /
                      static_cast<double>(std::size(kShapes)),
               along = 0;
        for (std::size_t i = 0; i < in_plot.size(); ++i) {
            if (i > 0) along += (in_plot[i] - in_plot[i - 1]).norm();
            if (along >= next) {
                marked[k].push_back(in_plot[i]);
                next = along + spacing;
            }
        }
    }
    for (std::size_t k = 0; k < n; ++k)
        for (const Eigen::Vector2d& m : marked[k])
            draw_marker(cr, chart_style(k), m.x(), m.y(), dot, thin);
    struct MarkerLabel {
        std::string text;
        double x, y;
    };
    std::vector<MarkerLabel> marker_labels;
    const double big = 1.6 * dot;
    for (std::size_t k = 0; k < n; ++k) {
        const auto& marker = series[k].marker;
        if (!marker || !shows(*marker)) continue;
        const double mx = px(marker->x()), my = py(marker->y());
        if (mx < left || mx > left + plot_w || my < top || my > top + plot_h) continue;
        draw_marker(cr, chart_style(k), mx, my, big, thin);
        if (!series[k].marker_label.empty())
            marker_labels.push_back({series[k].marker_label, mx, my});
    }
    cairo_restore(cr);
    // Below right of the marker, or above right where that would leave the plot.
    // On a light box, so that the curves crossing them do not hide them.
    for (const MarkerLabel& m : marker_labels) {
        const double h = digit_height(cr), x = m.x + 1.2 * big;
        const bool below = m.y + 1.2 * big + h < top + plot_h - gap;
        const double baseline = below ? m.y + 1.2 * big + h : m.y - 1.2 * big;
        cairo_rectangle(cr, x - 0.2 * f, baseline - h - 0.2 * f, text_width(cr, m.text) + 0.4 * f,
                        h + 0.4 * f);
        set_colour(cr, kWhite, 0.8);
        cairo_fill(cr);
        set_colour(cr, kInk);
        draw_text(cr, m.text, x, baseline, 0, 0);
    }

    if (n == 0) return canvas.finish();
    const double bx = beside ? left + plot_w + right - legend_w - pad / 2
                             : std::max(pad, left + (plot_w - legend_w) / 2);
    const double by = beside ? top : top + plot_h + axis_below + gap;
    cairo_rectangle(cr, bx, by, legend_w, legend_h);
    set_colour(cr, kGrid);
    cairo_set_line_width(cr, thin);
    cairo_stroke(cr);
    for (std::size_t k = 0; k < n; ++k) {
        const double x = bx + static_cast<double>(k / rows) * entry_w + gap;
        const double cy = by + gap + (static_cast<double>(k % rows) + 0.5) * row;
        const ChartStyle style = chart_style(k);
        if (series[k].points.size() >= 2) {
            set_colour(cr, style.colour);
            cairo_set_line_width(cr, line);
            cairo_move_to(cr, x, cy);
            cairo_line_to(cr, x + sample, cy);
            cairo_stroke(cr);
        }
        draw_marker(cr, style, x + sample / 2, cy, series[k].points.size() >= 2 ? dot : big, thin);
        set_colour(cr, kInk);
        draw_text(cr, labels[k], x + sample + gap, cy, 0, 0.5);
    }
    return canvas.finish();
}

}  // namespace samplemap
