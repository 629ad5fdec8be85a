#include "output/canvas.h"

#include <cairo-pdf.h>
#include <cairo-svg.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace samplemap {

std::optional<FigureFormat> parse_figure_format(const std::string& name) {
    if (name == "png") return FigureFormat::Png;
    if (name == "svg") return FigureFormat::Svg;
    if (name == "pdf") return FigureFormat::Pdf;
    return std::nullopt;
}

const char* figure_format_name(FigureFormat format) {
    switch (format) {
        case FigureFormat::Png:
            return "png";
        case FigureFormat::Svg:
            return "svg";
        case FigureFormat::Pdf:
            return "pdf";
    }
    return "png";
}

namespace output_detail {
namespace {

cairo_status_t append_bytes(void* closure, const unsigned char* data, unsigned int length) {
    static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
    return CAIRO_STATUS_SUCCESS;
}

}  // namespace

Canvas::Canvas(FigureFormat format, double width, double height) : format_(format) {
    switch (format) {
        case FigureFormat::Png:
            surface_ = cairo_image_surface_create(CAIRO_FORMAT_RGB24, static_cast<int>(width),
                                                  static_cast<int>(height));
            break;
        case FigureFormat::Svg:
            surface_ = cairo_svg_surface_create_for_stream(append_bytes, &bytes_, width, height);
            break;
        case FigureFormat::Pdf:
            surface_ = cairo_pdf_surface_create_for_stream(append_bytes, &bytes_, width, height);
            break;
    }
    context_ = cairo_create(surface_);
    if (cairo_status(context_) != CAIRO_STATUS_SUCCESS) {
        const std::string reason = cairo_status_to_string(cairo_status(context_));
        cairo_destroy(context_);
        cairo_surface_destroy(surface_);
        throw std::runtime_error("drawing: " + reason);
    }
}

Canvas::~Canvas() {
    cairo_destroy(context_);
    cairo_surface_destroy(surface_);
}

std::string Canvas::finish() {
    cairo_status_t status = cairo_status(context_);
    if (status == CAIRO_STATUS_SUCCESS) {
        cairo_surface_flush(surface_);
        if (format_ == FigureFormat::Png)
            status = cairo_surface_write_to_png_stream(surface_, append_bytes, &bytes_);
        else
            cairo_surface_finish(surface_);  // writes the rest of the vector file
        if (status == CAIRO_STATUS_SUCCESS) status = cairo_surface_status(surface_);
    }
    if (status != CAIRO_STATUS_SUCCESS)
        throw std::runtime_error(std::string("drawing: ") + cairo_status_to_string(status));
    return std::move(bytes_);
}

void add_frame_and_ticks(cairo_t* cr, double left, double top, double width, double height,
                         const std::vector<double>& x_at, const std::vector<double>& y_at,
                         double tick) {
    cairo_rectangle(cr, left, top, width, height);
    for (const double x : x_at) {
        cairo_move_to(cr, x, top + height);
        cairo_line_to(cr, x, top + height + tick);
    }
    for (const double y : y_at) {
        cairo_move_to(cr, left - tick, y);
        cairo_line_to(cr, left, y);
    }
}

void set_colour(cairo_t* cr, Rgb colour, double alpha) {
    cairo_set_source_rgba(cr, colour.r / 255.0, colour.g / 255.0, colour.b / 255.0, alpha);
}

void set_font(cairo_t* cr, double size, bool bold) {
    cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL,
                           bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr, size);
}

double text_width(cairo_t* cr, const std::string& text) {
    cairo_text_extents_t extents;
    cairo_text_extents(cr, text.c_str(), &extents);
    return extents.x_advance;
}

double digit_height(cairo_t* cr) {
    cairo_text_extents_t extents;
    cairo_text_extents(cr, "0", &extents);
    return extents.height;
}

void draw_text(cairo_t* cr, const std::string& text, double x, double y, double across, double up) {
    cairo_move_to(cr, x - across * text_width(cr, text), y + up * digit_height(cr));
    cairo_show_text(cr, text.c_str());
    cairo_new_path(cr);
}

void draw_vertical_text(cairo_t* cr, const std::string& text, double x, double y) {
    cairo_save(cr);
    cairo_translate(cr, x, y);
    cairo_rotate(cr, -M_PI / 2);
    draw_text(cr, text, 0, 0, 0.5, 0.5);
    cairo_restore(cr);
}

std::string number_label(double value) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%g", value == 0 ? 0.0 : value);
    return buffer;
}

}  // namespace output_detail
}  // namespace samplemap
