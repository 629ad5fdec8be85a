#include "samplemap/mrpt/scan_conversion.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace samplemap::mrpt_adapter {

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

mrpt::obs::CObservation2DRangeScan to_observation(const Scan& scan,
                                                  const ObservationOptions& options) {
    const std::size_t n = scan.angles.size();
    if (n < 2 || scan.ranges.size() != n)
        throw std::invalid_argument("to_observation: needs at least two beams, one range each");
    const double first = scan.angles.front(), last = scan.angles.back();
    const double step = (last - first) / static_cast<double>(n - 1);
    for (std::size_t i = 0; i < n; ++i)
        if (!(std::abs(scan.angles[i] - (first + step * static_cast<double>(i))) <=
              options.angle_tolerance))
            throw std::invalid_argument("to_observation: bearing " + std::to_string(i) +
                                        " is not on an evenly spaced fan");

    mrpt::obs::CObservation2DRangeScan observation;
    observation.aperture = static_cast<float>(std::abs(last - first));
    observation.rightToLeft = last >= first;  // counter-clockwise, as Scan::angles
    observation.maxRange = options.max_range;
    const Pose2 sensor = compose(scan.sensor_pose, {0.0, 0.0, 0.5 * (first + last)});
    observation.sensorPose = mrpt::poses::CPose3D(sensor.x, sensor.y, 0.0, sensor.theta, 0.0, 0.0);
    observation.resizeScan(n);
    for (std::size_t i = 0; i < n; ++i) {
        const double r = scan.ranges[i];
        if (!(r >= 0.0)) throw std::invalid_argument("to_observation: negative or NaN range");
        const bool valid = !is_no_return(r);
        observation.setScanRange(i, valid ? static_cast<float>(r) : options.max_range);
        observation.setScanRangeValidity(i, valid);
    }
    return observation;
}

InputError not_an_mrpt_scan(const ScanLog& log, std::size_t index, const std::invalid_argument& e) {
    std::string why = e.what();
    why = why.substr(why.find(": ") == std::string::npos ? 0 : why.find(": ") + 2);
    return InputError::at(log.source, "scan " + std::to_string(index + 1) +
                                          " cannot be stored as an MRPT scan: " + why);
}

void check_mrpt_scans(const ScanLog& log) {
    for (std::size_t k = 0; k < log.scans.size(); ++k) {
        try {
            to_observation(log.scans[k]);
        } catch (const std::invalid_argument& e) {
            throw not_an_mrpt_scan(log, k, e);
        }
    }
}

}  // namespace samplemap::mrpt_adapter
