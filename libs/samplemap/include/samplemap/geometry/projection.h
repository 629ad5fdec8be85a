// Aligned scans -> samples (thesis Eq. 2.1).
#pragma once

#include "samplemap/defaults.h"
#include "samplemap/types.h"

namespace samplemap {

struct ProjectionOptions {
    /// Only ranges min_range < d <= max_range become samples; the thesis uses 0 < d <= 10 m.
    double min_range = 0.0;
    double max_range = defaults::max_range;
};

/// Eq. 2.1 with the sensor's mounting pose: x = robot ⊕ sensor ⊕ (d cos φ, d sin φ).
/// The thesis writes the bearing as r_θ − φ (beams numbered clockwise); the scans here store
/// counter-clockwise bearings, so the sign is folded into Scan::angles. No-return beams,
/// non-finite and out-of-range readings never become samples.
SampleSet project(const ScanLog& log, const ProjectionOptions& options = {});

/// The end-point of a beam of length `range` and bearing `angle` (sensor frame) from a sensor
/// at `sensor` in the world: the one place Eq. 2.1 is evaluated, so that every user of a
/// beam's end-point (samples, ray casting) agrees on it to the last bit.
inline Eigen::Vector2d beam_end(const Pose2& sensor, double angle, double range) {
    const double bearing = sensor.theta + angle;
    return {sensor.x + range * std::cos(bearing), sensor.y + range * std::sin(bearing)};
}

/// True when a reading becomes a sample under the options (the range filter of Eq. 2.1).
inline bool is_sample_range(double range, const ProjectionOptions& options) {
    return std::isfinite(range) && range > options.min_range && range <= options.max_range;
}

}  // namespace samplemap
