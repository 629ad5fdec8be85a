// MRPT observations -> the core's plain scan type.
#pragma once

#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/poses/CPose3D.h>

#include "samplemap/types.h"

namespace samplemap::mrpt_adapter {

/// The planar part of an MRPT pose (x, y, yaw); pitch and roll are dropped, as the maps are 2-D.
Pose2 to_pose2(const mrpt::poses::CPose3D& pose);

/// One MRPT 2-D laser scan taken with the robot at `robot_pose`. Beams MRPT marks invalid
/// become Scan::kNoReturn; bearings follow CObservation2DRangeScan::getScanAngle.
Scan to_scan(const mrpt::obs::CObservation2DRangeScan& observation, const Pose2& robot_pose);

}  // namespace samplemap::mrpt_adapter
