// A cairo surface of any FigureFormat whose bytes end up in a std::string, and the text
// helpers the pictures and charts share.
#pragma once

#include <cairo.h>

#include <string>
#include <vector>

#include "samplemap/output/figure.h"

namespace samplemap::output_detail {

/// Owns a surface and its context. Width and height are pixels for PNG, points otherwise.
class Canvas {
  public:
    Canvas(FigureFormat format, double width, double height);
    ~Canvas();
    Canvas(const Canvas&) = delete;
    Canvas& operator=(const Canvas&) = delete;

    cairo_t* context() const { return context_; }
    /// Ends drawing and returns the file's bytes; throws std::runtime_error if cairo failed.
    std::string finish();

  private:
    FigureFormat format_;
    std::string bytes_;  // the vector surfaces write here as they go
    cairo_surface_t* surface_ = nullptr;
    cairo_t* context_ = nullptr;
};

void set_colour(cairo_t* cr, Rgb colour, double alpha = 1.0);

/// The device positions of axis values, through `to_device` (a lambda of the figure's
/// scales).
template <class ToDevice>
std::vector<double> device(const std::vector<double>& values, const ToDevice& to_device) {
    std::vector<double> out;
    out.reserve(values.size());
    for (const double v : values)
        out.push_back(to_device(v));
    return out;
}

/// Adds to the path the plot frame (left, top, width, height) and its outward tick marks of
/// length `tick`, at the device positions `x_at` along the bottom edge and `y_at` along the
/// left edge; the caller strokes.
void add_frame_and_ticks(cairo_t* cr, double left, double top, double width, double height,
                         const std::vector<double>& x_at, const std::vector<double>& y_at,
                         double tick);

/// Selects the sans-serif face used for every label, at `size` units.
void set_font(cairo_t* cr, double size, bool bold = false);

double text_width(cairo_t* cr, const std::string& text);

/// The height of a digit in the current font: labels are placed on it, not on their own ink,
/// so that a row of labels shares one baseline.
double digit_height(cairo_t* cr);

/// Draws `text` with its anchor at (x, y): `across` 0, 0.5, 1 puts it left, centre, right of
/// the anchor's edge; `up` 0, 0.5, 1 puts the anchor on its baseline, middle, top.
void draw_text(cairo_t* cr, const std::string& text, double x, double y, double across, double up);

/// `text` turned a quarter anticlockwise, centred on (x, y): for vertical axis titles.
void draw_vertical_text(cairo_t* cr, const std::string& text, double x, double y);

/// A tick label: "%g" of the value, with -0 shown as 0.
std::string number_label(double value);

}  // namespace samplemap::output_detail
