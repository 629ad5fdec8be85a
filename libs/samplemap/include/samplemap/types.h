// Plain data shared by every part of the core: poses, aligned scans and samples.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace samplemap {

/// A planar pose (x, y in metres, theta in radians).
struct Pose2 {
    double x = 0.0;
    double y = 0.0;
    double theta = 0.0;
};

/// a ⊕ b: the pose b, given in the frame of a, expressed in a's parent frame.
inline Pose2 compose(const Pose2& a, const Pose2& b) {
    const double c = std::cos(a.theta), s = std::sin(a.theta);
    return {a.x + c * b.x - s * b.y, a.y + s * b.x + c * b.y, a.theta + b.theta};
}

/// ⊖a: the inverse pose, so that compose(inverse(a), a) is the identity.
inline Pose2 inverse(const Pose2& a) {
    const double c = std::cos(a.theta), s = std::sin(a.theta);
    return {-c * a.x - s * a.y, s * a.x - c * a.y, -a.theta};
}

/// One aligned laser scan: where the robot was, where the sensor sits on it, and the beams.
/// Beam i has bearing angles[i] (radians, counter-clockwise in the sensor frame) and
/// range ranges[i] (metres). A beam that saw nothing holds kNoReturn.
struct Scan {
    static constexpr double kNoReturn = std::numeric_limits<double>::infinity();

    Pose2 robot_pose;   ///< robot in the world (corrected / aligned, or odometry: ScanLog)
    Pose2 sensor_pose;  ///< sensor on the robot
    std::vector<double> angles;
    std::vector<double> ranges;
    /// The robot's odometry at the scan, as the log records it (CARMEN's odometry fields, an
    /// MRPT rawlog's pose); absent when the log has none, or only copies of its poses there.
    std::optional<Pose2> odometry;
    /// When the scan was taken, seconds on the log's clock (CARMEN's ipc_timestamp), if stated.
    std::optional<double> time;

    Pose2 sensor_in_world() const { return compose(robot_pose, sensor_pose); }
};

inline bool is_no_return(double range) {
    return std::isinf(range);
}

/// Position of a sample in its SampleSet.
using SampleIndex = std::uint32_t;

/// A model (a sample-based map) is a set of distinct indices into the sample set, so every map
/// point is a real measurement by construction.
using Model = std::vector<SampleIndex>;

/// The positions of a model's samples, in model order.
inline std::vector<Eigen::Vector2d> model_points(const std::vector<Eigen::Vector2d>& samples,
                                                 const Model& model) {
    std::vector<Eigen::Vector2d> points;
    points.reserve(model.size());
    for (const SampleIndex i : model)
        points.push_back(samples[i]);
    return points;
}

/// A sequence of aligned scans read from one log, in the order of the log.
struct ScanLog {
    std::string source;  ///< file the scans came from
    std::string format;  ///< e.g. "carmen", "mrpt-simplemap", "mrpt-rawlog"
    std::vector<Scan> scans;
    /// Whether the scans' robot_pose is the robot's raw odometry rather than an aligned pose
    /// (an MRPT rawlog, a raw CARMEN log): a map of such poses is smeared, so readers refuse
    /// them unless odometry is accepted or aligned first.
    bool poses_are_odometry = false;
    /// Why the reader took the poses as it did, a phrase for the user ("ODOM lines and no NEFF
    /// line of a mapper"); empty when the format decides.
    std::string pose_evidence;
    /// What the reader found suspicious but could read, one sentence each, for the user.
    std::vector<std::string> warnings;
    /// The reading the reader took to mean "no return" (CARMEN: PARAM's maximum or a repeated
    /// maximal reading), metres; 0 when there is none. A log whose every reading is a no-return
    /// is told by it.
    double no_return_range = 0.0;
};

/// Where a sample came from: the scan and the beam within it.
struct SampleOrigin {
    std::uint32_t scan = 0;
    std::uint32_t beam = 0;
};

/// The data set D = {x_1 … x_n}: projected end-points (Eq. 2.1), each with its origin, so that
/// every map point can be traced back to the measurement that produced it.
struct SampleSet {
    std::vector<Eigen::Vector2d> points;
    std::vector<SampleOrigin> origins;

    std::size_t size() const { return points.size(); }
    bool empty() const { return points.empty(); }
};

}  // namespace samplemap
