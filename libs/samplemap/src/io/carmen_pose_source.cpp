#include "io/carmen_pose_source.h"

#include <cmath>

namespace samplemap {
namespace {

constexpr double kPi = 3.14159265358979323846;
// Poses written with 6 decimals leave a fixed laser offset varying in its last digits; a
// corrector's poses move by centimetres.
constexpr double kOffsetTolerance = 1e-3;  // m and rad

double wrapped(double angle) {
    return std::remainder(angle, 2 * kPi);
}

// Whether every scan's pose is its odometry composed with one fixed offset (identity included),
// as a raw log writes them: the pose is then odometry too, not a correction.
bool poses_follow_odometry(const ScanLog& log) {
    bool first = true;
    Pose2 offset;
    for (const Scan& scan : log.scans) {
        if (!scan.odometry) continue;
        const Pose2 o = compose(inverse(*scan.odometry), scan.robot_pose);
        if (first) {
            offset = o, first = false;
            continue;
        }
        if (std::hypot(o.x - offset.x, o.y - offset.y) > kOffsetTolerance ||
            std::abs(wrapped(o.theta - offset.theta)) > kOffsetTolerance)
            return false;
    }
    return true;
}

// Scans whose pose equals the previous scan's, bit for bit.
std::size_t repeated_poses(const ScanLog& log) {
    std::size_t repeats = 0;
    for (std::size_t k = 1; k < log.scans.size(); ++k) {
        const Pose2& a = log.scans[k - 1].robot_pose;
        const Pose2& b = log.scans[k].robot_pose;
        repeats += a.x == b.x && a.y == b.y && a.theta == b.theta;
    }
    return repeats;
}

void drop_odometry(ScanLog& log) {
    for (Scan& scan : log.scans)
        scan.odometry.reset();
}

}  // namespace

void classify_carmen_poses(ScanLog& log, const CarmenMessages& messages) {
    log.poses_are_odometry = false;
    if (!poses_follow_odometry(log)) {
        log.pose_evidence = "poses corrected beside their odometry fields";
        return;
    }
    if (messages.neff_lines > 0) {
        log.pose_evidence = "a mapper's output (NEFF lines)";
        drop_odometry(log);
        return;
    }
    const std::size_t repeats = repeated_poses(log);
    const bool standing = repeats >= kStandingRepeats && 100 * repeats >= log.scans.size();
    if (messages.odom_lines > 0 || standing) {
        log.poses_are_odometry = true;
        log.pose_evidence =
            std::string("a raw CARMEN log (") +
            (messages.odom_lines > 0
                 ? "ODOM lines"
                 : std::to_string(repeats) + " scans repeat the pose before them exactly") +
            ", no NEFF line of a mapper): its poses are the robot's odometry";
        return;
    }
    log.pose_evidence.clear();
    drop_odometry(log);
}

}  // namespace samplemap
