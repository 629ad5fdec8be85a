#include "mrpt/pose_graph.h"

#include <mrpt/graphs/CNetworkOfPoses.h>
#include <mrpt/graphslam/levmarq.h>
#include <mrpt/poses/CPosePDFGaussianInf.h>

#include <cmath>

#include "geometry/angle.h"

namespace samplemap::mrpt_adapter {
namespace {

double angle_between(const Pose2& a, const Pose2& b) {
    return std::abs(wrap_angle(b.theta - a.theta));
}

}  // namespace

std::vector<std::size_t> select_keyframes(const std::vector<Pose2>& poses, double distance,
                                          double angle) {
    std::vector<std::size_t> keyframes;
    for (std::size_t k = 0; k < poses.size(); ++k) {
        if (!keyframes.empty()) {
            const Pose2& last = poses[keyframes.back()];
            const double moved = std::hypot(poses[k].x - last.x, poses[k].y - last.y);
            if (moved < distance && angle_between(last, poses[k]) < angle) continue;
        }
        keyframes.push_back(k);
    }
    return keyframes;
}

Pose2 edge_residual(const std::vector<Pose2>& poses, const PoseGraphEdge& edge) {
    const Pose2 predicted = compose(inverse(poses[edge.from]), poses[edge.to]);
    Pose2 e = compose(inverse(edge.measurement), predicted);
    e.theta = wrap_angle(e.theta);
    return e;
}

double edge_chi2(const std::vector<Pose2>& poses, const PoseGraphEdge& edge) {
    const Pose2 e = edge_residual(poses, edge);
    const Eigen::Vector3d v(e.x, e.y, e.theta);
    return v.dot(edge.information * v);
}

namespace {

std::vector<Pose2> optimise_kept(const std::vector<Pose2>& poses,
                                 const std::vector<PoseGraphEdge>& edges,
                                 const std::vector<bool>& kept, int iterations) {
    mrpt::graphs::CNetworkOfPoses2DInf graph;
    for (std::size_t n = 0; n < poses.size(); ++n)
        graph.nodes[n] = mrpt::poses::CPose2D(poses[n].x, poses[n].y, poses[n].theta);
    graph.root = 0;
    for (std::size_t e = 0; e < edges.size(); ++e) {
        if (!kept[e]) continue;
        const PoseGraphEdge& edge = edges[e];
        mrpt::math::CMatrixDouble33 information;
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c)
                information(r, c) = edge.information(r, c);
        graph.insertEdge(edge.from, edge.to,
                         mrpt::poses::CPosePDFGaussianInf(
                             mrpt::poses::CPose2D(edge.measurement.x, edge.measurement.y,
                                                  edge.measurement.theta),
                             information));
    }
    mrpt::graphslam::TResultInfoSpaLevMarq info;
    mrpt::containers::yaml parameters = mrpt::containers::yaml::Map();
    parameters["max_iterations"] = static_cast<uint64_t>(iterations);
    mrpt::graphslam::optimize_graph_spa_levmarq(graph, info, nullptr, parameters);
    std::vector<Pose2> optimised(poses.size());
    for (std::size_t n = 0; n < poses.size(); ++n) {
        const mrpt::poses::CPose2D& p = graph.nodes.at(n);
        optimised[n] = {p.x(), p.y(), p.phi()};
    }
    return optimised;
}

}  // namespace

std::vector<Pose2> optimise_pose_graph(const std::vector<Pose2>& poses,
                                       const std::vector<PoseGraphEdge>& edges, int iterations) {
    return optimise_kept(poses, edges, std::vector<bool>(edges.size(), true), iterations);
}

RobustOptimisation optimise_robustly(const std::vector<Pose2>& poses,
                                     const std::vector<PoseGraphEdge>& edges, double max_chi2,
                                     int iterations, std::size_t max_rounds,
                                     std::vector<bool> kept) {
    RobustOptimisation result;
    result.kept = kept.empty() ? std::vector<bool>(edges.size(), true) : std::move(kept);
    result.poses = poses;
    while (result.rounds < max_rounds) {
        result.poses = optimise_kept(result.poses, edges, result.kept, iterations);
        ++result.rounds;
        if (result.rounds == max_rounds) break;
        std::size_t worst = edges.size();
        double worst_chi2 = max_chi2;
        for (std::size_t e = 0; e < edges.size(); ++e) {
            if (!edges[e].loop || !result.kept[e]) continue;
            const double chi2 = edge_chi2(result.poses, edges[e]);
            if (chi2 > worst_chi2) worst_chi2 = chi2, worst = e;
        }
        if (worst == edges.size()) break;
        result.kept[worst] = false;
        ++result.dropped;
    }
    return result;
}

}  // namespace samplemap::mrpt_adapter
