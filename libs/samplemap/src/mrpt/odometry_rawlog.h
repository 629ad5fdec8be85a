// Rawlogs of aligned scans with odometry, simulated from their poses or recorded by the robot:
// the input of the localisation experiment (bench/localisation_experiment) and of the alignment
// tests, which then know the true pose of every scan.
#pragma once

#include <mrpt/obs/CActionRobotMovement2D.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/serialization/CArchive.h>

#include <cstdint>
#include <vector>

#include "localisation/odometry_noise.h"
#include "samplemap/geometry/projection.h"
#include "samplemap/types.h"

namespace samplemap::mrpt_adapter {

/// `scan` as an MRPT observation stamped `time` (seconds), with every beam that is not a sample
/// under `range` (no-returns included) marked invalid, so MRPT maps built from it hold exactly
/// the scan's samples.
mrpt::obs::CObservation2DRangeScan::Ptr sample_observation(Scan scan,
                                                           const ProjectionOptions& range,
                                                           double time);

struct OdometryRawlogOptions {
    OdometryNoise noise;          ///< simulated odometry only
    std::uint64_t seed = 0;       ///< of the std::mt19937_64 the noise is drawn from (simulated)
    ProjectionOptions range;      ///< which beams are samples (0 < d <= 10 m)
    double time0 = 1e9 + 0.0625;  ///< stamp of entry 0, seconds: exact in binary, fractional
    double time_step = 0.125;     ///< seconds between entries
    /// The motion model stored with each action (its mean is the noisy step).
    mrpt::obs::CActionRobotMovement2D::TMotionModelOptions motion;
};

/// One entry of the rawlog: its stamp, the true pose and the dead-reckoned one.
struct OdometryEntry {
    double time = 0.0;
    Pose2 truth;
    Pose2 dead_reckoning;
};

/// Writes one action/observation pair per scan to `out`: a CActionRobotMovement2D from the noisy
/// odometry step (odometry_noise.h; the first step is zero) and a CSensoryFrame with the scan
/// (sample_observation), entry k stamped time0 + k·time_step. Dead reckoning starts at the first
/// scan's true pose. Same seed, same file.
std::vector<OdometryEntry> write_odometry_rawlog(mrpt::serialization::CArchive& out,
                                                 const std::vector<const Scan*>& scans,
                                                 const OdometryRawlogOptions& options);

/// As write_odometry_rawlog, with the odometry steps given: steps[k] is the motion from scan k−1
/// to scan k in the frame of the former (steps[0], before the first scan, is written as given;
/// zero for pf-localization, which skips its first entry), e.g. a raw log's recorded odometry
/// (localisation/raw_odometry.h). `options.noise` and `options.seed` are not used. Throws
/// std::invalid_argument unless there is one step per scan.
std::vector<OdometryEntry> write_odometry_rawlog(mrpt::serialization::CArchive& out,
                                                 const std::vector<const Scan*>& scans,
                                                 const std::vector<Pose2>& steps,
                                                 const OdometryRawlogOptions& options);

}  // namespace samplemap::mrpt_adapter
