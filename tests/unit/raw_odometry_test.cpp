// A corrected log's scans with the raw log's odometry (localisation/raw_odometry.h): on ACES,
// every corrected scan is found and the odometry steps, composed as matrices, reproduce the raw
// log's odometry poses at the matched scans; the sensor offset is handled; a scan missing from
// the raw log and an aligned "raw" log are one-line input errors.
#include "localisation/raw_odometry.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "samplemap/io/input_error.h"
#include "samplemap/io/log_reader.h"
#include "test_data.h"

namespace {

using samplemap::Pose2;

constexpr double kPi = 3.14159265358979323846;

Eigen::Matrix3d matrix(const Pose2& p) {
    Eigen::Matrix3d m = Eigen::Matrix3d::Identity();
    m.topLeftCorner<2, 2>() << std::cos(p.theta), -std::sin(p.theta), std::sin(p.theta),
        std::cos(p.theta);
    m(0, 2) = p.x;
    m(1, 2) = p.y;
    return m;
}

void expect_same_pose(const Eigen::Matrix3d& m, const Pose2& p, const std::string& what) {
    EXPECT_NEAR(m(0, 2), p.x, 1e-6) << what;
    EXPECT_NEAR(m(1, 2), p.y, 1e-6) << what;
    EXPECT_NEAR(std::remainder(std::atan2(m(1, 0), m(0, 0)) - p.theta, 2 * kPi), 0.0, 1e-9) << what;
}

samplemap::ScanLog read_raw(const std::string& path) {
    samplemap::LogReadOptions options;
    options.accept_odometry = true;
    return samplemap::read_log(path, options);
}

// The raw log's odometry, as localisation on real odometry reads it: the steps between the
// localised (odd) scans and between all scans, composed from the first odometry pose as 3 × 3
// matrices, land on the pose the raw log records at the scan with the same ranges, found by a
// linear search.
TEST(RawOdometry, AcesStepsComposeToTheRawOdometryAtEveryCorrectedScan) {
    const std::string raw_path = samplemap::test::raw_log("aces");
    const std::string corrected_path = samplemap::test::carmen_log("aces");
    SAMPLEMAP_REQUIRE_FILE(raw_path);
    SAMPLEMAP_REQUIRE_FILE(corrected_path);
    const samplemap::ScanLog raw = read_raw(raw_path);
    const samplemap::ScanLog corrected = samplemap::read_log(corrected_path);
    ASSERT_TRUE(raw.poses_are_odometry);

    const std::vector<Pose2> odometry = samplemap::raw_odometry_at(corrected, corrected_path, raw);
    ASSERT_EQ(odometry.size(), corrected.scans.size());

    std::vector<std::size_t> match;  // the slow reference: a linear search in log order
    for (const samplemap::Scan& scan : corrected.scans) {
        std::size_t k = match.empty() ? 0 : match.back() + 1;
        while (k < raw.scans.size() && raw.scans[k].ranges != scan.ranges)
            ++k;
        ASSERT_LT(k, raw.scans.size()) << "corrected scan " << match.size() << " not found";
        match.push_back(k);
    }
    double odometry_path = 0.0, corrected_path_length = 0.0;
    for (int first : {0, 1}) {  // every scan, then the odd ones (the localised scans)
        std::vector<Pose2> poses;
        std::vector<std::size_t> raw_index;
        for (std::size_t s = static_cast<std::size_t>(first); s < odometry.size();
             s += static_cast<std::size_t>(1 + first)) {
            poses.push_back(odometry[s]);
            raw_index.push_back(match[s]);
        }
        const std::vector<Pose2> steps = samplemap::relative_steps(poses);
        ASSERT_EQ(steps.size(), poses.size());
        EXPECT_EQ(steps[0].x, 0.0);
        EXPECT_EQ(steps[0].y, 0.0);
        EXPECT_EQ(steps[0].theta, 0.0);
        Eigen::Matrix3d composed = matrix(poses[0]);
        for (std::size_t k = 0; k < steps.size(); ++k) {
            EXPECT_LE(std::abs(steps[k].theta), kPi);
            composed = composed * matrix(steps[k]);
            // ACES's FLASER lines: no sensor offset, the raw pose is the laser's by odometry.
            expect_same_pose(composed, raw.scans[raw_index[k]].robot_pose,
                             "raw scan " + std::to_string(raw_index[k]));
            if (first == 0 && k > 0) {
                odometry_path += std::hypot(steps[k].x, steps[k].y);
                const Pose2& a = corrected.scans[k - 1].robot_pose;
                const Pose2& b = corrected.scans[k].robot_pose;
                corrected_path_length += std::hypot(b.x - a.x, b.y - a.y);
            }
        }
    }
    // Odometry drifts in heading, but the distance it measures is the corrected one's within a
    // few per cent: the scans were matched to the right raw scans, not to lookalikes.
    EXPECT_NEAR(odometry_path / corrected_path_length, 1.0, 0.05);
}

// A corrected log and a raw log ("c.log", "r.clf") of the same two-beam scans, one of range r
// per entry of `ranges`, all poses zero.
std::pair<samplemap::ScanLog, samplemap::ScanLog> same_scans(const std::vector<double>& ranges,
                                                             bool raw_is_odometry) {
    samplemap::ScanLog corrected, raw;
    raw.source = "r.clf";
    raw.poses_are_odometry = raw_is_odometry;
    for (double r : ranges) {
        samplemap::Scan scan;
        scan.ranges = {r, r};
        scan.angles = {0.0, 0.1};
        raw.scans.push_back(scan);
        corrected.scans.push_back(scan);
    }
    return {corrected, raw};
}

// A corrected FLASER scan (the laser's pose, no offset) against a raw ROBOTLASER1 scan (the
// robot's pose and the laser's offset on it): the odometry pose is the laser's; with the same
// offset on both, it is the robot's.
TEST(RawOdometry, PosesAreInTheFrameOfTheCorrectedScansPose) {
    auto [corrected, raw] = same_scans({1.0}, true);
    raw.scans[0].robot_pose = {1.0, 2.0, kPi / 2};
    raw.scans[0].sensor_pose = {0.1, 0.0, 0.0};
    const Pose2 laser = samplemap::raw_odometry_at(corrected, "c.log", raw).at(0);
    EXPECT_NEAR(laser.x, 1.0, 1e-12);
    EXPECT_NEAR(laser.y, 2.1, 1e-12);
    EXPECT_NEAR(laser.theta, kPi / 2, 1e-12);

    corrected.scans[0].sensor_pose = raw.scans[0].sensor_pose;
    const Pose2 robot = samplemap::raw_odometry_at(corrected, "c.log", raw).at(0);
    EXPECT_NEAR(robot.x, 1.0, 1e-12);
    EXPECT_NEAR(robot.y, 2.0, 1e-12);
    EXPECT_NEAR(robot.theta, kPi / 2, 1e-12);
}

void expect_one_line_input_error(const samplemap::ScanLog& corrected, const samplemap::ScanLog& raw,
                                 const std::string& names, const std::string& says) {
    try {
        samplemap::raw_odometry_at(corrected, "c.log", raw);
        FAIL() << "no error";
    } catch (const samplemap::InputError& e) {
        const std::string what = e.what();
        EXPECT_EQ(what.find('\n'), std::string::npos) << what;
        EXPECT_EQ(what.rfind(names, 0), 0u) << what;
        EXPECT_NE(what.find(says), std::string::npos) << what;
    }
}

TEST(RawOdometry, CorrectedScanMissingFromTheRawLogIsAnInputError) {
    auto [corrected, raw] = same_scans({1.0, 2.0, 3.0}, true);
    corrected.scans[1].ranges[1] = 2.01;
    expect_one_line_input_error(corrected, raw, "c.log", "scan 2 of 3");
}

TEST(RawOdometry, AlignedRawLogIsAnInputError) {
    const auto [corrected, raw] = same_scans({1.0}, false);
    expect_one_line_input_error(corrected, raw, "r.clf", "not the robot's odometry");
}

}  // namespace
