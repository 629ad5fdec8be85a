#include "samplemap/mrpt/scan_alignment.h"

#include <mrpt/io/CMemoryStream.h>
#include <mrpt/maps/CSimplePointsMap.h>
#include <mrpt/obs/CObservationOdometry.h>
#include <mrpt/obs/CSensoryFrame.h>
#include <mrpt/poses/CPose3DPDFGaussian.h>
#include <mrpt/serialization/CArchive.h>
#include <mrpt/slam/CMetricMapBuilderICP.h>

#include <algorithm>
#include <stdexcept>

#include "io/gzip.h"
#include "mrpt/icp_parameters.h"
#include "mrpt/odometry_rawlog.h"
#include "samplemap/io/input_error.h"
#include "samplemap/mrpt/scan_conversion.h"

namespace samplemap::mrpt_adapter {
namespace {

constexpr double kTimeStep = 0.1;  // s, within CRobot2DPoseEstimator's odometry age (1 s)

// The stamp of scan k (from 0), seconds: the log's own stamps, if any, are not used.
double scan_time(std::size_t k) {
    return kTimeStep * static_cast<double>(k + 1);
}

mrpt::poses::CPose2D to_cpose2d(const Pose2& p) {
    return mrpt::poses::CPose2D(p.x, p.y, p.theta);
}

}  // namespace

AlignedLog align_scans_icp(const ScanLog& log, const IcpAlignmentOptions& options,
                           const ProgressCallback& progress) {
    mrpt::slam::CMetricMapBuilderICP builder;
    builder.setVerbosityLevel(mrpt::system::LVL_ERROR);
    builder.ICP_options.insertionLinDistance = options.insertion_distance;
    builder.ICP_options.insertionAngDistance = options.insertion_angle;
    builder.ICP_options.localizationLinDistance = 0.0;
    builder.ICP_options.localizationAngDistance = 0.0;
    builder.ICP_options.minICPgoodnessToAccept = options.min_goodness;
    builder.ICP_params = scan_matching_icp();
    mrpt::maps::CSimplePointsMap::TMapDefinition points_map;
    points_map.insertionOpts.minDistBetweenLaserPoints = 0.05f;
    builder.ICP_options.mapInitializers.push_back(points_map);
    builder.initialize(mrpt::maps::CSimpleMap());

    AlignedLog aligned;
    aligned.log = log;
    const std::size_t n = log.scans.size();
    for (std::size_t k = 0; k < n; ++k) {
        if (progress && (k % 10 == 0 || k + 1 == n))
            progress({"align icp", "scan " + std::to_string(k + 1) + " of " + std::to_string(n)});
        Scan& scan = aligned.log.scans[k];
        const double time = scan_time(k);
        auto odometry = mrpt::obs::CObservationOdometry::Create();
        odometry->odometry = to_cpose2d(log.scans[k].robot_pose);
        odometry->timestamp = mrpt::Clock::fromDouble(time);
        builder.processObservation(odometry);
        const mrpt::poses::CPose3D predicted = builder.getCurrentPoseEstimation()->getMeanVal();
        mrpt::obs::CObservation2DRangeScan::Ptr observation;
        try {
            observation = sample_observation(scan, options.range, time);
        } catch (const std::invalid_argument& e) {
            throw not_an_mrpt_scan(log, k, e);
        }
        builder.processObservation(observation);
        const mrpt::poses::CPose3D pose = builder.getCurrentPoseEstimation()->getMeanVal();
        if (k > 0 && pose == predicted) ++aligned.icp_rejected;
        scan.robot_pose = to_pose2(pose);
    }
    if (progress) progress({"align icp", "", true});
    aligned.log.poses_are_odometry = false;
    aligned.log.pose_evidence = "aligned by ICP";
    return aligned;
}

std::string simplemap_file_bytes(const ScanLog& log) {
    mrpt::maps::CSimpleMap simplemap;
    for (std::size_t k = 0; k < log.scans.size(); ++k) {
        const Scan& scan = log.scans[k];
        ObservationOptions observation_options;
        for (const double r : scan.ranges)
            if (!is_no_return(r))
                observation_options.max_range =
                    std::max(observation_options.max_range, static_cast<float>(r));
        mrpt::obs::CObservation2DRangeScan::Ptr observation;
        try {
            observation = mrpt::obs::CObservation2DRangeScan::Create(
                to_observation(scan, observation_options));
        } catch (const std::invalid_argument& e) {
            throw not_an_mrpt_scan(log, k, e);
        }
        observation->sensorLabel = "LASER";
        // Not now(), MRPT's default: the same log gives the same file.
        observation->timestamp = mrpt::Clock::fromDouble(scan_time(k));
        auto frame = mrpt::obs::CSensoryFrame::Create();
        frame->insert(observation);
        const Pose2& p = scan.robot_pose;
        simplemap.insert(mrpt::poses::CPose3DPDFGaussian::Create(
                             mrpt::poses::CPose3D(p.x, p.y, 0.0, p.theta, 0.0, 0.0)),
                         frame);
    }
    mrpt::io::CMemoryStream memory;
    mrpt::serialization::archiveFrom(memory) << simplemap;
    return gzip_compress(std::string(static_cast<const char*>(memory.getRawBufferData()),
                                     static_cast<std::size_t>(memory.getTotalBytesCount())));
}

}  // namespace samplemap::mrpt_adapter
