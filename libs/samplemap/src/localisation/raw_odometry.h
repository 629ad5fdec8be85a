// A corrected log's scans with the odometry the robot recorded at them: the input of localisation
// on real odometry (bench/localisation_experiment), where the corrected poses are the ground truth
// and the raw log, as recorded, supplies the motion the filter sees.
#pragma once

#include <string>
#include <vector>

#include "samplemap/types.h"

namespace samplemap {

/// For each scan of `corrected`, the pose the raw log's odometry gives it: the raw scan with the
/// identical ranges (match_scans_by_ranges, so in log order), its sensor's pose by odometry
/// composed with the inverse of the corrected scan's sensor offset, so that the pose is in the
/// frame of the corrected scan's robot_pose (for FLASER lines, the laser's own pose) and a step
/// between two of them is comparable with the step between the corrected poses.
/// Throws InputError naming `corrected_source` and the scan when a corrected scan is not in the
/// raw log, and naming raw.source when the raw log's poses are not odometry (an aligned log).
std::vector<Pose2> raw_odometry_at(const ScanLog& corrected, const std::string& corrected_source,
                                   const ScanLog& raw);

/// The step from each pose to the next in the frame of the earlier one, ⊖poses[k−1] ⊕ poses[k],
/// its heading wrapped to (−π, π]; steps[0] is zero (the first pose has no predecessor), so that
/// composing steps[0 … k] onto poses[0] gives poses[k].
std::vector<Pose2> relative_steps(const std::vector<Pose2>& poses);

}  // namespace samplemap
