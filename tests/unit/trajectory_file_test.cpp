// TUM trajectories: one line per scan, eight numbers, z = 0, the heading back from the
// quaternion.
#include "io/trajectory_file.h"

#include <gtest/gtest.h>

#include <cmath>

#include "raw_logs.h"

namespace {

constexpr double kPi = 3.14159265358979323846;

samplemap::ScanLog log_of(const std::vector<samplemap::Pose2>& poses, bool timed) {
    samplemap::ScanLog log;
    for (std::size_t k = 0; k < poses.size(); ++k) {
        samplemap::Scan scan;
        scan.robot_pose = poses[k];
        if (timed) scan.time = 1134864629.895182 + 0.2 * static_cast<double>(k);
        log.scans.push_back(scan);
    }
    return log;
}

TEST(TrajectoryFile, OneLinePerScanWithTheHeadingAsARotationAboutZ) {
    const std::vector<samplemap::Pose2> poses = {
        {0, 0, 0}, {1.5, -2.25, kPi / 3}, {-3, 4, -2.9}, {10, 0.1, kPi}, {7, 7, -kPi + 1e-9}};
    const samplemap::ScanLog log = log_of(poses, true);
    const auto lines = samplemap::test::tum_lines(samplemap::tum_trajectory(log));
    ASSERT_EQ(lines.size(), poses.size());
    for (std::size_t k = 0; k < poses.size(); ++k) {
        const std::vector<double>& f = lines[k];
        ASSERT_EQ(f.size(), 8u);
        EXPECT_EQ(f[0], *log.scans[k].time);
        EXPECT_EQ(f[1], poses[k].x);
        EXPECT_EQ(f[2], poses[k].y);
        EXPECT_EQ(f[3], 0.0);
        EXPECT_EQ(f[4], 0.0);
        EXPECT_EQ(f[5], 0.0);
        EXPECT_NEAR(std::hypot(f[6], f[7]), 1.0, 1e-15);  // a unit quaternion
        const double theta = 2 * std::atan2(f[6], f[7]);
        EXPECT_NEAR(std::remainder(theta - poses[k].theta, 2 * kPi), 0.0, 1e-12) << k;
    }
}

TEST(TrajectoryFile, WithoutTimesEveryScanIsStampedByItsPosition) {
    samplemap::ScanLog log = log_of({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}, true);
    log.scans[1].time.reset();
    const auto lines = samplemap::test::tum_lines(samplemap::tum_trajectory(log));
    ASSERT_EQ(lines.size(), 3u);
    for (std::size_t k = 0; k < 3; ++k)
        EXPECT_EQ(lines[k][0], static_cast<double>(k));
}

}  // namespace
