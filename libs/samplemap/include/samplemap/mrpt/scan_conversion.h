// MRPT observations <-> the core's plain scan type.
#pragma once

#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/poses/CPose3D.h>

#include <cstddef>
#include <stdexcept>

#include "samplemap/io/input_error.h"
#include "samplemap/types.h"

namespace samplemap::mrpt_adapter {

/// The planar part of an MRPT pose (x, y, yaw); pitch and roll are dropped, as the maps are 2-D.
/// Inline: a particle filter converts a pose for every particle.
inline Pose2 to_pose2(const mrpt::poses::CPose3D& pose) {
    return {pose.x(), pose.y(), pose.yaw()};
}

/// One MRPT 2-D laser scan taken with the robot at `robot_pose`. Beams MRPT marks invalid
/// become Scan::kNoReturn; bearings follow CObservation2DRangeScan::getScanAngle.
Scan to_scan(const mrpt::obs::CObservation2DRangeScan& observation, const Pose2& robot_pose);

struct ObservationOptions {
    /// CObservation2DRangeScan::maxRange (metres). Invalid beams carry it as their range, as
    /// MRPT's own laser drivers write them; readers must look at the validity, not the range.
    float max_range = 80.0f;
    /// How far (radians) a bearing may be from the evenly spaced fan MRPT stores.
    double angle_tolerance = 1e-6;
};

/// The reverse of to_scan, for writing MRPT files: the scan's beams in MRPT's layout. MRPT has
/// no per-beam bearings; it spreads N beams evenly over `aperture`, centred on the sensor's x
/// axis (getScanAngle). So the bearings must be evenly spaced, and their centre goes into the
/// yaw of sensorPose: to_scan of the result gives the same beam end-points (to float
/// precision), though not necessarily the same split between sensor yaw and bearings.
/// No-return beams are marked invalid. Throws std::invalid_argument for fewer than two beams,
/// bearings that are not evenly spaced, or a negative or NaN range.
mrpt::obs::CObservation2DRangeScan to_observation(const Scan& scan,
                                                  const ObservationOptions& options = {});

/// The InputError for scan `index` (0-based) of `log` that to_observation() refused with `e`:
/// "LOG: scan N cannot be stored as an MRPT scan: WHY".
InputError not_an_mrpt_scan(const ScanLog& log, std::size_t index, const std::invalid_argument& e);

/// Throws not_an_mrpt_scan() for the first scan of `log` that to_observation() refuses (one
/// beam, say), so that a command that hands scans to MRPT refuses them before any work.
void check_mrpt_scans(const ScanLog& log);

}  // namespace samplemap::mrpt_adapter
