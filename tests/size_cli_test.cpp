// rawlog-reducer size end to end.
#include <gtest/gtest.h>

#include <algorithm>

#include "cli_runner.h"
#include "figure_files.h"
#include "test_data.h"

namespace {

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
    EXPECT_NE(run.out.find("\"max_size\": 5000"), std::string::npos) << run.out;
    EXPECT_NE(run.out.find("{\"alpha\": 50, \"size\": "), std::string::npos) << run.out;
    const std::string text = slurp(csv);
    EXPECT_EQ(text.rfind("k,squared_error_m2,bic_alpha_50,bic_alpha_200\n", 0), 0u);
    EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 5001);
    const std::string picture = slurp(png);
    ASSERT_GT(picture.size(), 24u);
    EXPECT_EQ(picture.substr(0, 8), "\x89PNG\r\n\x1a\n");
    const samplemap::test::Pixels pixels = samplemap::test::decode_png(picture);
    EXPECT_EQ(pixels.width, 960);
    EXPECT_EQ(pixels.height, 600);
    EXPECT_TRUE(samplemap::test::read_svg(slurp(svg)).parsed);
    EXPECT_EQ(slurp(pdf).substr(0, 5), "%PDF-");
}

TEST(SizeCli, RefusesBadOptions) {
    const std::string seattle = samplemap::test::carmen_log("seattle");
    SAMPLEMAP_REQUIRE_FILE(seattle);
    for (const std::string bad : {" --alpha -1", " --alpha x", " --max-size 0", " --max-size 200%"})
        EXPECT_EQ(rawlog_reducer("size '" + seattle + "'" + bad).exit_code, 2) << bad;
}

}  // namespace
