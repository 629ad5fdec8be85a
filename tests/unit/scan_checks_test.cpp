// Non-finite and absurd scans are refused where they are read, with one line naming the file,
// never turned into NaN samples that crash or hang the reducers.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "io/scan_checks.h"
#include "samplemap/io/carmen_reader.h"
#include "samplemap/io/input_error.h"

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string parse_error(const std::string& text) {
    try {
        samplemap::parse_carmen(text, "test.log");
    } catch (const samplemap::InputError& e) {
        return e.what();
    }
    return "";
}

TEST(ScanChecks, NamesWhatIsWrongWithAScan) {
    samplemap::Scan scan;
    scan.angles = {0.0, 0.1};
    scan.ranges = {1.0, samplemap::Scan::kNoReturn};
    EXPECT_EQ(samplemap::scan_problem(scan), "");
    samplemap::Scan bad = scan;
    bad.robot_pose.x = kNaN;
    EXPECT_EQ(samplemap::scan_problem(bad), "robot pose is not finite");
    bad = scan;
    bad.sensor_pose.y = 2e6;
    EXPECT_EQ(samplemap::scan_problem(bad), "sensor pose lies more than 1e6 m from the origin");
    bad = scan;
    bad.robot_pose.theta = 1e5;
    EXPECT_EQ(samplemap::scan_problem(bad), "robot heading exceeds 1e4 rad");
    bad = scan;
    bad.angles[1] = std::numeric_limits<double>::infinity();
    EXPECT_EQ(samplemap::scan_problem(bad), "bearing of beam 2 is not a finite angle");
    bad = scan;
    bad.ranges[0] = -1.0;
    EXPECT_EQ(samplemap::scan_problem(bad), "range of beam 1 is negative or not a number");
    bad = scan;
    bad.ranges.pop_back();
    EXPECT_EQ(samplemap::scan_problem(bad), "bearings and ranges differ in number");
}

TEST(ScanChecks, CarmenLinesWithAbsurdGeometryAreRefusedByLine) {
    // ROBOTLASER1: type, start angle, fov, angular resolution 1e308 (the bearings leave the limit),
    // max range, accuracy, remission mode, 3 ranges, 0 remissions, laser pose, robot pose ...
    const std::string robot_laser =
        "ROBOTLASER1 0 -1.5 3.14 1e308 10 0 0 3 1 1 1 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0\n";
    EXPECT_EQ(parse_error("PARAM x 1\n" + robot_laser),
              "test.log:2: bearing of beam 2 exceeds 1e4 rad");
    // A start angle of 1e5 rad: the limit the message states is the one applied.
    EXPECT_EQ(
        parse_error("ROBOTLASER1 0 1e5 3.14 1 10 0 0 3 1 1 1 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0\n"),
        "test.log:1: bearing of beam 1 exceeds 1e4 rad");
    EXPECT_EQ(parse_error("FLASER 2 1 1 1e9 0 0 0 0 0 0 h 0\n"),
              "test.log:1: robot pose lies more than 1e6 m from the origin");
}

TEST(ScanChecks, CarmenLinesMayEndInCarriageReturnsAlone) {
    const std::string line = "FLASER 2 1 1 0 0 0 0 0 0 0 h 0";
    for (const std::string end : {"\n", "\r\n", "\r"}) {
        const samplemap::ScanLog log = samplemap::parse_carmen(line + end + line + end, "t.log");
        EXPECT_EQ(log.scans.size(), 2u) << "line end " << (end == "\r" ? "CR" : "LF or CRLF");
    }
    EXPECT_EQ(parse_error("FLASER 2 1 1 0 0 0 0 0 0 0 h 0\rFLASER 2 1 nan 0 0 0 0 0 0 0 h 0\r"),
              "test.log:2: non-finite range 'nan'");
}

}  // namespace
