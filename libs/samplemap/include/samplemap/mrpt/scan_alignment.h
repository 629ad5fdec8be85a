// Aligning odometry logs with MRPT's own ICP map builder, so that a rawlog whose poses are raw
// odometry becomes an aligned log the learning pipeline can use.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include "samplemap/geometry/projection.h"
#include "samplemap/learning/learn.h"
#include "samplemap/types.h"

namespace samplemap::mrpt_adapter {

struct IcpAlignmentOptions {
    /// The beams ICP matches: the samples (0 < d <= 10 m, as the maps use).
    ProjectionOptions range;
    /// How far (m) and how much (rad) the robot moves before a scan joins the points map the
    /// builder matches against (CMetricMapBuilderICP's insertionLinDistance/AngDistance). Scans
    /// in between are still aligned and kept; they only stay out of the reference map, which
    /// so keeps one copy of each wall instead of hundreds of overlapping ones.
    double insertion_distance = 0.5;
    double insertion_angle = 0.17453292519943295;  // 10°
    /// ICP results with a lower goodness (share of matched points) are rejected, and the scan
    /// keeps its odometry-predicted pose (minICPgoodnessToAccept).
    double min_goodness = 0.4;
};

/// --align slam: scan matching against the last keyframes (the local map), keyframes as the
/// nodes of a pose graph, loop closures found by matching each new keyframe against the map
/// around earlier ones, and the graph optimised by MRPT's sparse pose adjustment
/// (mrpt::graphslam::optimize_graph_spa_levmarq) with false loops dropped by their residuals.
struct SlamAlignmentOptions {
    /// The beams matched: every reading up to 40 m, beyond the maps' 10 m, since what the far
    /// beams see (a corridor's end) holds the scans in place along corridors.
    ProjectionOptions range{0.0, 40.0};
    /// A scan becomes a keyframe when the robot has moved this far (m) or turned this much
    /// (rad) since the last one, as the scan matcher estimates.
    double keyframe_distance = 0.5;
    double keyframe_angle = 0.35;  // 20°
    /// The scan matcher's reference: the points of the last so many keyframes.
    std::size_t local_map_keyframes = 10;
    /// Scan matches with a lower ICP goodness (share of points matched) keep the odometry's
    /// prediction.
    double min_goodness = 0.4;
    /// Only keyframes this far apart along the path (m) can close a loop: nearer ones are
    /// already linked by the scan matcher.
    double loop_min_travel = 10.0;
    /// The search radius (m) around a new keyframe's estimate: `loop_radius` plus
    /// `loop_radius_growth` per metre travelled since the last accepted loop (odometry's
    /// uncertainty grows with the path), at most `loop_max_radius`.
    double loop_radius = 1.0;
    double loop_radius_growth = 0.05;
    double loop_max_radius = 8.0;
    /// Each earlier keyframe is matched with the map of this many keyframes on either side;
    /// a candidate that map does not verify is matched again with `loop_wide_map_keyframes` on
    /// either side: where the log holds few scans per metre of path (MIT CSAIL's), the narrow
    /// map covers too little of what the new scan sees to reach the goodness, and a wide map
    /// for every candidate (carrying the drift of a longer stretch) loosens ACES's loops.
    std::size_t loop_map_keyframes = 3;
    std::size_t loop_wide_map_keyframes = 6;
    /// Candidates matched per new keyframe (nearest first, from different places), and in all.
    std::size_t loop_candidates = 3;
    std::size_t loop_candidate_budget = 50000;
    /// A loop match is accepted with at least this ICP goodness.
    double loop_min_goodness = 0.7;
    /// Standard deviations (m, rad) weighting the scan matcher's and the loops' edges.
    double chain_sigma_xy = 0.02;
    double chain_sigma_theta = 0.01;
    double loop_sigma_xy = 0.1;
    double loop_sigma_theta = 0.03;
    /// Loops whose χ² after optimisation exceeds this are dropped as false (χ² with 3 degrees
    /// of freedom, 99.9 %).
    double loop_max_chi2 = 16.27;
};

/// What loop closing did.
struct LoopClosing {
    std::size_t keyframes = 0;
    std::size_t candidates = 0;  ///< keyframe pairs matched as possible loops
    std::size_t accepted = 0;    ///< loop edges the matches verified and added to the graph
    std::size_t dropped = 0;     ///< of those, dropped as false by their residuals
};

struct AlignedLog {
    ScanLog log;                       ///< every scan of the input, at its aligned pose
    std::size_t icp_rejected = 0;      ///< scans whose ICP result was rejected (see min_goodness)
    std::optional<LoopClosing> loops;  ///< --align slam only
};

/// Aligns every scan of `log`, whose robot poses are taken as odometry, with
/// mrpt::slam::CMetricMapBuilderICP in this process: each scan is matched against the map built
/// so far, starting from the odometry's prediction, and every scan is kept (the builder's own
/// simplemap keeps only the scans it inserts). The builder runs on every scan (its
/// localisation distances are zero). MRPT asserts that odometry carries timestamps, which
/// rawlogs often lack (MRPT's localization_demo.rawlog); the log's own stamps play no part
/// here: scan k (from 0) and its odometry are stamped (k+1)·0.1 s. `progress` sees "scan k of n".
/// Throws InputError naming the scan for one MRPT cannot hold (fewer than two beams, or bearings
/// that are not evenly spaced).
AlignedLog align_scans_icp(const ScanLog& log, const IcpAlignmentOptions& options = {},
                           const ProgressCallback& progress = {});

/// Aligns every scan of `log`, whose robot poses are taken as odometry, by
/// SlamAlignmentOptions's method, in the odometry's frame (the first scan keeps its pose).
/// Scans between keyframes follow the scan matcher, their correction interpolated between the
/// keyframes'. Deterministic. `progress` sees "scan k of n" and then "keyframe k of n".
AlignedLog align_scans_slam(const ScanLog& log, const SlamAlignmentOptions& options = {},
                            const ProgressCallback& progress = {});

/// `log` as an MRPT simplemap (robot pose + a sensory frame with the scan, all beams, no-returns
/// invalid, scan k stamped (k+1)·0.1 s), in the gzipped archive MRPT's apps read as .simplemap.
/// Throws InputError as align_scans_icp does.
std::string simplemap_file_bytes(const ScanLog& log);

}  // namespace samplemap::mrpt_adapter
