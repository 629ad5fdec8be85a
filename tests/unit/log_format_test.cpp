#include <gtest/gtest.h>

#include "io/log_format.h"

namespace {

using samplemap::detect_format;
using samplemap::LogFormat;

TEST(LogFormat, RecognisesCarmenText) {
    EXPECT_EQ(detect_format("# CARMEN log\nFLASER 1 1.0 0 0 0 0 0 0\n").format, LogFormat::Carmen);
    EXPECT_EQ(detect_format("\n\nPARAM robot_front_laser_max 81 h 0\n").format, LogFormat::Carmen);
    EXPECT_EQ(detect_format("ROBOTLASER1 0 0 0").format, LogFormat::Carmen);
}

TEST(LogFormat, RecognisesMrptArchivesByTheirFirstClass) {
    const std::string simplemap =
        "\x8a"
        "CSimpleMap\x01";
    const auto d = detect_format(simplemap);
    EXPECT_EQ(d.format, LogFormat::MrptArchive);
    EXPECT_EQ(d.first_class, "CSimpleMap");
    EXPECT_EQ(detect_format("\x8d"
                            "CSensoryFrame\x02")
                  .first_class,
              "CSensoryFrame");
    const std::string old_layout(
        "\x16\0\0\0"
        "CSensFrameProbSequence\0\0\0\0",
        30);
    EXPECT_EQ(detect_format(old_layout).first_class, "CSensFrameProbSequence");
}

TEST(LogFormat, RejectsEverythingElse) {
    EXPECT_EQ(detect_format("").format, LogFormat::Unknown);
    EXPECT_EQ(detect_format("hello world\n").format, LogFormat::Unknown);
    EXPECT_EQ(detect_format("FLASERX 1 2 3").format, LogFormat::Unknown);
    EXPECT_EQ(detect_format(std::string("\x8a\x01\x02\x03garbage", 11)).format, LogFormat::Unknown);
    EXPECT_EQ(detect_format(std::string("\x00\xff\x13\x37", 4)).format, LogFormat::Unknown);
    EXPECT_EQ(detect_format("\x85"
                            "CPo")
                  .format,
              LogFormat::Unknown);  // name cut short
}

}  // namespace
