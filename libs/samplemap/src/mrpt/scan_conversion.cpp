#include "samplemap/mrpt/scan_conversion.h"

namespace samplemap::mrpt_adapter {

Pose2 to_pose2(const mrpt::poses::CPose3D& pose) {
    return {pose.x(), pose.y(), pose.yaw()};
}

Scan to_scan(const mrpt::obs::CObservation2DRangeScan& observation, const Pose2& robot_pose) {
    Scan scan;
    scan.robot_pose = robot_pose;
    scan.sensor_pose = to_pose2(observation.sensorPose);
    const std::size_t n = observation.getScanSize();
    scan.angles.resize(n);
    scan.ranges.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        scan.angles[i] = observation.getScanAngle(i);
        scan.ranges[i] = observation.getScanRangeValidity(i)
                             ? static_cast<double>(observation.getScanRange(i))
                             : Scan::kNoReturn;
    }
    return scan;
}

}  // namespace samplemap::mrpt_adapter
