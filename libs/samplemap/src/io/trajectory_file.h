// Trajectories in the TUM RGB-D benchmark's text format, which the usual trajectory scoring
// tools read: one line per pose, "timestamp x y z qx qy qz qw".
#pragma once

#include <string>

#include "samplemap/types.h"

namespace samplemap {

/// The TUM trajectory of `log`'s scans, in log order: each scan's robot_pose at z = 0, its
/// heading θ as the rotation about z, q = (0, 0, sin θ/2, cos θ/2). The timestamp is the scan's
/// time when every scan states one, else its position in the log (0, 1, …), so that the lines
/// stay in order and one per scan. Numbers are written to read back exactly.
std::string tum_trajectory(const ScanLog& log);

}  // namespace samplemap
