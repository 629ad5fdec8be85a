// Scans laid out as COccupancyGridMap2D's insertion needs them, for bench/localisation_experiment:
// shared by localisation_data (which writes the experiment's files) and scan_likelihood_bench.
#pragma once

#include <mrpt/obs/CObservation2DRangeScan.h>

namespace samplemap::bench {

/// The beams re-laid for COccupancyGridMap2D's insertion: MRPT 2.5's grid steps its rays by
/// aperture/N where getScanAngle steps by aperture/(N-1), which would turn the last of 180
/// beams by 1° (17 cm at 10 m). Same ranges, aperture N·step, and the sensor turned so that
/// its first ray keeps its bearing: the grid's rays then hit the true end-points.
inline void lay_out_for_grid(mrpt::obs::CObservation2DRangeScan& obs) {
    const double n = static_cast<double>(obs.getScanSize());
    const double step = obs.aperture / (n - 1.0);
    const double sign = obs.rightToLeft ? 1.0 : -1.0;
    const double first = obs.sensorPose.yaw() - sign * 0.5 * obs.aperture;
    obs.aperture = static_cast<float>(n * step);
    obs.sensorPose.setYawPitchRoll(first + sign * 0.5 * n * step, 0.0, 0.0);
}

}  // namespace samplemap::bench
