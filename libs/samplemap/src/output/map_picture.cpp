#include "samplemap/output/map_picture.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <stdexcept>

#include "output/canvas.h"
#include "samplemap/output/line_chart.h"

namespace samplemap {
namespace {

using namespace output_detail;

constexpr Rgb kInk{30, 30, 30}, kSampleColour{180, 180, 180}, kOriginColour{200, 30, 30},
    kWhite{255, 255, 255};
constexpr double kMaxCoordinate = 1e9;  // metres; no map is larger, and labels stay short

void append_finite(const std::vector<Eigen::Vector2d>& from, std::vector<Eigen::Vector2d>& to) {
    to.reserve(from.size());
    for (const Eigen::Vector2d& p : from) {
        if (!p.allFinite()) continue;
        if (p.cwiseAbs().maxCoeff() > kMaxCoordinate)
            throw std::invalid_argument("map picture: a point lies beyond 1e9 m");
        to.push_back(p);
    }
}

/// Round ticks, at least two of them, so that a short axis still shows its scale.
std::vector<double> at_least_two_ticks(double lo, double hi, int count) {
    std::vector<double> ticks = nice_ticks(lo, hi, count);
    return ticks.size() >= 2 ? ticks : nice_ticks(lo, hi, count + 2);
}

std::string length_label(double metres) {
    if (metres >= 1000) return number_label(metres / 1000) + " km";
    if (metres >= 1) return number_label(metres) + " m";
    if (metres >= 0.01) return number_label(metres * 100) + " cm";
    return number_label(metres * 1000) + " mm";
}

}  // namespace

double scale_bar_length(double max_length) {
    if (!(max_length > 0) || !std::isfinite(max_length))
        throw std::invalid_argument("scale bar: the length must be positive and finite");
    const double magnitude = std::pow(10.0, std::floor(std::log10(max_length)));
    for (const double m : {5.0, 2.0, 1.0})
        if (m * magnitude <= max_length * (1 + 1e-12)) return m * magnitude;
    return magnitude / 2;  // log10 rounded up across a power of ten
}

std::string map_picture(const std::vector<Eigen::Vector2d>& background,
                        const std::vector<Eigen::Vector2d>& map, const MapPictureOptions& o) {
    double long_side = 0;  // pixels or points
    if (o.format == FigureFormat::Png) {
        if (o.png_long_side < 200 || o.png_long_side > 16384)
            throw std::invalid_argument("map picture: a PNG side from 200 to 16384 pixels");
        long_side = o.png_long_side;
    } else {
        if (!(o.vector_long_side_mm >= 50 && o.vector_long_side_mm <= 5000))
            throw std::invalid_argument("map picture: a page side from 50 to 5000 mm");
        long_side = o.vector_long_side_mm * 72 / 25.4;
    }
    std::vector<Eigen::Vector2d> samples, points;
    append_finite(background, samples);
    append_finite(map, points);

    Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
    Eigen::Vector2d hi = -lo;
    for (const auto* set : {&samples, &points})
        for (const Eigen::Vector2d& p : *set)
            lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
    if (samples.empty() && points.empty()) lo = {-1, -1}, hi = {1, 1};
    // At least 1 m, and a fifth of the long side across, so that a point or a thin wall still
    // gets a frame that can be labelled; then a margin so that no dot sits on the frame.
    const Eigen::Vector2d centre = (lo + hi) / 2;
    Eigen::Vector2d half = (hi - lo) / 2;
    half = 1.03 * half.cwiseMax(Eigen::Vector2d::Constant(std::max(0.2 * half.maxCoeff(), 0.5)));
    lo = centre - half, hi = centre + half;
    const Eigen::Vector2d extent = hi - lo;

    const double f = std::max(8.0, 0.011 * long_side);  // the font size sets other lengths
    const double tick = 0.45 * f, gap = 0.35 * f, pad = 0.8 * f;
    const int long_ticks = 6;
    // Proportionally fewer on the short side, but not so few that it shows one step only.
    const int short_ticks = std::min(
        long_ticks,
        static_cast<int>(std::lround(long_ticks * extent.minCoeff() / extent.maxCoeff())) + 2);
    const bool wide = extent.x() >= extent.y();
    const std::vector<double> x_ticks =
        at_least_two_ticks(lo.x(), hi.x(), wide ? long_ticks : short_ticks);
    const std::vector<double> y_ticks =
        at_least_two_ticks(lo.y(), hi.y(), wide ? short_ticks : long_ticks);

    // Margins from the labels' sizes, measured before the page is made.
    double y_label_width = 0, last_x_label = 0;
    {
        Canvas probe(FigureFormat::Png, 1, 1);
        set_font(probe.context(), f);
        for (const double t : y_ticks)
            y_label_width = std::max(y_label_width, text_width(probe.context(), number_label(t)));
        if (!x_ticks.empty())
            last_x_label = text_width(probe.context(), number_label(x_ticks.back()));
    }
    const double left = pad + f + gap + y_label_width + gap + tick;
    const double bottom = tick + gap + f + 1.5 * gap + f + pad;
    const double top = pad, right = std::max(pad, 0.5 * last_x_label + 0.3 * f);
    const double scale = std::min((long_side - left - right) / extent.x(),
                                  (long_side - top - bottom) / extent.y());  // units per metre
    const double plot_w = scale * extent.x(), plot_h = scale * extent.y();
    double width = left + plot_w + right, height = top + plot_h + bottom;
    (width >= height ? width : height) = long_side;  // exact, whatever the rounding
    if (o.format == FigureFormat::Png) width = std::round(width), height = std::round(height);

    Canvas canvas(o.format, width, height);
    cairo_t* cr = canvas.context();
    set_colour(cr, kWhite);
    cairo_paint(cr);
    const auto px = [&](double x) { return left + (x - lo.x()) * scale; };
    const auto py = [&](double y) { return top + (hi.y() - y) * scale; };

    // The samples: one embedded image of grey cells (whole pixels in a PNG), so that a log of
    // any density makes a small file and the map's points stay the only elements of their kind.
    const double cell = o.format == FigureFormat::Png ? std::max(1.0, std::round(long_side / 1000))
                                                      : long_side / 1000;
    const int columns = static_cast<int>(std::ceil(plot_w / cell)) + 1;
    const int rows = static_cast<int>(std::ceil(plot_h / cell)) + 1;
    cairo_surface_t* layer = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, columns, rows);
    if (cairo_surface_status(layer) == CAIRO_STATUS_SUCCESS) {
        cairo_surface_flush(layer);
        unsigned char* pixels = cairo_image_surface_get_data(layer);
        const int stride = cairo_image_surface_get_stride(layer);
        const std::uint32_t grey = 0xff000000u | (std::uint32_t{kSampleColour.r} << 16) |
                                   (std::uint32_t{kSampleColour.g} << 8) | kSampleColour.b;
        for (const Eigen::Vector2d& p : samples) {
            const int cx =
                std::clamp(static_cast<int>((p.x() - lo.x()) * scale / cell), 0, columns - 1);
            const int cy =
                std::clamp(static_cast<int>((hi.y() - p.y()) * scale / cell), 0, rows - 1);
            reinterpret_cast<std::uint32_t*>(pixels +
                                             static_cast<std::ptrdiff_t>(cy) * stride)[cx] = grey;
        }
        cairo_surface_mark_dirty(layer);
        cairo_save(cr);
        cairo_translate(cr, left, top);
        cairo_scale(cr, cell, cell);
        cairo_set_source_surface(cr, layer, 0, 0);
        cairo_pattern_set_filter(cairo_get_source(cr), CAIRO_FILTER_NEAREST);
        cairo_paint(cr);
        cairo_restore(cr);
    }
    const cairo_status_t layer_status = cairo_surface_status(layer);
    cairo_surface_destroy(layer);
    if (layer_status != CAIRO_STATUS_SUCCESS)
        throw std::runtime_error(std::string("map picture: ") +
                                 cairo_status_to_string(layer_status));

    // The map: one fill per point, so that each point is an element of its own in SVG.
    const double radius = std::max(o.format == FigureFormat::Png ? 1.6 : 0.0, long_side / 1300);
    set_colour(cr, kMapPointColour);
    for (const Eigen::Vector2d& p : points) {
        cairo_new_sub_path(cr);
        cairo_arc(cr, px(p.x()), py(p.y()), radius, 0, 2 * M_PI);
        cairo_fill(cr);
    }

    const double thin = std::max(1.0, f / 14);
    if ((lo.array() <= 0).all() && (hi.array() >= 0).all()) {
        const double arm = 0.6 * f, ox = px(0), oy = py(0);
        cairo_move_to(cr, ox - arm, oy);
        cairo_line_to(cr, ox + arm, oy);
        cairo_move_to(cr, ox, oy - arm);
        cairo_line_to(cr, ox, oy + arm);
        set_colour(cr, kOriginColour);
        cairo_set_line_width(cr, 1.5 * thin);
        cairo_stroke(cr);
    }

    set_colour(cr, kInk);
    cairo_set_line_width(cr, thin);
    add_frame_and_ticks(cr, left, top, plot_w, plot_h, device(x_ticks, px), device(y_ticks, py),
                        tick);
    cairo_stroke(cr);
    set_font(cr, f);
    for (const double t : x_ticks)
        draw_text(cr, number_label(t), px(t), top + plot_h + tick + gap, 0.5, 1);
    for (const double t : y_ticks)
        draw_text(cr, number_label(t), left - tick - gap, py(t), 1, 0.5);
    // The scale bar, at most a quarter of the frame's width, below the frame's right end where
    // it hides no data; the x title is centred under the frame unless the bar is in the way.
    const double bar_metres = scale_bar_length(0.25 * extent.x());
    const std::string bar_label = length_label(bar_metres);
    const double bar = bar_metres * scale, bar_thickness = 0.3 * f;
    const double row_top = top + plot_h + tick + 2.5 * gap + f;  // the second row of text
    const double bar_x = left + plot_w - bar;
    const double bar_middle = row_top + 0.5 * digit_height(cr);
    cairo_rectangle(cr, bar_x, bar_middle - bar_thickness / 2, bar, bar_thickness);
    cairo_fill(cr);
    draw_text(cr, bar_label, bar_x - gap, bar_middle, 1, 0.5);
    const std::string x_title = "x (m)";
    const double free_right = bar_x - 2 * gap - text_width(cr, bar_label) - f;
    const double title_width = text_width(cr, x_title);
    double title_x = left + plot_w / 2;
    if (title_x + title_width / 2 > free_right)
        title_x = std::max(0.5 * (left + free_right), left + title_width / 2);
    draw_text(cr, x_title, title_x, row_top, 0.5, 1);
    draw_vertical_text(cr, "y (m)", pad + 0.5 * f, top + plot_h / 2);
    return canvas.finish();
}

}  // namespace samplemap
