// --align slam: a scan matcher against the local map, keyframes, loop closures verified by ICP
// and by their residuals, and MRPT's sparse pose adjustment (pose_graph.h).
#include <mrpt/maps/CSimplePointsMap.h>
#include <mrpt/poses/CPosePDF.h>
#include <mrpt/slam/CICP.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <optional>
#include <string>

#include "geometry/angle.h"
#include "mrpt/icp_parameters.h"
#include "mrpt/pose_graph.h"
#include "samplemap/mrpt/scan_alignment.h"

namespace samplemap::mrpt_adapter {
namespace {

constexpr double kPi = 3.14159265358979323846;

using Points = std::vector<Eigen::Vector2d>;

/// The scan's samples in the robot's frame (Eq. 2.1 with the robot at the origin).
Points robot_frame_points(const Scan& scan, const ProjectionOptions& range) {
    Points points;
    for (std::size_t b = 0; b < scan.ranges.size(); ++b)
        if (is_sample_range(scan.ranges[b], range))
            points.push_back(beam_end(scan.sensor_pose, scan.angles[b], scan.ranges[b]));
    return points;
}

void add_points(mrpt::maps::CSimplePointsMap& map, const Points& points, const Pose2& frame) {
    const double c = std::cos(frame.theta), s = std::sin(frame.theta);
    for (const Eigen::Vector2d& p : points)
        map.insertPointFast(static_cast<float>(frame.x + c * p.x() - s * p.y()),
                            static_cast<float>(frame.y + s * p.x() + c * p.y()), 0.0f);
}

struct Match {
    Pose2 pose;
    double goodness = 0.0;
};

/// ICP of `scan` (robot frame) against `reference`, from `guess`: the scan's pose in the
/// reference's frame and the share of its points matched.
Match match(mrpt::slam::CICP& icp, const mrpt::maps::CSimplePointsMap& reference,
            const mrpt::maps::CSimplePointsMap& scan, const Pose2& guess) {
    mrpt::slam::CICP::TReturnInfo info;
    const mrpt::poses::CPosePDF::Ptr result =
        icp.Align(&reference, &scan, mrpt::poses::CPose2D(guess.x, guess.y, guess.theta), info);
    const mrpt::poses::CPose2D mean = result->getMeanVal();
    return {{mean.x(), mean.y(), mean.phi()}, info.goodness};
}

Eigen::Matrix3d information(double sigma_xy, double sigma_theta) {
    return Eigen::Vector3d(1 / (sigma_xy * sigma_xy), 1 / (sigma_xy * sigma_xy),
                           1 / (sigma_theta * sigma_theta))
        .asDiagonal();
}

/// The scan matcher's ICP: --align icp's, but every point of the scan paired (no decimation)
/// and the matching distance nearly the same at every range (0.01 rad per metre, not 5°), as
/// the scans here reach 40 m: on ACES's raw log, decimated pairs and the wider far threshold
/// leave the chain twice as far from the relations as the odometry is.
mrpt::slam::CICP::TConfigParams chain_icp_parameters() {
    mrpt::slam::CICP::TConfigParams icp = scan_matching_icp();
    icp.corresponding_points_decimation = 1;
    icp.thresholdAng = 0.01;
    return icp;
}

/// The loop-closing ICP: a wider first matching distance than the scan matcher's, as a loop's
/// guess carries the drift since the last loop; it shrinks to the scan matcher's finest.
mrpt::slam::CICP::TConfigParams loop_icp() {
    mrpt::slam::CICP::TConfigParams icp = chain_icp_parameters();
    icp.maxIterations = 150;
    icp.thresholdDist = 1.0;
    icp.thresholdAng = 10.0 * kPi / 180.0;
    icp.ALFA = 0.6;
    return icp;
}

/// The keyframes of the graph and the travel along the scan matcher's path.
struct Keyframes {
    std::vector<std::size_t> scan;  ///< scan index of each keyframe
    std::vector<double> travel;     ///< path length (m) at each keyframe
};

/// The points of keyframe j and of `half` keyframes on either side of it, in the frame
/// `frame_inverse` maps to, leaving out those within `min_travel` of keyframe i along the path
/// (the scan matcher already links them to i).
mrpt::maps::CSimplePointsMap loop_reference(const std::vector<Points>& points,
                                            const Keyframes& keyframes,
                                            const std::vector<Pose2>& estimate, std::size_t j,
                                            std::size_t half, std::size_t i, double min_travel,
                                            const Pose2& frame_inverse) {
    mrpt::maps::CSimplePointsMap reference;
    for (std::size_t w = j >= half ? j - half : 0; w <= j + half && w < i; ++w) {
        if (keyframes.travel[i] - keyframes.travel[w] < min_travel) break;
        add_points(reference, points[keyframes.scan[w]], compose(frame_inverse, estimate[w]));
    }
    return reference;
}

}  // namespace

AlignedLog align_scans_slam(const ScanLog& log, const SlamAlignmentOptions& options,
                            const ProgressCallback& progress) {
    const std::size_t n = log.scans.size();
    AlignedLog aligned;
    aligned.log = log;
    aligned.log.poses_are_odometry = false;
    aligned.log.pose_evidence =
        "odometry corrected on a pose graph (MRPT's sparse pose adjustment)";
    if (n == 0) {
        aligned.loops = LoopClosing{};
        return aligned;
    }

    std::vector<Points> points(n);
    for (std::size_t k = 0; k < n; ++k)
        points[k] = robot_frame_points(log.scans[k], options.range);

    // The scan matcher: each scan against the points of the last keyframes, from the
    // odometry's prediction.
    mrpt::slam::CICP chain_icp(chain_icp_parameters());
    std::vector<Pose2> front(n);
    front[0] = log.scans[0].robot_pose;
    Keyframes keyframes;
    keyframes.scan.push_back(0);
    keyframes.travel.push_back(0.0);
    std::vector<double> travel(n, 0.0);
    std::deque<std::size_t> window = {0};
    mrpt::maps::CSimplePointsMap local_map;
    add_points(local_map, points[0], front[0]);
    for (std::size_t k = 1; k < n; ++k) {
        if (progress && (k % 100 == 0 || k + 1 == n))
            progress({"align slam", "scan " + std::to_string(k + 1) + " of " + std::to_string(n)});
        const Pose2 step = compose(inverse(log.scans[k - 1].robot_pose), log.scans[k].robot_pose);
        const Pose2 guess = compose(front[k - 1], step);
        front[k] = guess;
        if (points[k].size() >= 3 && local_map.size() >= 3) {
            mrpt::maps::CSimplePointsMap scan_map;
            add_points(scan_map, points[k], {});
            Match m = match(chain_icp, local_map, scan_map, guess);
            if (m.goodness < options.min_goodness && k >= 2) {
                // Odometry that stalls and then catches up in one reading (csail's) predicts
                // a step the scans do not show, outside ICP's reach: start again from the
                // matcher's own last step and from no motion, and keep the best match.
                const Pose2 last_step = compose(inverse(front[k - 2]), front[k - 1]);
                for (const Pose2& start : {compose(front[k - 1], last_step), front[k - 1]}) {
                    const Match restarted = match(chain_icp, local_map, scan_map, start);
                    if (restarted.goodness > m.goodness) m = restarted;
                }
            }
            if (m.goodness >= options.min_goodness)
                front[k] = m.pose;
            else
                ++aligned.icp_rejected;
        } else {
            ++aligned.icp_rejected;
        }
        travel[k] =
            travel[k - 1] + std::hypot(front[k].x - front[k - 1].x, front[k].y - front[k - 1].y);
        const Pose2& last = front[keyframes.scan.back()];
        const bool far =
            std::hypot(front[k].x - last.x, front[k].y - last.y) >= options.keyframe_distance;
        const bool turned =
            std::abs(wrap_angle(front[k].theta - last.theta)) >= options.keyframe_angle;
        if (!far && !turned) continue;
        keyframes.scan.push_back(k);
        keyframes.travel.push_back(travel[k]);
        window.push_back(k);
        if (window.size() > options.local_map_keyframes) window.pop_front();
        local_map.clear();
        for (const std::size_t w : window)
            add_points(local_map, points[w], front[w]);
    }

    // The graph: keyframes linked by the scan matcher's relative poses.
    const std::size_t m = keyframes.scan.size();
    LoopClosing loops;
    loops.keyframes = m;
    std::vector<PoseGraphEdge> edges;
    std::vector<bool> kept;
    std::vector<Pose2> estimate = {front[0]};
    const Eigen::Matrix3d chain_information =
        information(options.chain_sigma_xy, options.chain_sigma_theta);
    const Eigen::Matrix3d loop_information =
        information(options.loop_sigma_xy, options.loop_sigma_theta);
    mrpt::slam::CICP icp(loop_icp());
    double travel_at_last_loop = 0.0;
    constexpr int kIterations = 20;
    constexpr std::size_t kDropRounds = 10;
    for (std::size_t i = 1; i < m; ++i) {
        if (progress && (i % 20 == 0 || i + 1 == m))
            progress({"align slam", "keyframe " + std::to_string(i + 1) + " of " +
                                        std::to_string(m) + ", " + std::to_string(loops.accepted) +
                                        " loops"});
        const Pose2 relative =
            compose(inverse(front[keyframes.scan[i - 1]]), front[keyframes.scan[i]]);
        estimate.push_back(compose(estimate[i - 1], relative));
        edges.push_back({i - 1, i, relative, chain_information, false});
        kept.push_back(true);

        // Candidates: earlier keyframes far enough along the path, within the radius the
        // drift since the last loop allows, nearest first, at most one per map window.
        const double radius =
            std::min(options.loop_max_radius,
                     options.loop_radius +
                         options.loop_radius_growth * (keyframes.travel[i] - travel_at_last_loop));
        std::vector<std::pair<double, std::size_t>> near;
        for (std::size_t j = 0; j < i; ++j) {
            if (keyframes.travel[i] - keyframes.travel[j] < options.loop_min_travel) break;
            const double d =
                std::hypot(estimate[i].x - estimate[j].x, estimate[i].y - estimate[j].y);
            if (d <= radius) near.emplace_back(d, j);
        }
        std::sort(near.begin(), near.end());
        std::vector<std::size_t> chosen;
        for (const auto& [d, j] : near) {
            if (chosen.size() >= options.loop_candidates) break;
            const bool same_place = std::any_of(chosen.begin(), chosen.end(), [&](std::size_t c) {
                return (c > j ? c - j : j - c) <= 2 * options.loop_map_keyframes;
            });
            if (!same_place) chosen.push_back(j);
        }
        mrpt::maps::CSimplePointsMap scan_map;
        add_points(scan_map, points[keyframes.scan[i]], {});
        bool closed = false;
        for (const std::size_t j : chosen) {
            if (loops.candidates >= options.loop_candidate_budget) break;
            ++loops.candidates;
            // The map around keyframe j, in j's frame, from the keyframes old enough to be
            // outside the path the scan matcher links to i; a wider one where the narrow one
            // does not verify the loop.
            std::optional<Match> accepted;
            for (const std::size_t half :
                 {options.loop_map_keyframes, options.loop_wide_map_keyframes}) {
                if (accepted) break;
                const Pose2 j_inverse = inverse(estimate[j]);
                const mrpt::maps::CSimplePointsMap reference = loop_reference(
                    points, keyframes, estimate, j, half, i, options.loop_min_travel, j_inverse);
                if (reference.size() < 3 || scan_map.size() < 3) continue;
                const Pose2 guess = compose(j_inverse, estimate[i]);
                const Match loop = match(icp, reference, scan_map, guess);
                if (loop.goodness < options.loop_min_goodness) continue;
                if (std::hypot(loop.pose.x - guess.x, loop.pose.y - guess.y) > radius) continue;
                accepted = loop;
            }
            if (!accepted) continue;
            const Match& loop = *accepted;
            edges.push_back({j, i, loop.pose, loop_information, true});
            kept.push_back(true);
            ++loops.accepted;
            closed = true;
        }
        if (!closed) continue;
        RobustOptimisation optimised = optimise_robustly(estimate, edges, options.loop_max_chi2,
                                                         kIterations, kDropRounds, kept);
        estimate = std::move(optimised.poses);
        kept = std::move(optimised.kept);
        travel_at_last_loop = keyframes.travel[i];
    }
    if (loops.accepted > 0) {
        RobustOptimisation optimised =
            optimise_robustly(estimate, edges, options.loop_max_chi2, 100, kDropRounds, kept);
        estimate = std::move(optimised.poses);
        kept = std::move(optimised.kept);
    }
    for (std::size_t e = 0; e < edges.size(); ++e)
        if (edges[e].loop && !kept[e]) ++loops.dropped;
    aligned.loops = loops;

    // Every scan: the scan matcher's pose, corrected as the keyframes around it were, the
    // correction interpolated along the path between them.
    std::vector<Pose2> correction(m);
    for (std::size_t i = 0; i < m; ++i)
        correction[i] = compose(estimate[i], inverse(front[keyframes.scan[i]]));
    for (std::size_t i = 0; i < m; ++i) {
        const std::size_t begin = keyframes.scan[i];
        const std::size_t end = i + 1 < m ? keyframes.scan[i + 1] : n;
        for (std::size_t k = begin; k < end; ++k) {
            Pose2 c = correction[i];
            if (i + 1 < m && keyframes.travel[i + 1] > keyframes.travel[i]) {
                const double s = (travel[k] - keyframes.travel[i]) /
                                 (keyframes.travel[i + 1] - keyframes.travel[i]);
                const Pose2& d = correction[i + 1];
                c = {c.x + s * (d.x - c.x), c.y + s * (d.y - c.y),
                     c.theta + s * wrap_angle(d.theta - c.theta)};
            }
            Pose2 pose = compose(c, front[k]);
            pose.theta = wrap_angle(pose.theta);
            aligned.log.scans[k].robot_pose = pose;
        }
    }
    if (progress) progress({"align slam", "", true});
    return aligned;
}

}  // namespace samplemap::mrpt_adapter
