// Line charts: tick choice, and what the picture holds, decoded from the PNG again.
#include "samplemap/output/line_chart.h"

#include <gtest/gtest.h>
#include <zlib.h>

#include <cstdint>
#include <cstring>
#include <stdexcept>

namespace {

using samplemap::ChartOptions;
using samplemap::ChartSeries;
using samplemap::line_chart_png;
using samplemap::nice_ticks;

/// The RGB pixels of a PNG as samplemap's encoder writes it (8-bit RGB, filter 0 on each row).
struct Decoded {
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgb;
    int count(std::uint8_t r, std::uint8_t g, std::uint8_t b) const {
        int n = 0;
        for (std::size_t i = 0; i + 2 < rgb.size(); i += 3)
            n += rgb[i] == r && rgb[i + 1] == g && rgb[i + 2] == b;
        return n;
    }
};

std::uint32_t be32(const std::string& s, std::size_t at) {
    return (std::uint32_t(std::uint8_t(s[at])) << 24) |
           (std::uint32_t(std::uint8_t(s[at + 1])) << 16) |
           (std::uint32_t(std::uint8_t(s[at + 2])) << 8) | std::uint32_t(std::uint8_t(s[at + 3]));
}

Decoded decode(const std::string& png) {
    Decoded d;
    std::string idat;
    for (std::size_t at = 8; at + 8 <= png.size();) {
        const std::uint32_t length = be32(png, at);
        const std::string type = png.substr(at + 4, 4);
        if (type == "IHDR") d.width = int(be32(png, at + 8)), d.height = int(be32(png, at + 12));
        if (type == "IDAT") idat += png.substr(at + 8, length);
        at += 12 + length;
    }
    std::vector<std::uint8_t> raw(std::size_t(d.height) * (1 + 3 * std::size_t(d.width)));
    uLongf size = uLongf(raw.size());
    EXPECT_EQ(uncompress(raw.data(), &size, reinterpret_cast<const Bytef*>(idat.data()),
                         uLong(idat.size())),
              Z_OK);
    for (int y = 0; y < d.height; ++y) {
        const std::uint8_t* row = &raw[std::size_t(y) * (1 + 3 * std::size_t(d.width))];
        EXPECT_EQ(row[0], 0);
        d.rgb.insert(d.rgb.end(), row + 1, row + 1 + 3 * d.width);
    }
    return d;
}

TEST(NiceTicks, AreRoundNumbersCoveringTheRange) {
    EXPECT_EQ(nice_ticks(0, 10, 5), (std::vector<double>{0, 2, 4, 6, 8, 10}));
    EXPECT_EQ(nice_ticks(83000, 235000, 6), (std::vector<double>{100000, 150000, 200000}));
    const std::vector<double> around_zero = nice_ticks(-0.3, 0.3, 6);  // steps of 0.1
    ASSERT_EQ(around_zero.size(), 7u);
    EXPECT_NEAR(around_zero.front(), -0.3, 1e-12);
    EXPECT_NEAR(around_zero[3], 0.0, 1e-12);
    EXPECT_TRUE(nice_ticks(1, 1).empty());
    EXPECT_TRUE(nice_ticks(0, std::nan("")).empty());
}

TEST(LineChart, DrawsEachSeriesInItsColourAndClipsToTheRanges) {
    ChartSeries rising{"up", {{0, 0}, {10, 10}}, Eigen::Vector2d(5, 5)};
    ChartSeries flat{"flat", {{0, 3}, {10, 3}}, std::nullopt};
    ChartOptions options;
    options.width = 400, options.height = 300;
    options.title = "Two lines";
    const Decoded both = decode(line_chart_png({rising, flat}, options));
    EXPECT_EQ(both.width, 400);
    EXPECT_EQ(both.height, 300);
    const int blue = both.count(31, 119, 180), red = both.count(214, 39, 40);
    EXPECT_GT(blue, 200);  // a diagonal across the plot, its marker and its legend stroke
    EXPECT_GT(red, 200);
    EXPECT_EQ(both.count(44, 160, 44), 0);  // no third series

    // Shown only up to y = 2, the flat line at 3 is clipped away: only its legend stroke stays.
    options.y_range = Eigen::Vector2d(0, 2);
    const Decoded clipped = decode(line_chart_png({rising, flat}, options));
    EXPECT_LT(clipped.count(214, 39, 40), 80);
    EXPECT_GT(clipped.count(214, 39, 40), 0);
}

TEST(LineChart, RefusesImpossibleFrames) {
    ChartOptions options;
    options.x_range = Eigen::Vector2d(1, 0);
    EXPECT_THROW(line_chart_png({}, options), std::invalid_argument);
    options = {};
    options.width = 50;
    EXPECT_THROW(line_chart_png({}, options), std::invalid_argument);
    options = {};
    EXPECT_NO_THROW(line_chart_png({}, options));  // an empty chart is still a chart
}

}  // namespace
