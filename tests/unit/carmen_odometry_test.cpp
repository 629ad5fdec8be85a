// Raw CARMEN logs against corrected ones: which poses are odometry, which scans carry
// odometry, and the refusal of raw odometry unless accepted, on every real log and by rule.
#include <gtest/gtest.h>

#include "io/carmen_pose_source.h"
#include "raw_logs.h"
#include "samplemap/io/carmen_reader.h"
#include "samplemap/io/input_error.h"
#include "samplemap/io/log_reader.h"
#include "test_data.h"

namespace {

std::size_t with_odometry(const samplemap::ScanLog& log) {
    std::size_t n = 0;
    for (const samplemap::Scan& scan : log.scans)
        n += scan.odometry.has_value();
    return n;
}

TEST(CarmenOdometry, CorrectedLogsAreAlignedAndCarryNoOdometry) {
    for (const std::string& name : samplemap::test::corrected_logs()) {
        const std::string path = samplemap::test::carmen_log(name);
        SAMPLEMAP_REQUIRE_FILE(path);
        const samplemap::ScanLog log = samplemap::read_log(path);  // not refused
        EXPECT_FALSE(log.poses_are_odometry) << name;
        EXPECT_EQ(log.pose_evidence, "a mapper's output (NEFF lines)") << name;
        EXPECT_EQ(with_odometry(log), 0u) << name;
    }
}

TEST(CarmenOdometry, RawLogsAreOdometryEveryScanCarriesIt) {
    for (const samplemap::test::RawLogPair& pair : samplemap::test::raw_log_pairs()) {
        const std::string path = samplemap::test::raw_log(pair.raw);
        SAMPLEMAP_REQUIRE_FILE(path);
        samplemap::LogReadOptions accept;
        accept.accept_odometry = true;
        const samplemap::ScanLog log = samplemap::read_log(path, accept);
        EXPECT_TRUE(log.poses_are_odometry) << pair.raw;
        EXPECT_EQ(with_odometry(log), pair.raw_scans) << pair.raw;
        for (const samplemap::Scan& scan : log.scans)
            ASSERT_TRUE(scan.time.has_value()) << pair.raw;
        try {
            samplemap::read_log(path);
            ADD_FAILURE() << pair.raw << " read without accepting odometry";
        } catch (const samplemap::InputError& e) {
            const std::string what = e.what();
            EXPECT_EQ(what.find('\n'), std::string::npos) << what;
            EXPECT_NE(what.find("not aligned"), std::string::npos) << what;
            EXPECT_NE(what.find("--align icp"), std::string::npos) << what;
            EXPECT_NE(what.find("--accept-odometry"), std::string::npos) << what;
        }
    }
}

// mit-csail.clf has no ODOM line: it is known by the poses repeated while the robot stood.
TEST(CarmenOdometry, CsailsRawLogIsKnownByItsStandingPoses) {
    const std::string path = samplemap::test::raw_log("mit-csail");
    SAMPLEMAP_REQUIRE_FILE(path);
    samplemap::LogReadOptions accept;
    accept.accept_odometry = true;
    const samplemap::ScanLog log = samplemap::read_log(path, accept);
    EXPECT_NE(log.pose_evidence.find("scans repeat the pose before them exactly"),
              std::string::npos)
        << log.pose_evidence;
}

// FLASER lines with pose (x, 0, 0) and odometry (odom_x, 0, 0), after `header`.
std::string flaser_log(const std::string& header, const std::vector<double>& xs,
                       const std::vector<double>& odom_xs) {
    std::string text = header;
    for (std::size_t k = 0; k < xs.size(); ++k)
        text += "FLASER 2 1.0 2.0 " + std::to_string(xs[k]) + " 0 0 " + std::to_string(odom_xs[k]) +
                " 0 0 " + std::to_string(k) + " h 0\n";
    return text;
}

TEST(CarmenOdometry, EachRuleDecidesAsDocumented) {
    const std::vector<double> moving = {0, 1, 2, 3}, other = {0, 0.5, 2.5, 3};
    // Corrected beside its odometry: aligned, the odometry kept.
    samplemap::ScanLog log = samplemap::parse_carmen(flaser_log("", moving, other), "t");
    EXPECT_FALSE(log.poses_are_odometry);
    EXPECT_EQ(with_odometry(log), 4u);
    EXPECT_EQ(log.scans[1].odometry->x, 0.5);
    EXPECT_EQ(*log.scans[3].time, 3.0);
    // A fixed laser offset is odometry still; ODOM lines make it a raw log.
    std::vector<double> offset = moving;
    for (double& x : offset)
        x -= 0.04;
    log = samplemap::parse_carmen(flaser_log("ODOM 0 0 0 0 0 0 0 h 0\n", moving, offset), "t");
    EXPECT_TRUE(log.poses_are_odometry);
    EXPECT_EQ(with_odometry(log), 4u);
    EXPECT_EQ(log.scans[2].odometry->x, 2 - 0.04);
    // NEFF lines: a mapper's output, aligned, its copies of the poses are no odometry.
    log = samplemap::parse_carmen(
        flaser_log("ODOM 0 0 0 0 0 0 0 h 0\nNEFF 30 h 0\n", moving, moving), "t");
    EXPECT_FALSE(log.poses_are_odometry);
    EXPECT_EQ(with_odometry(log), 0u);
    // Nothing else said: as given, as it always was.
    log = samplemap::parse_carmen(flaser_log("", moving, moving), "t");
    EXPECT_FALSE(log.poses_are_odometry);
    EXPECT_TRUE(log.pose_evidence.empty());
    EXPECT_EQ(with_odometry(log), 0u);
}

TEST(CarmenOdometry, PosesStandingStillMakeARawLogOnlyFromTenRepeats) {
    for (const std::size_t repeats :
         {samplemap::kStandingRepeats - 1, samplemap::kStandingRepeats}) {
        std::vector<double> xs(repeats + 1, 0.0);
        for (int k = 0; k < 20; ++k)
            xs.push_back(k + 1.0);
        const samplemap::ScanLog log = samplemap::parse_carmen(flaser_log("", xs, xs), "t");
        EXPECT_EQ(log.poses_are_odometry, repeats >= samplemap::kStandingRepeats) << repeats;
    }
}

TEST(CarmenOdometry, ABadTimestampIsALineError) {
    try {
        samplemap::parse_carmen("FLASER 2 1.0 2.0 0 0 0 0 0 0 noon h 0\n", "t.log");
        ADD_FAILURE() << "read";
    } catch (const samplemap::InputError& e) {
        EXPECT_EQ(std::string(e.what()), "t.log:1: bad timestamp 'noon'");
    }
}

}  // namespace
