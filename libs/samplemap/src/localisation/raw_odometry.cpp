#include "localisation/raw_odometry.h"

#include "evaluation/relation_error.h"
#include "geometry/angle.h"
#include "samplemap/io/input_error.h"

namespace samplemap {

std::vector<Pose2> raw_odometry_at(const ScanLog& corrected, const std::string& corrected_source,
                                   const ScanLog& raw) {
    if (!raw.poses_are_odometry)
        throw InputError::at(raw.source,
                             "its poses are aligned, not the robot's odometry: give the log as "
                             "recorded");
    const std::vector<std::size_t> match = match_scans_by_ranges(corrected, raw, corrected_source);
    std::vector<Pose2> poses;
    poses.reserve(match.size());
    for (std::size_t s = 0; s < match.size(); ++s)
        poses.push_back(compose(raw.scans[match[s]].sensor_in_world(),
                                inverse(corrected.scans[s].sensor_pose)));
    return poses;
}

std::vector<Pose2> relative_steps(const std::vector<Pose2>& poses) {
    std::vector<Pose2> steps;
    steps.reserve(poses.size());
    for (std::size_t k = 0; k < poses.size(); ++k) {
        Pose2 step;
        if (k > 0) step = compose(inverse(poses[k - 1]), poses[k]);
        step.theta = wrap_angle(step.theta);
        steps.push_back(step);
    }
    return steps;
}

}  // namespace samplemap
