// The relation-based metric of R. Kümmerle et al., "On measuring the accuracy of SLAM
// algorithms" (Autonomous Robots 27(4), 2009): a trajectory is scored by how well it reproduces
// measured relative poses between pairs of its scans, not by absolute poses, so a map shifted
// or turned as a whole scores the same and every relation counts where it was taken.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "samplemap/types.h"

namespace samplemap {

/// The pose of the scan at `time2` in the frame of the scan at `time1`.
struct Relation {
    double time1 = 0.0;
    double time2 = 0.0;
    Pose2 motion;
};

/// A relations file as the Freiburg SLAM evaluation publishes it (aces.relations): one relation
/// a line, "t1 t2 x y z roll pitch yaw", blank lines and '#' comments skipped. The relations
/// must be planar (z, roll and pitch 0), times finite, x and y within kMaxCoordinate, yaw
/// within 10⁴ rad. Throws InputError "source:line: what" for anything else, and for a file
/// without a single relation.
std::vector<Relation> parse_relations(std::string_view text, const std::string& source);

/// A relations file of `relations`, in that format, numbers written to read back exactly.
std::string relations_text(const std::vector<Relation>& relations);

struct TimedPose {
    double time = 0.0;
    Pose2 pose;
};

/// A TUM trajectory ("timestamp x y z qx qy qz qw" a line, '#' comments), as --save-poses
/// writes it: planar poses only (z, qx, qy 0 within 1e-9 of the quaternion's norm), the
/// quaternion of unit length within 1e-6, timestamps finite (in file order: raw logs' clocks
/// can step back), x and y within kMaxCoordinate. Throws InputError "source:line: what" otherwise,
/// and for a file without a pose.
std::vector<TimedPose> parse_tum_trajectory(std::string_view text, const std::string& source);

/// Mean and standard deviation (over the n values, divided by n) of one error.
struct ErrorStatistics {
    double mean = 0.0;
    double deviation = 0.0;
    double max = 0.0;
};

struct RelationScore {
    std::size_t relations = 0;  ///< in the file
    std::size_t scored = 0;     ///< both of whose times a pose matched
    /// Per relation, e = δ*⁻¹ ⊕ δ with δ = p(t1)⁻¹ ⊕ p(t2) the trajectory's relation and δ* the
    /// measured one: |e.xy| (m) and |e.θ| (rad, wrapped), and their squares (m², rad²).
    ErrorStatistics translation, translation_squared, rotation, rotation_squared;
};

/// The statistics of the errors e = measured[r]⁻¹ ⊕ estimated[r], every relation scored.
RelationScore score_motions(const std::vector<Pose2>& estimated,
                            const std::vector<Pose2>& measured);

/// Scores `trajectory` on `relations`: each relation's times are matched to the pose nearest in
/// time, within `tolerance` seconds (the Freiburg metricEvaluator's 0.1 s); relations with a
/// time no pose matches are left out of the statistics (counted in `relations` only).
RelationScore score_relations(const std::vector<TimedPose>& trajectory,
                              const std::vector<Relation>& relations, double tolerance = 0.1);

/// For each scan of `subset`, the index of the scan of `log` with the identical ranges: the
/// first such scan after the one the previous subset scan matched, so that the order is kept
/// when a standing robot repeats a scan. Throws InputError naming `subset_source` and the
/// scan when one has no such scan.
std::vector<std::size_t> match_scans_by_ranges(const ScanLog& subset, const ScanLog& log,
                                               const std::string& subset_source);

}  // namespace samplemap
