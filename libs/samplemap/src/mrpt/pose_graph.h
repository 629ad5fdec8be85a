// The pose graph of --align slam: keyframes as nodes, scan-matching chain and loop closures as
// edges, optimised by MRPT's sparse pose adjustment (mrpt::graphslam::optimize_graph_spa_levmarq
// on a CNetworkOfPoses2DInf), with false loops dropped by their residuals.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "samplemap/types.h"

namespace samplemap::mrpt_adapter {

/// The indices of the poses that become keyframes: the first, then each pose at least
/// `distance` metres or `angle` radians from the last keyframe.
std::vector<std::size_t> select_keyframes(const std::vector<Pose2>& poses, double distance,
                                          double angle);

/// A measured relative pose of node `to` in the frame of node `from`, weighted by
/// `information` (the inverse covariance of x, y, θ).
struct PoseGraphEdge {
    std::size_t from = 0;
    std::size_t to = 0;
    Pose2 measurement;
    Eigen::Matrix3d information = Eigen::Matrix3d::Identity();
    bool loop = false;  ///< a loop closure (may be dropped), not the scan-matching chain
};

/// The residual of `edge` under `poses`: (poses[from]⁻¹ ⊕ poses[to]) ⊖ measurement, θ wrapped
/// to (−π, π].
Pose2 edge_residual(const std::vector<Pose2>& poses, const PoseGraphEdge& edge);

/// eᵀ Ω e of that residual: χ² with three degrees of freedom when Ω is the true information.
double edge_chi2(const std::vector<Pose2>& poses, const PoseGraphEdge& edge);

/// `poses` moved by MRPT's Levenberg-Marquardt sparse pose adjustment to minimise the sum of
/// every edge's χ², node 0 held fixed, at most `iterations` iterations.
std::vector<Pose2> optimise_pose_graph(const std::vector<Pose2>& poses,
                                       const std::vector<PoseGraphEdge>& edges, int iterations);

struct RobustOptimisation {
    std::vector<Pose2> poses;
    std::vector<bool> kept;   ///< per edge: false for loops dropped as outliers
    std::size_t dropped = 0;  ///< loops dropped
    std::size_t rounds = 0;   ///< optimisations run
};

/// Optimises, then drops the loop edge with the largest χ² while it exceeds `max_chi2` and
/// optimises again (one at a time, since one false loop bends the graph and inflates the
/// residuals of true ones near it), for at most `max_rounds` optimisations: the poses returned
/// are always those optimised over the edges kept. Chain edges are
/// never dropped. Edges already marked not kept in `kept` (if given) stay out.
RobustOptimisation optimise_robustly(const std::vector<Pose2>& poses,
                                     const std::vector<PoseGraphEdge>& edges, double max_chi2,
                                     int iterations, std::size_t max_rounds,
                                     std::vector<bool> kept = {});

}  // namespace samplemap::mrpt_adapter
