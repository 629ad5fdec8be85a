// The grid cells a laser beam traverses (the ray-casting step of Alg. 3.2, Fig. 3.2).
#pragma once

#include <cmath>
#include <cstdlib>
#include <limits>

#include "geometry/cell_groups.h"
#include "samplemap/geometry/projection.h"
#include "samplemap/types.h"

namespace samplemap {

/// Calls f(cell) for every cell the segment a→b passes through, in order from a's cell to b's
/// cell, both included (Amanatides & Woo's traversal). The walk takes exactly |Δi| + |Δj|
/// steps, so it always ends in frame.cell_of(b), whatever the rounding; where the segment
/// crosses a cell corner exactly, it steps in x first.
template <class F>
void for_each_cell_on_segment(const GridFrame& frame, const Eigen::Vector2d& a,
                              const Eigen::Vector2d& b, F&& f) {
    Eigen::Vector2i cell = frame.cell_of(a);
    const Eigen::Vector2i last = frame.cell_of(b);
    const Eigen::Vector2d d = b - a;
    const int step_x = last.x() >= cell.x() ? 1 : -1, step_y = last.y() >= cell.y() ? 1 : -1;
    int left_x = std::abs(last.x() - cell.x()), left_y = std::abs(last.y() - cell.y());
    constexpr double kInf = std::numeric_limits<double>::infinity();
    // Parameter t ∈ [0, 1] along the segment at which the next x (y) cell border is crossed.
    const auto first_crossing = [&](double start, double delta, int c, int step, double origin) {
        if (delta == 0) return kInf;
        const double border = origin + (c + (step > 0 ? 1 : 0)) * frame.resolution;
        return (border - start) / delta;
    };
    double t_x = first_crossing(a.x(), d.x(), cell.x(), step_x, frame.origin.x());
    double t_y = first_crossing(a.y(), d.y(), cell.y(), step_y, frame.origin.y());
    const double dt_x = d.x() != 0 ? frame.resolution / std::abs(d.x()) : kInf;
    const double dt_y = d.y() != 0 ? frame.resolution / std::abs(d.y()) : kInf;
    f(cell);
    while (left_x + left_y > 0) {
        if (left_y == 0 || (left_x > 0 && t_x <= t_y)) {
            cell.x() += step_x;
            t_x += dt_x;
            --left_x;
        } else {
            cell.y() += step_y;
            t_y += dt_y;
            --left_y;
        }
        f(cell);
    }
}

/// The counting model's casting of a log (Alg. 3.2, Eq. 3.2): every beam from its sensor's
/// position, miss(cell) for each cell it traverses and hit(cell) for the cell of its end-point.
/// A beam longer than ranges.max_range, or with no return, misses along its first max_range
/// metres and hits nothing; beams of at most min_range add nothing. Occupancy grid sampling
/// and the free-space model both count through it.
template <class Miss, class Hit>
void cast_beams(const ScanLog& log, const GridFrame& frame, const ProjectionOptions& ranges,
                Miss&& miss, Hit&& hit) {
    for (const Scan& scan : log.scans) {
        const Pose2 sensor = scan.sensor_in_world();
        const Eigen::Vector2d origin(sensor.x, sensor.y);
        for (std::size_t b = 0; b < scan.ranges.size(); ++b) {
            const double d = scan.ranges[b];
            if (is_sample_range(d, ranges)) {
                const Eigen::Vector2d end = beam_end(sensor, scan.angles[b], d);
                const Eigen::Vector2i end_cell = frame.cell_of(end);
                for_each_cell_on_segment(frame, origin, end, [&](const Eigen::Vector2i& c) {
                    if (c != end_cell) miss(c);
                });
                hit(end_cell);
            } else if (is_no_return(d) || d > ranges.max_range) {
                const Eigen::Vector2d end = beam_end(sensor, scan.angles[b], ranges.max_range);
                for_each_cell_on_segment(frame, origin, end, miss);
            }
        }
    }
}

}  // namespace samplemap
