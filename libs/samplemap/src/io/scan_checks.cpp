#include "io/scan_checks.h"

#include <cmath>

#include "samplemap/io/input_error.h"

namespace samplemap {
namespace {

std::string pose_problem(const Pose2& pose, const char* which) {
    if (!std::isfinite(pose.theta)) return std::string(which) + " pose is not finite";
    if (std::string problem = point_problem(pose.x, pose.y); !problem.empty())
        return std::string(which) + " pose " + problem;
    if (std::abs(pose.theta) > kMaxAngle) return std::string(which) + " heading exceeds 1e4 rad";
    return {};
}

}  // namespace

std::string point_problem(double x, double y) {
    if (!std::isfinite(x) || !std::isfinite(y)) return "is not finite";
    if (std::abs(x) > kMaxCoordinate || std::abs(y) > kMaxCoordinate)
        return "lies more than 1e6 m from the origin";
    return {};
}

std::string scan_problem(const Scan& scan) {
    for (const auto& [pose, which] :
         {std::pair{scan.robot_pose, "robot"}, std::pair{scan.sensor_pose, "sensor"}})
        if (std::string problem = pose_problem(pose, which); !problem.empty()) return problem;
    if (scan.odometry)
        if (std::string problem = pose_problem(*scan.odometry, "odometry"); !problem.empty())
            return problem;
    if (scan.time && !std::isfinite(*scan.time)) return "time stamp is not finite";
    if (scan.angles.size() != scan.ranges.size()) return "bearings and ranges differ in number";
    for (std::size_t i = 0; i < scan.angles.size(); ++i) {
        if (!std::isfinite(scan.angles[i]))
            return "bearing of beam " + std::to_string(i + 1) + " is not a finite angle";
        if (std::abs(scan.angles[i]) > kMaxAngle)
            return "bearing of beam " + std::to_string(i + 1) + " exceeds 1e4 rad";
        if (!(scan.ranges[i] >= 0.0))
            return "range of beam " + std::to_string(i + 1) + " is negative or not a number";
    }
    return {};
}

void check_scans(const ScanLog& log) {
    for (std::size_t s = 0; s < log.scans.size(); ++s)
        if (const std::string problem = scan_problem(log.scans[s]); !problem.empty())
            throw InputError::at(log.source, "scan " + std::to_string(s + 1) + ": " + problem);
}

void require_aligned(const ScanLog& log, bool accept_odometry) {
    if (log.poses_are_odometry && !accept_odometry)
        throw InputError::at(log.source,
                             log.pose_evidence +
                                 ", so its scans are not aligned; align them with MRPT's ICP map "
                                 "builder (--align icp), or accept odometry explicitly "
                                 "(--accept-odometry)");
}

}  // namespace samplemap
