// --align slam's pieces: keyframes, the pose graph on MRPT's optimiser, false loops dropped by
// their residuals, and the whole alignment on a prefix of ACES's raw log (deterministic, loops
// closed, nearer the benchmark's relations than the odometry).
#include "mrpt/pose_graph.h"

#include <gtest/gtest.h>

#include <cmath>

#include "evaluation/relation_error.h"
#include "geometry/angle.h"
#include "io/trajectory_file.h"
#include "samplemap/io/file_reader.h"
#include "samplemap/io/log_reader.h"
#include "samplemap/mrpt/scan_alignment.h"
#include "test_data.h"

namespace {

using samplemap::Pose2;
using samplemap::mrpt_adapter::PoseGraphEdge;

constexpr double kPi = 3.14159265358979323846;

TEST(PoseGraph, KeyframesAfterEnoughMotionOrTurn) {
    const std::vector<Pose2> poses = {{0, 0, 0},     {0.3, 0, 0},     {0.6, 0, 0},    {0.7, 0, 0},
                                      {0.7, 0, 0.4}, {0.7, 0.2, 0.5}, {1.3, 0.2, 0.5}};
    EXPECT_EQ(samplemap::mrpt_adapter::select_keyframes(poses, 0.5, 0.35),
              (std::vector<std::size_t>{0, 2, 4, 6}));
}

TEST(PoseGraph, ResidualOfAHandComputedEdge) {
    const std::vector<Pose2> poses = {{1, 1, kPi / 2}, {1, 3, kPi / 2}};
    // Node 1 sits 2 m ahead of node 0; the edge measured 1.5 m ahead and a 0.1 rad turn.
    const PoseGraphEdge edge{0, 1, {1.5, 0, 0.1}, Eigen::Matrix3d::Identity() * 4, true};
    const Pose2 e = samplemap::mrpt_adapter::edge_residual(poses, edge);
    EXPECT_NEAR(e.x, 0.5 * std::cos(0.1), 1e-12);
    EXPECT_NEAR(e.y, -0.5 * std::sin(0.1), 1e-12);
    EXPECT_NEAR(e.theta, -0.1, 1e-12);
    EXPECT_NEAR(samplemap::mrpt_adapter::edge_chi2(poses, edge), 4 * (0.25 + 0.01), 1e-12);
}

/// A square of side 4 m walked in 16 steps of 1 m, turning 90° at each corner, as its true
/// poses and as a chain whose every step turned 2° too much; the chain's edges are weighted
/// as --align slam weights the scan matcher's (σ 2 cm, 0.01 rad), loops as its loops.
const Eigen::Matrix3d kChainInformation = Eigen::Vector3d(2500, 2500, 10000).asDiagonal();
const Eigen::Matrix3d kLoopInformation = Eigen::Vector3d(100, 100, 1111).asDiagonal();

struct Square {
    std::vector<Pose2> truth, drifted;
    std::vector<PoseGraphEdge> chain;
};

Square square() {
    Square s;
    Pose2 true_pose, drifted_pose;
    s.truth.push_back(true_pose);
    s.drifted.push_back(drifted_pose);
    for (std::size_t k = 1; k <= 15; ++k) {
        const Pose2 step{1, 0, k % 4 == 0 ? kPi / 2 : 0.0};
        true_pose = samplemap::compose(true_pose, step);
        drifted_pose = samplemap::compose(drifted_pose, {1, 0, step.theta + 2 * kPi / 180});
        s.truth.push_back(true_pose);
        s.drifted.push_back(drifted_pose);
        s.chain.push_back({k - 1, k, step, kChainInformation, false});
    }
    return s;
}

double mean_error(const std::vector<Pose2>& a, const std::vector<Pose2>& b) {
    double sum = 0;
    for (std::size_t k = 0; k < a.size(); ++k)
        sum += std::hypot(a[k].x - b[k].x, a[k].y - b[k].y);
    return sum / static_cast<double>(a.size());
}

TEST(PoseGraph, ALoopClosureUndoesTheDrift) {
    const Square s = square();
    std::vector<PoseGraphEdge> edges = s.chain;
    // Node 15 seen again from node 0: the truth's relative pose.
    edges.push_back({0, 15, samplemap::compose(samplemap::inverse(s.truth[0]), s.truth[15]),
                     kLoopInformation, true});
    const std::vector<Pose2> optimised =
        samplemap::mrpt_adapter::optimise_pose_graph(s.drifted, edges, 100);
    EXPECT_GT(mean_error(s.drifted, s.truth), 0.3);
    EXPECT_LT(mean_error(optimised, s.truth), 1e-3);
    EXPECT_NEAR(optimised[0].x, 0.0, 1e-12);  // node 0 is held
}

TEST(PoseGraph, AFalseLoopIsDroppedAndTheTrueOnesKept) {
    const Square s = square();
    std::vector<PoseGraphEdge> edges = s.chain;
    const auto truth_edge = [&](std::size_t a, std::size_t b) {
        return PoseGraphEdge{a, b, samplemap::compose(samplemap::inverse(s.truth[a]), s.truth[b]),
                             kLoopInformation, true};
    };
    edges.push_back(truth_edge(0, 15));
    edges.push_back(truth_edge(1, 14));
    // A false loop: node 8 "seen" 1.5 m to the side of where it is relative to node 2.
    PoseGraphEdge wrong = truth_edge(2, 8);
    wrong.measurement.y += 1.5;
    edges.push_back(wrong);
    const samplemap::mrpt_adapter::RobustOptimisation robust =
        samplemap::mrpt_adapter::optimise_robustly(s.drifted, edges, 16.27, 100, 10);
    EXPECT_EQ(robust.dropped, 1u);
    EXPECT_FALSE(robust.kept.back());
    for (std::size_t e = 0; e + 1 < edges.size(); ++e)
        EXPECT_TRUE(robust.kept[e]) << e;
    EXPECT_LT(mean_error(robust.poses, s.truth), 1e-3);
    // Without the drop, the false loop bends the square.
    const std::vector<Pose2> bent =
        samplemap::mrpt_adapter::optimise_pose_graph(s.drifted, edges, 100);
    EXPECT_GT(mean_error(bent, s.truth), 0.05);
}

/// The first `scans` scans of ACES's raw log (its lines up to that FLASER line).
samplemap::ScanLog aces_prefix(std::size_t scans) {
    const std::string text = samplemap::read_input_file(samplemap::test::raw_log("aces"));
    std::size_t at = 0, seen = 0;
    while (at < text.size() && seen <= scans) {
        if (text.compare(at, 7, "FLASER ") == 0) ++seen;
        if (seen > scans) break;
        const std::size_t end = text.find('\n', at);
        at = end == std::string::npos ? text.size() : end + 1;
    }
    samplemap::LogReadOptions options;
    options.accept_odometry = true;
    return samplemap::parse_log(text.substr(0, at), "aces-prefix.clf", options);
}

TEST(SlamAlignment, ClosesLoopsOnAPrefixOfAcesDeterministically) {
    SAMPLEMAP_REQUIRE_FILE(samplemap::test::raw_log("aces"));
    const std::string relations_path = samplemap::test::data_dir() + "/radish-raw/aces.relations";
    SAMPLEMAP_REQUIRE_FILE(relations_path);
    const samplemap::ScanLog odometry = aces_prefix(4500);
    ASSERT_EQ(odometry.scans.size(), 4500u);
    const samplemap::mrpt_adapter::AlignedLog aligned =
        samplemap::mrpt_adapter::align_scans_slam(odometry);
    ASSERT_TRUE(aligned.loops.has_value());
    EXPECT_GT(aligned.loops->accepted, 10u);
    EXPECT_LT(aligned.loops->dropped, aligned.loops->accepted);
    EXPECT_FALSE(aligned.log.poses_are_odometry);
    const samplemap::mrpt_adapter::AlignedLog again =
        samplemap::mrpt_adapter::align_scans_slam(odometry);
    for (std::size_t k = 0; k < aligned.log.scans.size(); ++k) {
        ASSERT_EQ(aligned.log.scans[k].robot_pose.x, again.log.scans[k].robot_pose.x) << k;
        ASSERT_EQ(aligned.log.scans[k].robot_pose.y, again.log.scans[k].robot_pose.y) << k;
        ASSERT_EQ(aligned.log.scans[k].robot_pose.theta, again.log.scans[k].robot_pose.theta);
    }
    const auto relations =
        samplemap::parse_relations(samplemap::read_input_file(relations_path), relations_path);
    const auto score = [&](const samplemap::ScanLog& log) {
        return samplemap::score_relations(
            samplemap::parse_tum_trajectory(samplemap::tum_trajectory(log), "poses"), relations);
    };
    const samplemap::RelationScore slam = score(aligned.log), raw = score(odometry);
    EXPECT_GT(slam.scored, 700u);
    EXPECT_EQ(slam.scored, raw.scored);
    EXPECT_LT(slam.translation.mean, 0.06);
    EXPECT_LT(slam.rotation.mean, 1.5 * kPi / 180);
    EXPECT_LT(slam.translation.mean * 3, raw.translation.mean);
}

// Odometry that stalls and then catches up in one reading (as MIT CSAIL's does): the scan
// matcher follows the scans while the odometry stands still, so the catch-up predicts the turn a
// second time, beyond ICP's reach; the match restarted from the matcher's own step keeps the
// path as without the stall.
TEST(SlamAlignment, AStalledOdometryThatCatchesUpKeepsThePath) {
    SAMPLEMAP_REQUIRE_FILE(samplemap::test::raw_log("aces"));
    const samplemap::ScanLog odometry = aces_prefix(600);
    ASSERT_EQ(odometry.scans.size(), 600u);
    // From scan 141 to 157 the robot turns by more than 70° while it drives most of a metre;
    // its odometry stands still from 142 to 156 and reports the whole motion at 157.
    samplemap::ScanLog stalled = odometry;
    for (std::size_t k = 142; k < 157; ++k)
        stalled.scans[k].robot_pose = odometry.scans[141].robot_pose;
    const double turn = std::abs(samplemap::wrap_angle(odometry.scans[157].robot_pose.theta -
                                                       odometry.scans[141].robot_pose.theta));
    ASSERT_GT(turn, 60 * kPi / 180);
    const auto smooth = samplemap::mrpt_adapter::align_scans_slam(odometry).log;
    const auto restarted = samplemap::mrpt_adapter::align_scans_slam(stalled).log;
    // The turn as the matcher saw it, and the heading after it, as without the stall.
    const auto turned = [](const samplemap::ScanLog& log) {
        return compose(inverse(log.scans[141].robot_pose), log.scans[158].robot_pose);
    };
    const Pose2 a = turned(smooth), b = turned(restarted);
    EXPECT_LT(std::abs(samplemap::wrap_angle(a.theta - b.theta)), 1 * kPi / 180);
    EXPECT_LT(std::hypot(a.x - b.x, a.y - b.y), 0.05);
    for (std::size_t k = 157; k < 600; ++k)
        ASSERT_LT(std::abs(samplemap::wrap_angle(smooth.scans[k].robot_pose.theta -
                                                 restarted.scans[k].robot_pose.theta)),
                  2 * kPi / 180)
            << k;
}

}  // namespace
