#include "samplemap/output/line_chart.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "output/canvas.h"

namespace samplemap {
namespace {

using namespace output_detail;

constexpr Rgb kInk{30, 30, 30}, kGrid{225, 225, 225}, kWhite{255, 255, 255};
constexpr Rgb kPalette[] = {{31, 119, 180},  {214, 39, 40},  {44, 160, 44},
                            {148, 103, 189}, {255, 127, 14}, {23, 190, 207}};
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

}  // namespace

Rgb chart_colour(std::size_t k) {
    return kPalette[k % (sizeof kPalette / sizeof kPalette[0])];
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

    // Layout: the y ticks follow from the height, the left margin from their labels, and the
    // x ticks from the width that is left.
    const double top = pad + (o.title.empty() ? 0.5 * f : 1.2 * f + 2 * gap);
    const double bottom = tick + gap + f + (o.x_label.empty() ? 0 : 1.5 * gap + f) + pad;
    const double plot_h = height - top - bottom;
    const std::vector<double> y_ticks =
        y_axis.ticks(std::max(2, static_cast<int>(plot_h / (3.5 * f))));
    double y_label_width = 0;
    for (const double t : y_ticks)
        y_label_width = std::max(y_label_width, text_width(cr, number_label(t)));
    const double left = pad + (o.y_label.empty() ? 0 : f + gap) + y_label_width + gap + tick;
    const std::vector<double> x_ticks =
        x_axis.ticks(std::max(2, static_cast<int>((width - left - 2 * f) / (7 * f))));
    const double last_x_label = x_ticks.empty() ? 0 : text_width(cr, number_label(x_ticks.back()));
    const double right = std::max(1.5 * f, 0.5 * last_x_label + 0.3 * f);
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
    for (std::size_t k = 0; k < series.size(); ++k) {
        // The last point kept, and the end of the path drawn so far.
        Eigen::Vector2d previous(0, 0), pen(0, 0);
        bool has_previous = false, has_pen = false;
        const auto& points = series[k].points;
        for (std::size_t i = 0; i < points.size(); ++i) {
            if (!shows(points[i])) {
                has_previous = false;
                continue;
            }
            const Eigen::Vector2d here(px(points[i].x()), py(points[i].y()));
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
        set_colour(cr, chart_colour(k));
        cairo_set_line_width(cr, line);
        cairo_stroke(cr);
    }
    struct MarkerLabel {
        std::string text;
        double x, y;
    };
    std::vector<MarkerLabel> marker_labels;
    for (std::size_t k = 0; k < series.size(); ++k) {
        const auto& marker = series[k].marker;
        if (!marker || !shows(*marker)) continue;
        const double mx = px(marker->x()), my = py(marker->y());
        if (mx < left || mx > left + plot_w || my < top || my > top + plot_h) continue;
        cairo_arc(cr, mx, my, dot, 0, 2 * M_PI);
        set_colour(cr, chart_colour(k));
        cairo_fill_preserve(cr);
        set_colour(cr, kWhite);
        cairo_set_line_width(cr, thin);
        cairo_stroke(cr);
        if (!series[k].marker_label.empty())
            marker_labels.push_back({series[k].marker_label, mx, my});
    }
    cairo_restore(cr);
    // Below right of the marker, or above right where that would leave the plot.
    // On a light box, so that the curves crossing them do not hide them.
    for (const MarkerLabel& m : marker_labels) {
        const double h = digit_height(cr), x = m.x + 1.6 * dot;
        const bool below = m.y + 1.6 * dot + h < top + plot_h - gap;
        const double baseline = below ? m.y + 1.6 * dot + h : m.y - 1.6 * dot;
        cairo_rectangle(cr, x - 0.2 * f, baseline - h - 0.2 * f, text_width(cr, m.text) + 0.4 * f,
                        h + 0.4 * f);
        set_colour(cr, kWhite, 0.8);
        cairo_fill(cr);
        set_colour(cr, kInk);
        draw_text(cr, m.text, x, baseline, 0, 0);
    }

    if (series.empty()) return canvas.finish();
    double label_width = 0;
    for (const ChartSeries& s : series)
        label_width = std::max(label_width, text_width(cr, s.label));
    const double row = 1.5 * f, sample = 2 * f, inset = 0.6 * f;
    const double box_w = 2 * gap + sample + gap + label_width,
                 box_h = 2 * gap + static_cast<double>(series.size()) * row;
    const bool at_left = o.legend == LegendCorner::TopLeft || o.legend == LegendCorner::BottomLeft;
    const bool at_top = o.legend == LegendCorner::TopLeft || o.legend == LegendCorner::TopRight;
    const double bx = at_left ? left + inset : left + plot_w - inset - box_w;
    const double by = at_top ? top + inset : top + plot_h - inset - box_h;
    cairo_rectangle(cr, bx, by, box_w, box_h);
    set_colour(cr, kWhite, 0.9);
    cairo_fill_preserve(cr);
    set_colour(cr, kGrid);
    cairo_set_line_width(cr, thin);
    cairo_stroke(cr);
    for (std::size_t k = 0; k < series.size(); ++k) {
        const double cy = by + gap + (static_cast<double>(k) + 0.5) * row;
        set_colour(cr, chart_colour(k));
        cairo_set_line_width(cr, line);
        cairo_move_to(cr, bx + gap, cy);
        cairo_line_to(cr, bx + gap + sample, cy);
        cairo_stroke(cr);
        if (series[k].marker) {
            cairo_arc(cr, bx + gap + sample / 2, cy, dot, 0, 2 * M_PI);
            cairo_fill(cr);
        }
        set_colour(cr, kInk);
        draw_text(cr, series[k].label, bx + 2 * gap + sample, cy, 0, 0.5);
    }
    return canvas.finish();
}

}  // namespace samplemap
