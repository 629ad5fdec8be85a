// rawlog-reducer size end to end.
#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>
#include <string>
#include <vector>

#include "cli_runner.h"
#include "figure_files.h"
#include "samplemap/output/line_chart.h"
#include "test_data.h"

namespace {

using samplemap::test::parse_json;
using samplemap::test::rawlog_reducer;
using samplemap::test::scratch_dir;
using samplemap::test::slurp;

TEST(SizeCli, ReportsOptimalSizesAndWritesTheCurve) {
    const std::string seattle = samplemap::test::carmen_log("seattle");
    SAMPLEMAP_REQUIRE_FILE(seattle);
    const auto csv = (scratch_dir() / "curve.csv").string();
    const auto png = (scratch_dir() / "curve.png").string();
    const auto svg = (scratch_dir() / "curve.svg").string();
    const auto pdf = (scratch_dir() / "curve.pdf").string();
    const auto run =
        rawlog_reducer("size '" + seattle + "' --alpha 50,200 --max-size 5000 --csv '" + csv +
                       "' --png '" + png + "' --svg '" + svg + "' --pdf '" + pdf + "' --json");
    ASSERT_EQ(run.exit_code, 0) << run.err;
    const auto json = parse_json(run.out);
    EXPECT_EQ(json.at("max_size"), 5000) << run.out;
    EXPECT_EQ(json.at("outputs"), (std::vector<std::string>{csv, png, svg, pdf}));
    const std::string text = slurp(csv);
    EXPECT_EQ(text.rfind("k,squared_error_m2,bic_alpha_50,bic_alpha_200\n", 0), 0u);
    EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 5001);

    // Each alpha's k* is where its BIC_E column of the curve is lowest, and E(k*) is the curve's
    // value there, exactly (both are written to round trip).
    std::vector<std::vector<double>> rows;  // k, E, BIC_E(50), BIC_E(200)
    std::istringstream lines(text.substr(text.find('\n') + 1));
    for (std::string line; std::getline(lines, line);) {
        std::vector<double> row;
        std::istringstream cells(line);
        for (std::string cell; std::getline(cells, cell, ',');)
            row.push_back(std::stod(cell));
        ASSERT_EQ(row.size(), 4u) << line;
        rows.push_back(row);
    }
    const auto& sizes = json.at("optimal_sizes");
    ASSERT_EQ(sizes.size(), 2u) << run.out;
    const double alphas[] = {50, 200};
    for (std::size_t a = 0; a < 2; ++a) {
        EXPECT_EQ(sizes[a].at("alpha"), alphas[a]);
        ASSERT_TRUE(sizes[a].at("size").is_number_unsigned()) << run.out;
        const auto k = sizes[a].at("size").get<std::size_t>();
        ASSERT_GE(k, 1u);
        ASSERT_LE(k, 5000u);
        const auto lowest = std::min_element(rows.begin(), rows.end(),
                                             [&](auto& x, auto& y) { return x[2 + a] < y[2 + a]; });
        EXPECT_EQ(k, static_cast<std::size_t>((*lowest)[0])) << "alpha " << alphas[a];
        EXPECT_EQ(sizes[a].at("squared_error_m2").get<double>(), rows[k - 1][1]);
    }
    EXPECT_GT(sizes[0].at("size"), 1);
    EXPECT_LT(sizes[0].at("size"), sizes[1].at("size"));  // a larger alpha weighs E more
    const std::string picture = slurp(png);
    ASSERT_GT(picture.size(), 24u);
    EXPECT_EQ(picture.substr(0, 8), "\x89PNG\r\n\x1a\n");
    const samplemap::test::Pixels pixels = samplemap::test::decode_png(picture);
    EXPECT_EQ(pixels.width, 960);
    EXPECT_EQ(pixels.height, 600);
    EXPECT_TRUE(samplemap::test::read_svg(slurp(svg)).parsed);
    EXPECT_EQ(slurp(pdf).substr(0, 5), "%PDF-");
}

// reduce's size=auto is size's k* at alpha 200 over half the samples, the same seed: fps takes
// it exactly, and both commands name it. A bad size text is refused naming auto too.
TEST(SizeCli, ReduceSizeAutoIsTheSizeCommandsEstimate) {
    const std::string seattle = samplemap::test::carmen_log("seattle");
    SAMPLEMAP_REQUIRE_FILE(seattle);
    const auto estimate =
        rawlog_reducer("size '" + seattle + "' --alpha 200 --max-size 50% --seed 3 --json");
    ASSERT_EQ(estimate.exit_code, 0) << estimate.err;
    const auto k = parse_json(estimate.out).at("optimal_sizes").at(0).at("size");
    const auto out = (scratch_dir() / "auto.samplemap").string();
    const auto run = rawlog_reducer("reduce '" + seattle +
                                    "' --reducer fps --size auto --seed 3 -o '" + out + "' --json");
    ASSERT_EQ(run.exit_code, 0) << run.err;
    const auto json = parse_json(run.out);
    EXPECT_EQ(json.at("target_size"), k) << run.out;
    EXPECT_EQ(json.at("size"), k) << run.out;
    const auto refused = (scratch_dir() / "refused.samplemap").string();
    const auto bad =
        rawlog_reducer("reduce '" + seattle + "' --reducer fps --size autox -o '" + refused + "'");
    EXPECT_EQ(bad.exit_code, 2) << bad.err;
    EXPECT_NE(bad.err.find("or auto, got 'autox'"), std::string::npos) << bad.err;
    EXPECT_FALSE(samplemap::test::fs::exists(refused));
}

TEST(SizeCli, RefusesBadOptions) {
    const std::string seattle = samplemap::test::carmen_log("seattle");
    SAMPLEMAP_REQUIRE_FILE(seattle);
    for (const std::string bad : {" --alpha -1", " --alpha x", " --max-size 0", " --max-size 200%"})
        EXPECT_EQ(rawlog_reducer("size '" + seattle + "'" + bad).exit_code, 2) << bad;
    // More alphas than a chart has styles for: refused when charted, before any work.
    std::string alphas;
    for (std::size_t a = 0; a <= samplemap::kMaxChartSeries; ++a)
        alphas += (alphas.empty() ? "" : ",") + std::to_string(10 + a);
    const std::string png = (samplemap::test::scratch_dir() / "bic.png").string();
    const auto charted =
        rawlog_reducer("size '" + seattle + "' --alpha " + alphas + " --png '" + png + "'");
    EXPECT_EQ(charted.exit_code, 2) << charted.err;
    EXPECT_NE(charted.err.find("--alpha: a chart draws at most"), std::string::npos) << charted.err;
    EXPECT_FALSE(samplemap::test::fs::exists(png));
}

}  // namespace
