// Large realistic logs for the scale benchmark: copies of a real aligned log laid out on a grid,
// each turned and shifted a little. Real scans keep what a simulator through a drawn floor plan
// would not: the real noise, clutter, people, glass and the density of a real trajectory, which
// the reducers' and optimisers' costs depend on. A copy's scans are the base log's scans with
// the robot poses moved rigidly, so every copy projects to the same number of samples, and the
// copies' sample areas lie at least one maximum range apart, so no ray of occupancy grid sampling
// from a sensor within its copy's area reaches into another copy.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <stdexcept>

#include "geometry/bounding_box.h"
#include "samplemap/geometry/projection.h"

namespace samplemap::bench {

struct TilingOptions {
    std::size_t samples = 1000000;  ///< the log ends with the first scan that reaches this many
    ProjectionOptions ranges;       ///< the range filter the samples are counted with
    std::uint64_t seed = 0;         ///< chooses each copy's turn and shift
    double max_turn = 0.1;          ///< radians, each copy turned by up to this either way
    double max_shift = 0.5;         ///< metres, each copy shifted by up to this along each axis
};

/// Uniform in [−1, 1) from 53 bits of the engine, whose output the standard fixes (unlike that
/// of std::uniform_real_distribution), so the same seed gives the same log everywhere.
inline double signed_unit(std::mt19937_64& engine) {
    return static_cast<double>(engine() >> 11) * 0x1p-52 - 1.0;
}

/// Copies of `base` (which must yield samples under options.ranges) on a square grid, row by
/// row, until options.samples samples: copy c is base turned by α_c about the centre of its
/// samples' box and shifted by s_c on top of its grid place, α_c and s_c drawn from the seed.
inline ScanLog tiled_log(const ScanLog& base, const TilingOptions& options) {
    const SampleSet base_samples = project(base, options.ranges);
    if (base_samples.empty()) throw std::invalid_argument("tiled log: the base log has no samples");
    const BoundingBox box = bounding_box(base_samples.points);
    const Eigen::Vector2d centre = 0.5 * (box.lo + box.hi);
    // Turned, the box fits in its circumscribed square; the shifts and one maximum range apart.
    const double pitch = box.extent().norm() + 2.0 * options.max_shift + options.ranges.max_range;
    const std::size_t per_copy = base_samples.size();
    const std::size_t copies = (options.samples + per_copy - 1) / per_copy;
    const auto columns =
        static_cast<std::size_t>(std::ceil(std::sqrt(static_cast<double>(copies))));

    ScanLog out;
    out.source = base.source + " tiled";
    out.format = base.format;
    std::mt19937_64 engine(options.seed);
    std::size_t samples = 0;
    for (std::size_t c = 0; samples < options.samples; ++c) {
        const double turn = options.max_turn * signed_unit(engine);
        const Eigen::Vector2d shift(options.max_shift * signed_unit(engine),
                                    options.max_shift * signed_unit(engine));
        const Eigen::Vector2d place = pitch * Eigen::Vector2d(static_cast<double>(c % columns),
                                                              static_cast<double>(c / columns));
        const double cos_turn = std::cos(turn), sin_turn = std::sin(turn);
        for (const Scan& scan : base.scans) {
            if (samples >= options.samples) break;
            Scan moved = scan;
            const Eigen::Vector2d r(scan.robot_pose.x - centre.x(), scan.robot_pose.y - centre.y());
            const Eigen::Vector2d at(cos_turn * r.x() - sin_turn * r.y(),
                                     sin_turn * r.x() + cos_turn * r.y());
            const Eigen::Vector2d xy = centre + at + place + shift;
            moved.robot_pose = {xy.x(), xy.y(), scan.robot_pose.theta + turn};
            samples += static_cast<std::size_t>(
                std::count_if(scan.ranges.begin(), scan.ranges.end(),
                              [&](double d) { return is_sample_range(d, options.ranges); }));
            out.scans.push_back(std::move(moved));
        }
    }
    return out;
}

}  // namespace samplemap::bench
