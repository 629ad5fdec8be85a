#include "mrpt/odometry_rawlog.h"

#include <mrpt/obs/CActionCollection.h>
#include <mrpt/obs/CSensoryFrame.h>

#include <random>
#include <stdexcept>
#include <string>

#include "samplemap/mrpt/scan_conversion.h"

namespace samplemap::mrpt_adapter {

mrpt::obs::CObservation2DRangeScan::Ptr sample_observation(Scan scan,
                                                           const ProjectionOptions& range,
                                                           double time) {
    for (double& r : scan.ranges)
        if (!is_sample_range(r, range)) r = Scan::kNoReturn;
    ObservationOptions options;
    options.max_range = static_cast<float>(range.max_range);
    auto observation = mrpt::obs::CObservation2DRangeScan::Create(to_observation(scan, options));
    observation->sensorLabel = "LASER";
    observation->timestamp = mrpt::Clock::fromDouble(time);
    return observation;
}

std::vector<OdometryEntry> write_odometry_rawlog(mrpt::serialization::CArchive& out,
                                                 const std::vector<const Scan*>& scans,
                                                 const OdometryRawlogOptions& options) {
    std::mt19937_64 random(options.seed);
    std::vector<Pose2> steps(scans.size());  // steps[0] stays zero
    for (std::size_t k = 1; k < scans.size(); ++k)
        steps[k] =
            noisy_step(scans[k - 1]->robot_pose, scans[k]->robot_pose, options.noise, random);
    return write_odometry_rawlog(out, scans, steps, options);
}

std::vector<OdometryEntry> write_odometry_rawlog(mrpt::serialization::CArchive& out,
                                                 const std::vector<const Scan*>& scans,
                                                 const std::vector<Pose2>& steps,
                                                 const OdometryRawlogOptions& options) {
    if (steps.size() != scans.size())
        throw std::invalid_argument("write_odometry_rawlog: " + std::to_string(steps.size()) +
                                    " odometry steps for " + std::to_string(scans.size()) +
                                    " scans");
    std::vector<OdometryEntry> entries;
    entries.reserve(scans.size());
    Pose2 dead_reckoning = scans.empty() ? Pose2{} : scans.front()->robot_pose;
    for (std::size_t k = 0; k < scans.size(); ++k) {
        const double time = options.time0 + options.time_step * static_cast<double>(k);
        const Pose2& step = steps[k];
        dead_reckoning = compose(dead_reckoning, step);
        dead_reckoning.theta = wrap_angle(dead_reckoning.theta);

        mrpt::obs::CActionRobotMovement2D action;
        action.computeFromOdometry(mrpt::poses::CPose2D(step.x, step.y, step.theta),
                                   options.motion);
        action.timestamp = mrpt::Clock::fromDouble(time);
        mrpt::obs::CActionCollection actions;
        actions.insert(action);
        mrpt::obs::CSensoryFrame frame;
        frame.insert(sample_observation(*scans[k], options.range, time));
        out << actions << frame;
        entries.push_back({time, scans[k]->robot_pose, dead_reckoning});
    }
    return entries;
}

}  // namespace samplemap::mrpt_adapter
