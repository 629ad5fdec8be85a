#include "log_quality.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "elapsed.h"
#include "samplemap/learning/stage_options.h"

namespace rawlog_reducer {
namespace {

const char* pose_source(const LoadedInput& input) {
    if (input.loops) return "aligned by scan matching and loop closing";
    if (input.icp_rejected) return "aligned by ICP";
    return input.log.poses_are_odometry ? "raw odometry (accepted)" : "as given (aligned)";
}

/// The warning is for poses no mapper corrected: odometry taken as given, ICP's chain
/// without loop closing, or loop closing of this program's own that may have failed. A log that
/// states aligned poses is only described: on the first few hundred scans of a corrected log,
/// before the robot has come back often, the share can fall below the threshold too
/// (docs/results.md, "Raw logs").
bool warrants_warning(const LoadedInput& input, const LogQuality& quality) {
    const bool uncorrected = input.log.poses_are_odometry || input.icp_rejected.has_value();
    return uncorrected && quality.consistency.looks_unaligned();
}

}  // namespace

LogQuality log_quality(const LoadedInput& input, const samplemap::LearningOptions& options) {
    LogQuality quality;
    quality.scans_with_odometry = static_cast<std::size_t>(
        std::count_if(input.log.scans.begin(), input.log.scans.end(),
                      [](const samplemap::Scan& scan) { return scan.odometry.has_value(); }));
    samplemap::ConsistencyOptions consistency_options;
    consistency_options.memory = samplemap::memory_budget(options);
    const auto start = Clock::now();
    quality.consistency =
        samplemap::scan_consistency(input.log, input.samples, consistency_options);
    quality.consistency_seconds = seconds_since(start);
    return quality;
}

void add_log_quality_json(Json& json, const LoadedInput& input, const LogQuality& quality,
                          bool seconds) {
    json["poses"] = pose_source(input);
    json["pose_evidence"] = input.log.pose_evidence;
    json["scans_with_odometry"] = quality.scans_with_odometry;
    const samplemap::ScanConsistency& c = quality.consistency;
    json["consistency"] = {{"probes", c.probes},
                           {"revisited", c.revisited},
                           {"agreeing", c.agreeing},
                           {"share", c.share()},
                           {"looks_unaligned", warrants_warning(input, quality)}};
    if (seconds) json["consistency"]["seconds"] = quality.consistency_seconds;
}

void print_log_quality(const LoadedInput& input, const LogQuality& quality) {
    const std::string& evidence = input.log.pose_evidence;
    std::printf("  poses            %s%s%s\n", pose_source(input), evidence.empty() ? "" : "; ",
                evidence.c_str());
    std::printf("  odometry         %zu of %zu scans\n", quality.scans_with_odometry,
                input.log.scans.size());
    const samplemap::ScanConsistency& c = quality.consistency;
    if (c.revisited == 0)
        std::printf("  consistency      no place revisited, not checked\n");
    else
        std::printf(
            "  consistency      %.1f %% of %zu end-points in revisited places agree "
            "with another visit\n",
            100.0 * c.share(), c.revisited);
}

void warn_if_unaligned(const LoadedInput& input, const LogQuality& quality) {
    if (!warrants_warning(input, quality)) return;
    const char* advice = input.loops ? "loop closing has not made the scans agree"
                         : input.icp_rejected
                             ? "ICP alignment has no loop closing and has drifted: try --align slam"
                             : "looks like raw odometry: try --align slam";
    std::fprintf(stderr,
                 "rawlog-reducer: warning: %s: only %.1f %% of the end-points in revisited places "
                 "agree with another visit; %s\n",
                 input.log.source.c_str(), 100.0 * quality.consistency.share(), advice);
}

}  // namespace rawlog_reducer
