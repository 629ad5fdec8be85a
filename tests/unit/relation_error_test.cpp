// Kümmerle et al.'s relation metric: a hand-computed case, a slow computation with rotation
// matrices on ACES's benchmark relations, hostile relation and trajectory files, and the
// matching of a corrected log's scans to its raw log's.
#include "evaluation/relation_error.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <limits>

#include "io/trajectory_file.h"
#include "samplemap/io/file_reader.h"
#include "samplemap/io/input_error.h"
#include "samplemap/io/log_reader.h"
#include "test_data.h"

namespace {

constexpr double kPi = 3.14159265358979323846;

std::vector<samplemap::TimedPose> timed(const std::vector<samplemap::Pose2>& poses) {
    std::vector<samplemap::TimedPose> trajectory;
    for (std::size_t k = 0; k < poses.size(); ++k)
        trajectory.push_back({10.0 + static_cast<double>(k), poses[k]});
    return trajectory;
}

// Relation 1 says the robot moved 1 m straight on; it moved 1.1 m and turned 0.1 rad.
// Relation 2 says exactly what the poses say: 1 m straight on from there.
TEST(RelationError, HandComputedCase) {
    const auto trajectory =
        timed({{0, 0, 0}, {1.1, 0, 0.1}, {1.1 + std::cos(0.1), std::sin(0.1), 0.1}});
    const std::vector<samplemap::Relation> relations = {{10, 11, {1, 0, 0}},
                                                        {11.04, 12, {1, 0, 0}}};
    const samplemap::RelationScore score = samplemap::score_relations(trajectory, relations);
    EXPECT_EQ(score.relations, 2u);
    EXPECT_EQ(score.scored, 2u);
    // Relation 1: e = (1,0,0)⁻¹ ⊕ (1.1,0,0.1) = (0.1, 0, 0.1); relation 2: zero.
    EXPECT_NEAR(score.translation.mean, 0.05, 1e-12);
    EXPECT_NEAR(score.translation.deviation, 0.05, 1e-12);
    EXPECT_NEAR(score.translation.max, 0.1, 1e-12);
    EXPECT_NEAR(score.translation_squared.mean, 0.005, 1e-12);
    EXPECT_NEAR(score.translation_squared.deviation, 0.005, 1e-12);
    EXPECT_NEAR(score.rotation.mean, 0.05, 1e-12);
    EXPECT_NEAR(score.rotation_squared.mean, 0.005, 1e-12);
}

TEST(RelationError, TimesFartherThanTheToleranceLeaveTheRelationOut) {
    const auto trajectory = timed({{0, 0, 0}, {1, 0, 0}});
    const std::vector<samplemap::Relation> relations = {{10, 11.2, {1, 0, 0}},
                                                        {10.05, 10.95, {2, 0, 0}}};
    const samplemap::RelationScore score = samplemap::score_relations(trajectory, relations);
    EXPECT_EQ(score.relations, 2u);
    EXPECT_EQ(score.scored, 1u);
    EXPECT_NEAR(score.translation.mean, 1.0, 1e-12);
}

Eigen::Matrix3d matrix(const samplemap::Pose2& p) {
    Eigen::Matrix3d m = Eigen::Matrix3d::Identity();
    m.topLeftCorner<2, 2>() = Eigen::Rotation2Dd(p.theta).toRotationMatrix();
    m(0, 2) = p.x;
    m(1, 2) = p.y;
    return m;
}

// The metric again, slowly: a linear search for the nearest time, homogeneous matrices for the
// poses, the angle from the error's rotation matrix.
TEST(RelationError, AgreesWithASlowMatrixComputationOnAces) {
    const std::string relations_path = samplemap::test::data_dir() + "/radish-raw/aces.relations";
    const std::string raw_path = samplemap::test::raw_log("aces");
    SAMPLEMAP_REQUIRE_FILE(relations_path);
    SAMPLEMAP_REQUIRE_FILE(raw_path);
    samplemap::LogReadOptions read_options;
    read_options.accept_odometry = true;
    const samplemap::ScanLog raw = samplemap::read_log(raw_path, read_options);
    // The raw odometry as written by --save-poses and read back: far from the relations,
    // so every error term is large and exercised.
    const auto trajectory =
        samplemap::parse_tum_trajectory(samplemap::tum_trajectory(raw), "odometry");
    const auto relations =
        samplemap::parse_relations(samplemap::read_input_file(relations_path), relations_path);
    ASSERT_EQ(relations.size(), 1279u);
    const samplemap::RelationScore score = samplemap::score_relations(trajectory, relations);

    std::vector<double> t, q;
    for (const samplemap::Relation& r : relations) {
        const auto nearest = [&](double time) -> const samplemap::TimedPose* {
            const samplemap::TimedPose* best = nullptr;
            for (const samplemap::TimedPose& p : trajectory)
                if (!best || std::abs(p.time - time) < std::abs(best->time - time)) best = &p;
            return std::abs(best->time - time) <= 0.1 ? best : nullptr;
        };
        const samplemap::TimedPose* a = nearest(r.time1);
        const samplemap::TimedPose* b = nearest(r.time2);
        if (!a || !b) continue;
        const Eigen::Matrix3d e =
            matrix(r.motion).inverse() * matrix(a->pose).inverse() * matrix(b->pose);
        t.push_back(std::hypot(e(0, 2), e(1, 2)));
        q.push_back(std::abs(std::atan2(e(1, 0), e(0, 0))));
    }
    ASSERT_EQ(score.scored, t.size());
    ASSERT_GT(t.size(), 1200u);
    double t_sum = 0, q_sum = 0, t2_sum = 0, q2_sum = 0;
    for (std::size_t i = 0; i < t.size(); ++i)
        t_sum += t[i], q_sum += q[i], t2_sum += t[i] * t[i], q2_sum += q[i] * q[i];
    const double n = static_cast<double>(t.size());
    EXPECT_NEAR(score.translation.mean, t_sum / n, 1e-9);
    EXPECT_NEAR(score.rotation.mean, q_sum / n, 1e-9);
    EXPECT_NEAR(score.translation_squared.mean, t2_sum / n, 1e-9);
    EXPECT_NEAR(score.rotation_squared.mean, q2_sum / n, 1e-9);
    const double t_var = t2_sum / n - (t_sum / n) * (t_sum / n);
    EXPECT_NEAR(score.translation.deviation, std::sqrt(t_var), 1e-6);
    EXPECT_GT(score.translation.mean, 0.1);  // raw odometry: far from the relations
}

void expect_relations_error(const std::string& text, const std::string& what) {
    try {
        samplemap::parse_relations(text, "r.relations");
        ADD_FAILURE() << "accepted: " << text;
    } catch (const samplemap::InputError& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find(what), std::string::npos) << message;
        EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    }
}

TEST(RelationError, HostileRelationFilesAreOneLineErrors) {
    const std::string good = "1 2 0.5 0 0 0 0 0.1\n";
    expect_relations_error("", "r.relations: no relations");
    expect_relations_error("# only a comment\n\n", "no relations");
    expect_relations_error(good + "\x89PNG\r\n\x1a\n", "r.relations:2: expected 8 numbers");
    expect_relations_error(good + "1 2 a b c d e f\n", "r.relations:2: not a number: 'a'");
    expect_relations_error(good + "1 2 nan 0 0 0 0 0\n", "r.relations:2: not a finite number");
    expect_relations_error(good + "1 2 0 0 0 0 0 inf\n", "not a finite number: 'inf'");
    expect_relations_error(good + "1 2 0.5 0 0 0", "r.relations:2: expected 8 numbers");  // cut
    expect_relations_error(good + "1 2 1e300 0 0 0 0 0\n", "r.relations:2: position beyond");
    expect_relations_error(good + "1 2 0 0 0 0 0 1e9\n", "yaw beyond");
    expect_relations_error(good + "1 2 0 0 0.5 0 0 0\n", "not a planar relation");
    expect_relations_error(good + "1 2 0 0 0 0 0 0 9\n", "got 9 fields");
    expect_relations_error(std::string(100000, '7') + " 2 0 0 0 0 0 0\n",
                           "r.relations:1: not a number");
    EXPECT_EQ(samplemap::parse_relations(good + "\r\n# c\n" + good, "r").size(), 2u);
}

TEST(RelationError, HostileTrajectoriesAreOneLineErrors) {
    const auto expect_error = [](const std::string& text, const std::string& what) {
        try {
            samplemap::parse_tum_trajectory(text, "p.txt");
            ADD_FAILURE() << "accepted: " << text;
        } catch (const samplemap::InputError& e) {
            EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
        }
    };
    expect_error("# timestamp x y z qx qy qz qw\n", "p.txt: no poses");
    expect_error("1 0 0 0 0 0 0 0.5\n", "p.txt:1: the quaternion is not of unit length");
    expect_error("1 0 0 0 1 0 0 0\n", "not a planar pose");
    expect_error("1 0 0 0.2 0 0 0 1\n", "not a planar pose");
    expect_error("1 0 0 0 0 0 0 1\n2 0 0 0 0 0 nan 1\n", "p.txt:2: not a finite number");
    expect_error("1 0 0 0 0 0 0\n", "expected 8 numbers");
    const auto poses = samplemap::parse_tum_trajectory("5 1 2 0 0 0 1 0\n", "p.txt");
    ASSERT_EQ(poses.size(), 1u);
    EXPECT_NEAR(std::remainder(poses[0].pose.theta - kPi, 2 * kPi), 0.0, 1e-12);
}

samplemap::Scan scan_with(double first_range) {
    samplemap::Scan scan;
    scan.angles = {0.0, 0.1};
    scan.ranges = {first_range, 2.0};
    return scan;
}

TEST(RelationError, CorrectedScansAreFoundByTheirRangesInOrder) {
    samplemap::ScanLog log, subset;
    log.source = "raw.clf";
    for (const double r : {1.0, 1.5, 1.0, 3.0, 1.0, 4.0})
        log.scans.push_back(scan_with(r));
    for (const double r : {1.0, 3.0, 1.0})
        subset.scans.push_back(scan_with(r));
    // The repeated scan 1.0 matches the first one after the previous match each time.
    EXPECT_EQ(samplemap::match_scans_by_ranges(subset, log, "c.log"),
              (std::vector<std::size_t>{0, 3, 4}));
    subset.scans.push_back(scan_with(1.5));  // only before the last match
    try {
        samplemap::match_scans_by_ranges(subset, log, "c.log");
        ADD_FAILURE() << "matched a scan out of order";
    } catch (const samplemap::InputError& e) {
        EXPECT_NE(std::string(e.what()).find("c.log: scan 4 of 4 has no scan with the same "
                                             "ranges in raw.clf"),
                  std::string::npos)
            << e.what();
    }
}

TEST(RelationError, EveryCorrectedAcesScanIsInTheRawLog) {
    const std::string raw_path = samplemap::test::raw_log("aces");
    const std::string corrected_path = samplemap::test::carmen_log("aces");
    SAMPLEMAP_REQUIRE_FILE(raw_path);
    SAMPLEMAP_REQUIRE_FILE(corrected_path);
    samplemap::LogReadOptions read_options;
    read_options.accept_odometry = true;
    const samplemap::ScanLog raw = samplemap::read_log(raw_path, read_options);
    const samplemap::ScanLog corrected = samplemap::read_log(corrected_path);
    const std::vector<std::size_t> match =
        samplemap::match_scans_by_ranges(corrected, raw, corrected_path);
    ASSERT_EQ(match.size(), 440u);
    for (std::size_t s = 0; s < match.size(); ++s)
        EXPECT_EQ(raw.scans[match[s]].ranges, corrected.scans[s].ranges);
}

}  // namespace
