#include "samplemap/output/line_chart.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "output/bitmap_font.h"
#include "samplemap/output/png_writer.h"

namespace samplemap {
namespace {

constexpr Rgb kInk{30, 30, 30}, kGrid{225, 225, 225};
const Rgb kPalette[] = {{31, 119, 180},  {214, 39, 40},  {44, 160, 44},
                        {148, 103, 189}, {255, 127, 14}, {23, 190, 207}};

void put(RgbImage& image, int x, int y, Rgb c) {
    image.set(x, y, c.r, c.g, c.b);
}

/// Bresenham, two pixels thick (the second a row below), so curves stay visible when scaled.
void draw_line(RgbImage& image, int x0, int y0, int x1, int y1, Rgb c) {
    const int dx = std::abs(x1 - x0), dy = -std::abs(y1 - y0);
    const int sx = x0 < x1 ? 1 : -1, sy = y0 < y1 ? 1 : -1;
    int error = dx + dy;
    while (true) {
        put(image, x0, y0, c);
        put(image, x0, y0 + 1, c);
        if (x0 == x1 && y0 == y1) break;
        const int e2 = 2 * error;
        if (e2 >= dy) error += dy, x0 += sx;
        if (e2 <= dx) error += dx, y0 += sy;
    }
}

/// Liang–Barsky: clips the segment a-b to the box [lo, hi]; false when nothing is left.
bool clip(Eigen::Vector2d& a, Eigen::Vector2d& b, const Eigen::Vector2d& lo,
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

std::string tick_label(double v) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%g", std::abs(v) < 1e-12 ? 0.0 : v);
    return buffer;
}

Eigen::Vector2d checked_range(const std::optional<Eigen::Vector2d>& given, double lo, double hi) {
    Eigen::Vector2d r = given ? *given : Eigen::Vector2d(lo, hi);
    if (!r.allFinite() || !(r.x() <= r.y()))
        throw std::invalid_argument("line chart: empty or non-finite range");
    if (r.x() == r.y()) r += Eigen::Vector2d(-0.5, 0.5) * std::max(1.0, std::abs(r.x()));
    return r;
}

}  // namespace

std::vector<double> nice_ticks(double lo, double hi, int count) {
    std::vector<double> ticks;
    if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi) || count < 1) return ticks;
    const double raw = (hi - lo) / count;
    const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
    double step = magnitude;
    for (const double m : {1.0, 2.0, 5.0, 10.0})
        if (m * magnitude >= raw) {
            step = m * magnitude;
            break;
        }
    // By index, with a little slack, so that -0.3 / 0.1 = -2.9999999999999996 still ticks -0.3.
    const double first = std::ceil(lo / step - 1e-9), last = std::floor(hi / step + 1e-9);
    for (double i = first; i <= last; ++i)
        ticks.push_back(i * step);
    return ticks;
}

std::string line_chart_png(const std::vector<ChartSeries>& series, const ChartOptions& o) {
    if (o.width < 200 || o.height < 150)
        throw std::invalid_argument("line chart: at least 200 x 150 pixels");
    double x_lo = std::numeric_limits<double>::infinity(), x_hi = -x_lo, y_lo = x_lo, y_hi = -x_lo;
    for (const ChartSeries& s : series)
        for (const Eigen::Vector2d& p : s.points) {
            x_lo = std::min(x_lo, p.x()), x_hi = std::max(x_hi, p.x());
            y_lo = std::min(y_lo, p.y()), y_hi = std::max(y_hi, p.y());
        }
    if (!std::isfinite(x_lo)) x_lo = 0, x_hi = 1, y_lo = 0, y_hi = 1;  // no points
    const Eigen::Vector2d xr = checked_range(o.x_range, x_lo, x_hi);
    const Eigen::Vector2d yr = checked_range(o.y_range, y_lo, y_hi);

    RgbImage image(o.width, o.height, 255, 255, 255);
    const int scale = 2, line = kGlyphHeight * scale;
    const std::vector<double> x_ticks = nice_ticks(xr.x(), xr.y()),
                              y_ticks = nice_ticks(yr.x(), yr.y());
    int y_label_width = 0;
    for (const double t : y_ticks)
        y_label_width = std::max(y_label_width, text_width(tick_label(t), scale));
    const int left = 3 * line + y_label_width + 12, right = o.width - 20;
    const int top = o.title.empty() ? 20 : 2 * line + 16, bottom = o.height - 3 * line - 16;
    const auto px = [&](double x) {
        return left + (x - xr.x()) / (xr.y() - xr.x()) * (right - left);
    };
    const auto py = [&](double y) {
        return bottom - (y - yr.x()) / (yr.y() - yr.x()) * (bottom - top);
    };

    for (const double t : x_ticks) {
        const int x = static_cast<int>(std::lround(px(t)));
        draw_line(image, x, top, x, bottom, kGrid);
        const std::string label = tick_label(t);
        draw_text(image, x - text_width(label, scale) / 2, bottom + 8, label, kInk, scale);
    }
    for (const double t : y_ticks) {
        const int y = static_cast<int>(std::lround(py(t)));
        draw_line(image, left, y, right, y, kGrid);
        const std::string label = tick_label(t);
        draw_text(image, left - 8 - text_width(label, scale), y - line / 2, label, kInk, scale);
    }
    draw_line(image, left, top, left, bottom, kInk);
    draw_line(image, left, bottom, right, bottom, kInk);
    draw_text(image, (left + right - text_width(o.x_label, scale)) / 2, o.height - line - 8,
              o.x_label, kInk, scale);
    draw_text(image, 8, (top + bottom + text_width(o.y_label, scale)) / 2, o.y_label, kInk, scale,
              true);
    draw_text(image, (left + right - text_width(o.title, scale)) / 2, 10, o.title, kInk, scale);

    const Eigen::Vector2d lo(xr.x(), yr.x()), hi(xr.y(), yr.y());
    for (std::size_t k = 0; k < series.size(); ++k) {
        const ChartSeries& s = series[k];
        const Rgb colour = kPalette[k % (sizeof kPalette / sizeof kPalette[0])];
        for (std::size_t i = 1; i < s.points.size(); ++i) {
            Eigen::Vector2d a = s.points[i - 1], b = s.points[i];
            if (!a.allFinite() || !b.allFinite() || !clip(a, b, lo, hi)) continue;
            draw_line(image, static_cast<int>(std::lround(px(a.x()))),
                      static_cast<int>(std::lround(py(a.y()))),
                      static_cast<int>(std::lround(px(b.x()))),
                      static_cast<int>(std::lround(py(b.y()))), colour);
        }
        if (s.marker && s.marker->allFinite()) {
            const int mx = static_cast<int>(std::lround(px(s.marker->x())));
            const int my = static_cast<int>(std::lround(py(s.marker->y())));
            for (int dy = -4; dy <= 4; ++dy)
                for (int dx = -4; dx <= 4; ++dx)
                    put(image, mx + dx, my + dy, colour);
        }
    }

    // Legend, bottom right on a white box (curves with a minimum leave that corner free).
    int legend_width = 0;
    for (const ChartSeries& s : series)
        legend_width = std::max(legend_width, text_width(s.label, scale));
    const int row = line + 6, box_w = legend_width + 50,
              box_h = static_cast<int>(series.size()) * row + 10;
    const int bx = right - 10 - box_w, by = bottom - 10 - box_h;
    if (!series.empty()) {
        for (int y = by; y <= by + box_h; ++y)
            for (int x = bx; x <= bx + box_w; ++x)
                put(image, x, y, {255, 255, 255});
        draw_line(image, bx, by, bx + box_w, by, kGrid);
        draw_line(image, bx, by + box_h, bx + box_w, by + box_h, kGrid);
        draw_line(image, bx, by, bx, by + box_h, kGrid);
        draw_line(image, bx + box_w, by, bx + box_w, by + box_h, kGrid);
    }
    for (std::size_t k = 0; k < series.size(); ++k) {
        const int ly = by + 6 + static_cast<int>(k) * row;
        draw_line(image, bx + 8, ly + line / 2, bx + 32, ly + line / 2,
                  kPalette[k % (sizeof kPalette / sizeof kPalette[0])]);
        draw_text(image, bx + 40, ly, series[k].label, kInk, scale);
    }
    return encode_png(image);
}

}  // namespace samplemap
