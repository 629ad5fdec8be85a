// The ICP settings both alignments (--align icp, --align slam) match consecutive scans with.
#pragma once

#include <mrpt/slam/CICP.h>

namespace samplemap::mrpt_adapter {

/// ICP as MRPT's icp-slam demo configures it (icp-slam_demo_classic.ini). With CICP's
/// defaults (0.75 m initial matching distance, ALFA 0.5) intel's scans slide along its
/// corridors: 2 m mean pose error on the noisy-odometry test log instead of 0.3 m.
inline mrpt::slam::CICP::TConfigParams scan_matching_icp() {
    mrpt::slam::CICP::TConfigParams icp;
    icp.maxIterations = 80;
    icp.thresholdDist = 0.3;
    icp.thresholdAng = 5.0 * 3.14159265358979323846 / 180.0;
    icp.ALFA = 0.8;
    icp.smallestThresholdDist = 0.05;
    icp.corresponding_points_decimation = 5;
    return icp;
}

}  // namespace samplemap::mrpt_adapter
