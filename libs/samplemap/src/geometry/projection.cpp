#include "samplemap/geometry/projection.h"

namespace samplemap {

SampleSet project(const ScanLog& log, const ProjectionOptions& options) {
    SampleSet samples;
    for (std::size_t s = 0; s < log.scans.size(); ++s) {
        const Scan& scan = log.scans[s];
        const Pose2 sensor = scan.sensor_in_world();
        for (std::size_t b = 0; b < scan.ranges.size(); ++b) {
            const double d = scan.ranges[b];
            if (!is_sample_range(d, options)) continue;
            samples.points.push_back(beam_end(sensor, scan.angles[b], d));
            samples.origins.push_back(
                {static_cast<std::uint32_t>(s), static_cast<std::uint32_t>(b)});
        }
    }
    return samples;
}

}  // namespace samplemap
