// Reader for CARMEN text logs (.log / .clf, gzipped or not).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "samplemap/types.h"

namespace samplemap {

struct CarmenOptions {
    /// Fraction below the repeated maximal reading that still counts as that "no return"
    /// sentinel (a log may write it as 81.87, 81.89 and 81.91 m). Used only when the log has
    /// no PARAM robot_front_laser_max.
    double sentinel_tolerance = 1e-3;
};

/// The bearings (radians, counter-clockwise) of n beams spread over `field_of_view` as CARMEN
/// lays out FLASER/RLASER scans (whose field of view is 180°): from −field_of_view/2, in steps
/// of field_of_view/n for even counts (180, 360) and field_of_view/(n−1) for odd ones (181,
/// 361), which cover both ends.
std::vector<double> carmen_laser_angles(std::size_t n, double field_of_view);

/// Reads FLASER, RLASER and ROBOTLASER1 scans, in the order of the lines (timestamps in
/// Radish logs can be zero or wrap, so they are not used). PARAM lines set the no-return
/// threshold; every other line is ignored. Throws InputError("file:line: what") on malformed
/// laser lines, and when the file holds no laser scan at all.
ScanLog read_carmen(const std::string& path, const CarmenOptions& options = {});

/// The same, from text already in memory; `source` names it in error messages.
ScanLog parse_carmen(std::string_view text, const std::string& source,
                     const CarmenOptions& options = {});

}  // namespace samplemap
