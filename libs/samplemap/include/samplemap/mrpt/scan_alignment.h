// Aligning odometry logs with MRPT's own ICP map builder, so that a rawlog whose poses are raw
// odometry becomes an aligned log the learning pipeline can use.
#pragma once

#include <cstddef>
#include <string>

#include "samplemap/geometry/projection.h"
#include "samplemap/learning/learn.h"
#include "samplemap/types.h"

namespace samplemap::mrpt_adapter {

struct IcpAlignmentOptions {
    /// The beams ICP matches: the samples (0 < d <= 10 m, as the maps use).
    ProjectionOptions range;
    /// How far (m) and how much (rad) the robot moves before a scan joins the points map the
    /// builder matches against (CMetricMapBuilderICP's insertionLinDistance/AngDistance). Scans
    /// in between are still aligned and kept; they only stay out of the reference map, which
    /// so keeps one copy of each wall instead of hundreds of overlapping ones.
    double insertion_distance = 0.5;
    double insertion_angle = 0.17453292519943295;  // 10°
    /// ICP results with a lower goodness (share of matched points) are rejected, and the scan
    /// keeps its odometry-predicted pose (minICPgoodnessToAccept).
    double min_goodness = 0.4;
};

struct AlignedLog {
    ScanLog log;                   ///< every scan of the input, at its aligned pose
    std::size_t icp_rejected = 0;  ///< scans whose ICP result was rejected (see min_goodness)
};

/// Aligns every scan of `log`, whose robot poses are taken as odometry, with
/// mrpt::slam::CMetricMapBuilderICP in this process: each scan is matched against the map built
/// so far, starting from the odometry's prediction, and every scan is kept (the builder's own
/// simplemap keeps only the scans it inserts). The builder runs on every scan (its
/// localisation distances are zero). MRPT asserts that odometry carries timestamps, which
/// rawlogs often lack (MRPT's localization_demo.rawlog); the log's own stamps play no part
/// here: scan k (from 0) and its odometry are stamped (k+1)·0.1 s. `progress` sees "scan k of n".
/// Throws InputError naming the scan for one MRPT cannot hold (fewer than two beams, or bearings
/// that are not evenly spaced).
AlignedLog align_scans_icp(const ScanLog& log, const IcpAlignmentOptions& options = {},
                           const ProgressCallback& progress = {});

/// `log` as an MRPT simplemap (robot pose + a sensory frame with the scan, all beams, no-returns
/// invalid, scan k stamped (k+1)·0.1 s), in the gzipped archive MRPT's apps read as .simplemap.
/// Throws InputError as align_scans_icp does.
std::string simplemap_file_bytes(const ScanLog& log);

}  // namespace samplemap::mrpt_adapter
