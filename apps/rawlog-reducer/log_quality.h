// What info and reduce tell about a log's poses: where they come from, how many scans carry
// odometry, and how consistent the scans are with each other (evaluation/scan_consistency.h),
// with a warning when they look unaligned.
#pragma once

#include <cstddef>

#include "app_options.h"
#include "evaluation/scan_consistency.h"

namespace rawlog_reducer {

struct LogQuality {
    std::size_t scans_with_odometry = 0;
    samplemap::ScanConsistency consistency;
    double consistency_seconds = 0.0;
};

/// The figures of the loaded input; the check's cells are within the options' memory budget.
LogQuality log_quality(const LoadedInput& input, const samplemap::LearningOptions& options);

/// The figures as JSON fields of `json`: "poses", "pose_evidence", "scans_with_odometry",
/// "consistency"; with `seconds`, the check's time too (outputs that must be the same on every
/// run leave it out).
void add_log_quality_json(Json& json, const LoadedInput& input, const LogQuality& quality,
                          bool seconds);

/// The figures as indented text lines on stdout.
void print_log_quality(const LoadedInput& input, const LogQuality& quality);

/// One warning on stderr when the scans look unaligned, with what to try.
void warn_if_unaligned(const LoadedInput& input, const LogQuality& quality);

}  // namespace rawlog_reducer
