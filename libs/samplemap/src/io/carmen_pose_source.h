// Whether a CARMEN log's poses are aligned or the robot's raw odometry: the format says
// neither, so the log's other messages decide (docs/design.md, "What enters").
#pragma once

#include <cstddef>

#include "samplemap/types.h"

namespace samplemap {

/// What a CARMEN log holds besides its laser lines.
struct CarmenMessages {
    std::size_t odom_lines = 0;  ///< ODOM: odometry between scans, as CARMEN's logger records
    std::size_t neff_lines = 0;  ///< NEFF: a particle filter's effective sample size per scan
};

/// Repeated poses that mark a log recorded standing still (rule 4 below): more than a
/// hand-made log of a few scans at one pose holds.
constexpr std::size_t kStandingRepeats = 10;

/// Sets log.poses_are_odometry and log.pose_evidence, and keeps each scan's odometry (read from
/// its line into Scan::odometry) only where it is odometry rather than a copy of the pose:
/// 1. odometry fields that differ from the poses by more than one fixed laser offset hold the
///    odometry beside corrected poses (CARMEN's convention for a corrected log): aligned;
/// 2. NEFF lines are a mapper's (GMapping's) output, its poses corrected, the odometry fields
///    overwritten with them (the Radish corrected logs): aligned, no odometry;
/// 3. ODOM lines, with neither of the above, are a log as recorded: the poses are the robot's
///    raw odometry;
/// 4. so are poses repeated exactly from one scan to the next (at least kStandingRepeats times
///    and 1 % of the scans), as odometry stands still while the robot does and a log as
///    recorded keeps every scan: mappers keep a scan only after motion, scan matching jitters;
/// 5. anything else (a hand-made or converted log) is aligned as given, as it always was.
void classify_carmen_poses(ScanLog& log, const CarmenMessages& messages);

}  // namespace samplemap
