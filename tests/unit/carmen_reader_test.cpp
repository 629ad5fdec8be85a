// CARMEN parsing on hand-written logs: beam geometry, no-return handling, errors.
#include <gtest/gtest.h>

#include <cmath>
#include <iomanip>
#include <sstream>
#include <string>

#include "samplemap/geometry/projection.h"
#include "samplemap/io/carmen_reader.h"
#include "samplemap/io/input_error.h"

namespace {

using samplemap::parse_carmen;
using samplemap::Scan;

constexpr double kPi = 3.14159265358979323846;

// A FLASER line with n beams all reading `range`, at pose (x, y, theta).
std::string flaser(int n, double range, double x = 0, double y = 0, double theta = 0) {
    std::ostringstream line;
    line << std::setprecision(17) << "FLASER " << n;
    for (int i = 0; i < n; ++i)
        line << ' ' << range;
    for (double v : {x, y, theta, x, y, theta})
        line << ' ' << v;
    line << " 1.0 host 1.0\n";
    return line.str();
}

// The error message a parse produces, or "" when it succeeds.
std::string parse_error(const std::string& text) {
    try {
        parse_carmen(text, "test.log");
    } catch (const samplemap::InputError& e) {
        return e.what();
    }
    return "";
}

TEST(CarmenReader, BeamAnglesCoverHalfACircleFromTheRight) {
    // Even counts split 180° into n steps; odd counts include both ends.
    for (int n : {180, 181, 360, 361}) {
        const auto log = parse_carmen(flaser(n, 1.0), "t");
        ASSERT_EQ(log.scans.size(), 1u);
        const auto& a = log.scans[0].angles;
        ASSERT_EQ(a.size(), static_cast<std::size_t>(n));
        const double step = kPi / (n % 2 == 0 ? n : n - 1);
        EXPECT_DOUBLE_EQ(a.front(), -kPi / 2) << n;
        EXPECT_NEAR(a[1] - a[0], step, 1e-12) << n;
        EXPECT_NEAR(a.back(), n % 2 == 0 ? kPi / 2 - step : kPi / 2, 1e-12) << n;
    }
}

TEST(CarmenReader, ProjectsWithThePoseOfTheLine) {
    // Robot at (1, 2) facing +y: the first beam (−90°) points along +x, the middle along +y.
    // (PARAM: all readings are equal, which would otherwise look like a no-return sentinel.)
    const auto log = parse_carmen(
        "PARAM robot_front_laser_max 80 h 0\n" + flaser(181, 2.0, 1.0, 2.0, kPi / 2), "t");
    const auto samples = samplemap::project(log);
    ASSERT_EQ(samples.size(), 181u);
    EXPECT_NEAR(samples.points[0].x(), 3.0, 1e-9);
    EXPECT_NEAR(samples.points[0].y(), 2.0, 1e-9);
    EXPECT_NEAR(samples.points[90].x(), 1.0, 1e-9);
    EXPECT_NEAR(samples.points[90].y(), 4.0, 1e-9);
    EXPECT_EQ(samples.origins[90].scan, 0u);
    EXPECT_EQ(samples.origins[90].beam, 90u);
}

TEST(CarmenReader, ParamMaximumMarksNoReturn) {
    const std::string text =
        "PARAM robot_front_laser_max 50.0 nohost 0\n" + flaser(4, 50.0) + flaser(4, 3.0);
    const auto log = parse_carmen(text, "t");
    for (double r : log.scans[0].ranges)
        EXPECT_TRUE(samplemap::is_no_return(r));
    for (double r : log.scans[1].ranges)
        EXPECT_DOUBLE_EQ(r, 3.0);
    samplemap::ProjectionOptions far;
    far.max_range = 1000;
    EXPECT_EQ(samplemap::project(log, far).size(), 4u);  // a sentinel never becomes a sample
}

TEST(CarmenReader, RepeatedMaximumIsDetectedAsNoReturn) {
    // Without PARAM: 81.91 repeats, 81.87 is the same sentinel written differently; 40 is real.
    std::string text = flaser(2, 81.91) + flaser(2, 81.87) + flaser(2, 40.0);
    const auto log = parse_carmen(text, "t");
    EXPECT_TRUE(samplemap::is_no_return(log.scans[0].ranges[0]));
    EXPECT_TRUE(samplemap::is_no_return(log.scans[1].ranges[0]));
    EXPECT_DOUBLE_EQ(log.scans[2].ranges[0], 40.0);
}

TEST(CarmenReader, SingleLargestReadingIsKept) {
    const auto log = parse_carmen("FLASER 3 1.0 2.0 30.0 0 0 0 0 0 0 1 h 1\n", "t");
    EXPECT_DOUBLE_EQ(log.scans[0].ranges[2], 30.0);
}

TEST(CarmenReader, RobotLaserCarriesItsOwnGeometry) {
    // 3 beams from −0.5 rad in 0.5 rad steps, max range 20; laser 0.1 m ahead of the robot.
    const std::string text =
        "ROBOTLASER1 0 -0.5 1.0 0.5 20.0 0.01 0 3 1.0 20.0 2.0 0 0.1 0 0 0 0 0 0 0 0 0 0 1 h 1\n";
    const auto log = parse_carmen(text, "t");
    ASSERT_EQ(log.scans.size(), 1u);
    const Scan& s = log.scans[0];
    EXPECT_DOUBLE_EQ(s.angles[0], -0.5);
    EXPECT_DOUBLE_EQ(s.angles[2], 0.5);
    EXPECT_TRUE(samplemap::is_no_return(s.ranges[1]));
    EXPECT_NEAR(s.sensor_in_world().x, 0.1, 1e-12);
    EXPECT_NEAR(s.sensor_pose.x, 0.1, 1e-12);
}

TEST(CarmenReader, OrdersScansByLineNotTimestamp) {
    const auto log = parse_carmen(
        "FLASER 1 1.0 5 0 0 5 0 0 0.0 h 9.0\n"
        "FLASER 1 1.0 7 0 0 7 0 0 0.0 h 1.0\n",
        "t");
    EXPECT_DOUBLE_EQ(log.scans[0].robot_pose.x, 5.0);
    EXPECT_DOUBLE_EQ(log.scans[1].robot_pose.x, 7.0);
}

TEST(CarmenReader, IgnoresOtherMessagesAndComments) {
    const auto log =
        parse_carmen("# comment\nODOM 1 2 3 0 0 0 1 h 1\n\nNEFF 1\n" + flaser(2, 1.0), "t");
    EXPECT_EQ(log.scans.size(), 1u);
}

TEST(CarmenReader, ErrorsNameFileAndLine) {
    EXPECT_EQ(parse_error("# x\nFLASER 3 1.0 2.0\n"), "test.log:2: too few numbers: missing range");
    EXPECT_EQ(parse_error("FLASER 2 1.0 2.0 0 0\n"), "test.log:1: too few numbers: missing theta");
    EXPECT_EQ(parse_error("FLASER 2 1.0 nan 0 0 0 0 0 0\n"), "test.log:1: non-finite range 'nan'");
    EXPECT_EQ(parse_error("FLASER 2 1.0 inf 0 0 0 0 0 0\n"), "test.log:1: non-finite range 'inf'");
    EXPECT_EQ(parse_error("FLASER 2 1.0 -2.5 0 0 0 0 0 0\n"), "test.log:1: negative range '-2.5'");
    EXPECT_EQ(parse_error("FLASER 2 1.0 abc 0 0 0 0 0 0\n"), "test.log:1: bad range 'abc'");
    EXPECT_EQ(parse_error("FLASER 99999999 1.0\n"),
              "test.log:1: bad number of readings '99999999'");
    EXPECT_EQ(parse_error("FLASER 2.5 1.0\n"), "test.log:1: bad number of readings '2.5'");
    EXPECT_EQ(parse_error("# only comments\nODOM 1 2 3\n"),
              "test.log: no laser scans (no FLASER, RLASER or ROBOTLASER1 line)");
}

TEST(CarmenReader, AUtf8ByteOrderMarkIsNotPartOfTheFirstLine) {
    const std::string text = "PARAM robot_front_laser_max 80 h 0\n" + flaser(3, 2.0);
    const auto plain = parse_carmen(text, "t");
    const auto marked = parse_carmen("\xEF\xBB\xBF" + text, "t");
    ASSERT_EQ(marked.scans.size(), 1u);
    EXPECT_EQ(marked.scans[0].ranges, plain.scans[0].ranges);
    EXPECT_EQ(marked.no_return_range, 80.0);  // the PARAM on the marked line was read
    EXPECT_EQ(parse_error("\xEF\xBB\xBF" + flaser(2, 1.0) + "FLASER 1\n"),
              "test.log:2: too few numbers: missing range");  // lines as an editor counts them
}

TEST(CarmenReader, TheNoReturnValueIsKeptForTheMessages) {
    EXPECT_EQ(parse_carmen(flaser(3, 50.0) + flaser(3, 50.0), "t").no_return_range, 50.0);
    EXPECT_EQ(
        parse_carmen("PARAM robot_front_laser_max 30 h 0\n" + flaser(2, 1.0), "t").no_return_range,
        30.0);
    EXPECT_EQ(parse_carmen("FLASER 3 1.0 2.0 30.0 0 0 0 0 0 0 1 h 1\n", "t").no_return_range, 0.0);
}

}  // namespace
