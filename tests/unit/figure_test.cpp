// Map pictures and line charts, read back as a viewer would: PNG pixels, SVG elements, PDF.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <random>
#include <stdexcept>

#include "figure_files.h"
#include "samplemap/output/figure.h"
#include "samplemap/output/line_chart.h"
#include "samplemap/output/map_picture.h"
#include "test_data.h"

namespace {

using samplemap::ChartOptions;
using samplemap::ChartSeries;
using samplemap::FigureFormat;
using samplemap::kMapPointColour;
using samplemap::MapPictureOptions;
using samplemap::Rgb;
using samplemap::test::decode_png;
using samplemap::test::near;
using samplemap::test::Pixels;
using samplemap::test::read_svg;
using Points = std::vector<Eigen::Vector2d>;

constexpr Rgb kWhite{255, 255, 255};

std::string map_in(FigureFormat format, const Points& background, const Points& map) {
    MapPictureOptions options;
    options.format = format;
    options.png_long_side = 800;
    return samplemap::map_picture(background, map, options);
}

/// Centres of the 4-connected blobs of pixels near `colour`.
std::vector<Eigen::Vector2d> blobs(const Pixels& p, Rgb colour) {
    std::vector<int> seen(p.rgb.size(), 0);
    std::vector<Eigen::Vector2d> centres;
    for (int y = 0; y < p.height; ++y)
        for (int x = 0; x < p.width; ++x) {
            if (seen[y * p.width + x] || !near(p.at(x, y), colour, 60)) continue;
            Eigen::Vector2d sum(0, 0);
            int n = 0;
            std::vector<std::pair<int, int>> stack = {{x, y}};
            seen[y * p.width + x] = 1;
            while (!stack.empty()) {
                const auto [cx, cy] = stack.back();
                stack.pop_back();
                sum += Eigen::Vector2d(cx, cy), ++n;
                for (const auto& [dx, dy] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
                    const int nx = cx + dx, ny = cy + dy;
                    if (nx < 0 || ny < 0 || nx >= p.width || ny >= p.height) continue;
                    if (seen[ny * p.width + nx] || !near(p.at(nx, ny), colour, 60)) continue;
                    seen[ny * p.width + nx] = 1;
                    stack.push_back({nx, ny});
                }
            }
            centres.push_back(sum / n);
        }
    return centres;
}

int count_near(const Pixels& p, Rgb colour, int tolerance = 24) {
    int n = 0;
    for (const Rgb& c : p.rgb)
        n += near(c, colour, tolerance);
    return n;
}

TEST(FigureFormat, IsParsedFromItsExtension) {
    for (const FigureFormat f : {FigureFormat::Png, FigureFormat::Svg, FigureFormat::Pdf})
        EXPECT_EQ(samplemap::parse_figure_format(samplemap::figure_format_name(f)), f);
    EXPECT_FALSE(samplemap::parse_figure_format("PNG"));
    EXPECT_FALSE(samplemap::parse_figure_format("ply"));
    EXPECT_FALSE(samplemap::parse_figure_format(""));
}

TEST(ScaleBar, IsARoundLengthNoLongerThanAllowed) {
    EXPECT_DOUBLE_EQ(samplemap::scale_bar_length(7.3), 5);
    EXPECT_DOUBLE_EQ(samplemap::scale_bar_length(10), 10);
    EXPECT_DOUBLE_EQ(samplemap::scale_bar_length(0.031), 0.02);
    EXPECT_DOUBLE_EQ(samplemap::scale_bar_length(1999), 1000);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> exponent(-4, 6);
    for (int i = 0; i < 200; ++i) {
        const double max_length = std::pow(10.0, exponent(rng));
        const double bar = samplemap::scale_bar_length(max_length);
        EXPECT_LE(bar, max_length * (1 + 1e-12));
        EXPECT_GT(bar, max_length / 2.5 * (1 - 1e-12));  // the next round length is too long
        const double mantissa = bar / std::pow(10.0, std::floor(std::log10(bar) + 1e-12));
        EXPECT_TRUE(std::abs(mantissa - 1) < 1e-9 || std::abs(mantissa - 2) < 1e-9 ||
                    std::abs(mantissa - 5) < 1e-9)
            << bar;
    }
    EXPECT_THROW(samplemap::scale_bar_length(0), std::invalid_argument);
    EXPECT_THROW(samplemap::scale_bar_length(std::nan("")), std::invalid_argument);
}

TEST(MapPicture, PngShowsThePointsNorthUpWithEqualAspect) {
    // Three map points: east of the first by 10 m, north of it by 5 m.
    const Points map = {{2, 3}, {12, 3}, {2, 8}};
    for (const int side : {400, 1000}) {
        MapPictureOptions options;
        options.png_long_side = side;
        const std::string png = samplemap::map_picture({}, map, options);
        ASSERT_EQ(png.substr(0, 8), "\x89PNG\r\n\x1a\n");
        const Pixels p = decode_png(png);
        EXPECT_EQ(std::max(p.width, p.height), side);
        EXPECT_GT(p.width, p.height);  // the map is wider than tall
        EXPECT_EQ(p.at(0, 0), kWhite);
        EXPECT_EQ(p.at(p.width - 1, 0), kWhite);
        const auto dots = blobs(p, kMapPointColour);
        ASSERT_EQ(dots.size(), 3u);
        // Found top to bottom: the northern point first, then the south-west and south-east.
        const Eigen::Vector2d east = dots[2] - dots[1], north = dots[0] - dots[1];
        EXPECT_NEAR(east.y(), 0, 1.0);
        EXPECT_GT(east.x(), 0);
        EXPECT_NEAR(north.x(), 0, 1.0);
        EXPECT_LT(north.y(), 0);  // north is up
        EXPECT_NEAR(east.norm() / north.norm(), 2.0, 0.05);
    }
}

TEST(MapPicture, SamplesAreLightGreyUnderTheMap) {
    std::mt19937 rng(3);
    const Points samples = samplemap::test::uniform_points(rng, 2000, -5, 5);
    const Points map(samples.begin(), samples.begin() + 20);
    const Pixels with = decode_png(map_in(FigureFormat::Png, samples, map));
    const Pixels without = decode_png(map_in(FigureFormat::Png, {}, map));
    // Label edges hold some such greys too: the samples are the difference.
    EXPECT_GT(count_near(with, {180, 180, 180}, 4) - count_near(without, {180, 180, 180}, 4), 1000);
    EXPECT_EQ(blobs(without, kMapPointColour).size(), 20u);
}

TEST(MapPicture, SvgHoldsOneElementPerMapPoint) {
    std::mt19937 rng(11);
    for (const std::size_t k : {1u, 37u, 500u}) {
        const Points samples = samplemap::test::uniform_points(rng, 3000, -20, 30);
        const Points map = samplemap::test::every_nth(samples, samples.size() / k);
        const auto svg = read_svg(map_in(FigureFormat::Svg, samples, map));
        ASSERT_TRUE(svg.parsed);
        EXPECT_EQ(svg.root, "svg");
        EXPECT_EQ(svg.paths_filled_with(kMapPointColour), static_cast<int>(map.size()));
        EXPECT_EQ(svg.images, 1);  // the samples
    }
    const auto bare = read_svg(map_in(FigureFormat::Svg, {}, {{0, 0}, {1, 1}}));
    EXPECT_TRUE(bare.parsed);
    EXPECT_EQ(bare.paths_filled_with(kMapPointColour), 2);
}

TEST(MapPicture, PdfIsAPdf) {
    const std::string pdf = map_in(FigureFormat::Pdf, {{0, 0}, {3, 1}}, {{3, 1}});
    EXPECT_EQ(pdf.substr(0, 5), "%PDF-");
    EXPECT_NE(pdf.find("%%EOF", pdf.size() - 16), std::string::npos);
}

TEST(MapPicture, DegenerateInputStillDrawsOrIsRefused) {
    const double nan = std::nan(""), inf = std::numeric_limits<double>::infinity();
    const std::vector<Points> cases = {{},
                                       {{4, 4}},
                                       {{1, 1}, {1, 1}, {1, 1}},
                                       {{0, 0}, {100, 0}},  // no height at all
                                       {{1e8, -1e8}, {-1e8, 1e8}}};
    for (const Points& map : cases)
        for (const FigureFormat f : {FigureFormat::Png, FigureFormat::Svg, FigureFormat::Pdf}) {
            std::string bytes;
            ASSERT_NO_THROW(bytes = map_in(f, map, map)) << map.size();
            EXPECT_GT(bytes.size(), 100u);
            if (f == FigureFormat::Svg) {
                EXPECT_EQ(read_svg(bytes).paths_filled_with(kMapPointColour),
                          static_cast<int>(map.size()));
            }
            if (f == FigureFormat::Png) {
                const Pixels p = decode_png(bytes);
                EXPECT_EQ(std::max(p.width, p.height), 800);
            }
        }
    // Non-finite points are left out; the rest is drawn.
    const auto svg = read_svg(map_in(FigureFormat::Svg, {{nan, 0}, {0, inf}, {1, 2}},
                                     {{nan, nan}, {1, 2}, {inf, -inf}, {2, 3}}));
    EXPECT_EQ(svg.paths_filled_with(kMapPointColour), 2);
    EXPECT_THROW(map_in(FigureFormat::Png, {}, {{0, 0}, {1e10, 0}}), std::invalid_argument);
    MapPictureOptions options;
    options.png_long_side = 100;
    EXPECT_THROW(samplemap::map_picture({}, {{0, 0}}, options), std::invalid_argument);
    options = {};
    options.format = FigureFormat::Svg;
    options.vector_long_side_mm = nan;
    EXPECT_THROW(samplemap::map_picture({}, {{0, 0}}, options), std::invalid_argument);
}

TEST(MapPicture, RealMapSvgCountsItsPoints) {
    const std::string intel = samplemap::test::carmen_log("intel");
    SAMPLEMAP_REQUIRE_FILE(intel);
    const Points& samples = samplemap::test::carmen_samples("intel");
    const Points map = samplemap::test::every_nth(samples, 97);
    const auto svg = read_svg(map_in(FigureFormat::Svg, samples, map));
    ASSERT_TRUE(svg.parsed);
    EXPECT_EQ(svg.paths_filled_with(kMapPointColour), static_cast<int>(map.size()));
}

TEST(NiceTicks, AreRoundNumbersCoveringTheRange) {
    using samplemap::nice_ticks;
    EXPECT_EQ(nice_ticks(0, 10, 5), (std::vector<double>{0, 2, 4, 6, 8, 10}));
    EXPECT_EQ(nice_ticks(83000, 235000, 6), (std::vector<double>{100000, 150000, 200000}));
    const std::vector<double> around_zero = nice_ticks(-0.3, 0.3, 6);  // steps of 0.1
    ASSERT_EQ(around_zero.size(), 7u);
    EXPECT_NEAR(around_zero.front(), -0.3, 1e-12);
    EXPECT_NEAR(around_zero[3], 0.0, 1e-12);
    EXPECT_TRUE(nice_ticks(1, 1).empty());
    EXPECT_TRUE(nice_ticks(0, std::nan("")).empty());
    EXPECT_LT(nice_ticks(1e17, 1e17 + 64, 6).size(), 1000u);  // beyond double's integers
}

TEST(LogTicks, ArePowersOfTenOrOneTwoFive) {
    using samplemap::log_ticks;
    EXPECT_EQ(log_ticks(0.5, 2000), (std::vector<double>{1, 10, 100, 1000}));
    EXPECT_EQ(log_ticks(3, 60), (std::vector<double>{5, 10, 20, 50}));
    EXPECT_EQ(log_ticks(1e-30, 1e30).size(), 7u);  // every tenth decade: 1e-30, 1e-20, ...
    EXPECT_EQ(log_ticks(1e-3, 1e16).size(), 10u);  // every second: 1e-2, 1, ..., 1e16
    EXPECT_GE(log_ticks(3, 4).size(), 2u);         // no 1-2-5 inside: linear ticks
    EXPECT_TRUE(log_ticks(0, 10).empty());
    EXPECT_TRUE(log_ticks(10, 1).empty());
}

TEST(LineChart, DrawsEachSeriesInItsColourAndClipsToTheRanges) {
    ChartSeries rising{"up", {{0, 0}, {10, 10}}, Eigen::Vector2d(5, 5), "middle"};
    ChartSeries flat{"flat", {{0, 3}, {10, 3}}, std::nullopt, ""};
    ChartOptions options;
    options.width = 400, options.height = 300;
    options.title = "Two lines";
    options.x_label = "x", options.y_label = "y";
    const Pixels both = decode_png(samplemap::line_chart({rising, flat}, options));
    EXPECT_EQ(both.width, 400);
    EXPECT_EQ(both.height, 300);
    // Antialiased strokes 1.5 px wide: few pixels are exactly the colour, many are close (and
    // no grey of the text is within 40 of any colour of the palette).
    const int first = count_near(both, samplemap::chart_style(0).colour, 40);
    const int second = count_near(both, samplemap::chart_style(1).colour, 40);
    EXPECT_GT(first, 200);  // a diagonal across the plot, its marker and its legend stroke
    EXPECT_GT(second, 200);
    EXPECT_EQ(count_near(both, samplemap::chart_style(2).colour, 40), 0);  // no third series

    // Shown only up to y = 2, the flat line at 3 is clipped away: only its legend stroke stays.
    options.y_range = Eigen::Vector2d(0, 2);
    const Pixels clipped = decode_png(samplemap::line_chart({rising, flat}, options));
    EXPECT_LT(count_near(clipped, samplemap::chart_style(1).colour, 40), second / 3);
    EXPECT_GT(count_near(clipped, samplemap::chart_style(1).colour, 40), 0);
}

TEST(LineChart, EverySeriesHasAStyleOfItsOwn) {
    using samplemap::chart_style;
    for (std::size_t a = 0; a < samplemap::kMaxChartSeries; ++a) {
        // Told apart from every grey: the ink, its antialiased edges, the grid, the paper.
        for (int g = 0; g < 256; ++g) {
            const auto v = static_cast<std::uint8_t>(g);
            EXPECT_FALSE(near(chart_style(a).colour, Rgb{v, v, v}, 40)) << a << " " << g;
        }
        for (std::size_t b = 0; b < a; ++b) {
            const bool same_colour = chart_style(a).colour == chart_style(b).colour;
            const bool same_shape = chart_style(a).shape == chart_style(b).shape;
            EXPECT_FALSE(same_colour && same_shape) << a << " " << b;
            if (a < 8) {
                EXPECT_FALSE(same_colour) << a << " " << b;
                EXPECT_FALSE(same_shape) << a << " " << b;
            }
        }
    }
    // More series than styles is refused, loudly.
    const std::vector<ChartSeries> too_many(samplemap::kMaxChartSeries + 1,
                                            ChartSeries{"s", {{0, 0}, {1, 1}}, std::nullopt, ""});
    EXPECT_THROW(samplemap::line_chart(too_many, {}), std::invalid_argument);
}

using SvgPath = samplemap::test::SvgContents::Path;

struct Box {
    double x0, y0, x1, y1;
    bool meets(const Box& o) const { return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1; }
};

Box box_of(const std::vector<std::pair<double, double>>& points) {
    Box b{1e300, 1e300, -1e300, -1e300};
    for (const auto& [x, y] : points)
        b = {std::min(b.x0, x), std::min(b.y0, y), std::max(b.x1, x), std::max(b.y1, y)};
    return b;
}

std::optional<Rgb> colour_of(const std::string& svg_colour) {
    Rgb c;
    if (!samplemap::test::parse_svg_colour(svg_colour, c)) return std::nullopt;
    return c;
}

/// The plot's frame (the first closed path stroked in ink) and the legend's (the closed path
/// stroked in the grid's grey), as drawn in an SVG chart.
struct Frames {
    Box plot, legend;
};

std::optional<Frames> frames_of(const samplemap::test::SvgContents& svg) {
    std::optional<Box> plot, legend;
    for (const SvgPath& p : svg.paths) {
        const auto stroke = colour_of(p.stroke);
        if (!p.closed || !stroke || !p.fill.empty()) continue;
        if (*stroke == Rgb{30, 30, 30} && !plot && p.points.size() >= 4)
            plot = box_of({p.points.begin(), p.points.begin() + 4});  // without the ticks
        if (*stroke == Rgb{225, 225, 225}) legend = box_of(p.points);
    }
    if (!plot || !legend) return std::nullopt;
    return Frames{*plot, *legend};
}

/// A marker's outline as drawn: its points about its centre, in units of its size, rounded.
std::vector<std::pair<long, long>> outline(const SvgPath& path) {
    const Box b = box_of(path.points);
    const double cx = (b.x0 + b.x1) / 2, cy = (b.y0 + b.y1) / 2;
    const double size = std::max(b.x1 - b.x0, b.y1 - b.y0);
    std::vector<std::pair<long, long>> out;
    for (const auto& [x, y] : path.points)
        out.emplace_back(std::lround(20 * (x - cx) / size), std::lround(20 * (y - cy) / size));
    return out;
}

/// Whether two outlines are one shape: as many points, each within rounding of the other.
bool same_outline(const std::vector<std::pair<long, long>>& a,
                  const std::vector<std::pair<long, long>>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (std::abs(a[i].first - b[i].first) > 1 || std::abs(a[i].second - b[i].second) > 1)
            return false;
    return true;
}

// The charts as a reader sees them: every series in a colour and marker shape of its own, and
// the legend outside the plot, for a few series and for the most a chart draws, with long
// labels, at the smallest size the app draws charts in.
TEST(LineChart, SvgShowsEachSeriesInItsStyleAndTheLegendOutsideThePlot) {
    for (const std::size_t count : {std::size_t{3}, std::size_t{8}, samplemap::kMaxChartSeries}) {
        std::vector<ChartSeries> series;
        for (std::size_t k = 0; k < count; ++k) {
            ChartSeries s;
            s.label = "series " + std::to_string(k) + " with a label far too long for any legend";
            for (int i = 0; i <= 40; ++i)  // across the whole plot, legend corners included
                s.points.emplace_back(i, std::sin(0.3 * i + static_cast<double>(k)) * (k + 1));
            series.push_back(s);
        }
        ChartOptions options;
        options.format = FigureFormat::Svg;
        options.width = 720, options.height = 450;
        options.title = "Many series";
        options.x_label = "x", options.y_label = "y";
        const auto svg = read_svg(samplemap::line_chart(series, options));
        ASSERT_TRUE(svg.parsed);
        const auto frames = frames_of(svg);
        ASSERT_TRUE(frames) << count;
        const Box plot = frames->plot, legend = frames->legend;
        EXPECT_FALSE(plot.meets(legend)) << count;
        EXPECT_TRUE(legend.x0 > plot.x1 || legend.y0 > plot.y1) << count;  // beside or below
        EXPECT_LE(legend.x1, options.width);
        EXPECT_LE(legend.y1, options.height);

        // Each style's markers, found by their colour: one outline per series of that colour,
        // in the plot and once in the legend; the first eight outlines all differ.
        std::vector<std::vector<std::pair<long, long>>> first_shapes;
        for (std::size_t k = 0; k < count; ++k) {
            const samplemap::ChartStyle style = samplemap::chart_style(k);
            std::size_t same_colour = 0;
            for (std::size_t j = 0; j < count; ++j)
                same_colour += samplemap::chart_style(j).colour == style.colour;
            std::size_t in_plot = 0, in_legend = 0;
            std::vector<std::vector<std::pair<long, long>>> outlines;
            for (const SvgPath& p : svg.paths) {
                const auto fill = colour_of(p.fill);
                if (!fill || *fill != style.colour) continue;
                const Box b = box_of(p.points);
                in_plot += b.meets(plot), in_legend += b.meets(legend);
                const auto here = outline(p);
                if (std::none_of(outlines.begin(), outlines.end(),
                                 [&](const auto& o) { return same_outline(o, here); }))
                    outlines.push_back(here);
            }
            EXPECT_GE(in_plot, 5 * same_colour) << "series " << k;
            EXPECT_EQ(in_legend, same_colour) << "series " << k;
            EXPECT_EQ(outlines.size(), same_colour) << "series " << k;
            if (k < 8 && count <= 9) {  // each colour one series' own
                for (const auto& other : first_shapes)
                    EXPECT_FALSE(same_outline(outlines.front(), other)) << "series " << k;
                first_shapes.push_back(outlines.front());
            }
        }
        if (count == 8) {
            EXPECT_EQ(first_shapes.size(), 8u);
        }
    }
}

// Two columns of long labels beside a 400-wide plot would leave it too narrow.
TEST(LineChart, ALegendTooWideBesideThePlotGoesBelowIt) {
    std::vector<ChartSeries> series;
    for (std::size_t k = 0; k < samplemap::kMaxChartSeries; ++k)
        series.push_back({"a label long enough to fill much of the chart " + std::to_string(k),
                          {{0, 0}, {1, static_cast<double>(k)}},
                          std::nullopt,
                          ""});
    ChartOptions options;
    options.format = FigureFormat::Svg;
    options.width = 400, options.height = 600;
    options.x_label = "x";
    const auto frames = frames_of(read_svg(samplemap::line_chart(series, options)));
    ASSERT_TRUE(frames);
    EXPECT_GT(frames->legend.y0, frames->plot.y1);
    EXPECT_LE(frames->legend.y1, options.height);
    // Where even below is too small, the chart is refused rather than drawn over.
    options.height = 150;
    EXPECT_THROW(samplemap::line_chart(series, options), std::invalid_argument);
}

TEST(LineChart, LogAxesSkipWhatTheyCannotShow) {
    ChartSeries memory{"memory", {}, std::nullopt, ""};
    for (double r = 0.01; r < 1; r *= 1.5)
        memory.points.emplace_back(r, 1e3 / (r * r));
    memory.points.emplace_back(0, 5);  // not on a log axis: breaks the line, no error
    memory.points.emplace_back(2, -1);
    ChartOptions options;
    options.log_x = options.log_y = true;
    const Pixels p = decode_png(samplemap::line_chart({memory}, options));
    EXPECT_EQ(p.width, 960);
    EXPECT_GT(count_near(p, samplemap::chart_style(0).colour), 500);
    options.y_range = Eigen::Vector2d(0, 10);
    EXPECT_THROW(samplemap::line_chart({memory}, options), std::invalid_argument);
}

TEST(LineChart, VectorFormatsAndImpossibleFrames) {
    ChartSeries s{"s", {{1, 1}, {2, 4}, {3, 9}}, Eigen::Vector2d(2, 4), "k* = 2"};
    ChartOptions options;
    options.format = FigureFormat::Svg;
    const auto svg = read_svg(samplemap::line_chart({s}, options));
    EXPECT_TRUE(svg.parsed);
    EXPECT_EQ(svg.root, "svg");
    options.format = FigureFormat::Pdf;
    EXPECT_EQ(samplemap::line_chart({s}, options).substr(0, 5), "%PDF-");

    options = {};
    options.x_range = Eigen::Vector2d(1, 0);
    EXPECT_THROW(samplemap::line_chart({}, options), std::invalid_argument);
    options = {};
    options.y_range = Eigen::Vector2d(0, std::numeric_limits<double>::infinity());
    EXPECT_THROW(samplemap::line_chart({}, options), std::invalid_argument);
    options = {};
    options.width = 50;
    EXPECT_THROW(samplemap::line_chart({}, options), std::invalid_argument);
    options = {};
    EXPECT_NO_THROW(samplemap::line_chart({}, options));  // an empty chart is still a chart
    ChartSeries one{"one", {{5, 5}}, std::nullopt, ""};   // a single point: a range of zero
    EXPECT_EQ(decode_png(samplemap::line_chart({one}, options)).width, 960);
}

}  // namespace
