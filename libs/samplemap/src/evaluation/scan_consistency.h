// How consistent a log's scans are with each other: the check that tells a user when the poses
// are not aligned (raw odometry, a drifting alignment), before the map shows it.
#pragma once

#include <cstddef>
#include <limits>

#include "samplemap/geometry/memory_budget.h"
#include "samplemap/types.h"

namespace samplemap {

struct ConsistencyOptions {
    /// Cells of this side (m) bucket the end-points; an end-point agrees with another visit
    /// when that visit's end-points fall in its cell or the 8 around it.
    double agreement_cell = 0.05;
    /// A place counts as revisited when another visit's end-points fall within this many
    /// metres (a square of half-side `revisit_reach` around the end-point, in whole cells).
    double revisit_reach = 0.5;
    /// Two scans are different visits when the robot travelled at least this far (m) between
    /// them, along its path: nearby scans of one pass agree whatever the drift.
    double visit_travel = 10.0;
    /// Only scans this far apart (m, or rad of turn) along the path take part, as a mapper's
    /// keyframes: a log of every scan fills its cells with many more end-points than one of a
    /// mapper's kept scans, and would agree by chance.
    double scan_spacing = 1.0;
    /// At most this many end-points are probed, every k-th in sample order: the figure is a
    /// share, so a fixed number of probes keeps the check cheap on any log.
    std::size_t max_probes = 50000;
    MemoryBudget memory;
};

/// Below this share() a log looks unaligned: aligned logs' revisits overlay (docs/results.md,
/// "Scan consistency", has every log's figure), raw odometry's drift apart.
constexpr double kUnalignedShare = 0.7;

struct ScanConsistency {
    std::size_t probes = 0;     ///< end-points probed
    std::size_t revisited = 0;  ///< of those, in places another visit saw
    std::size_t agreeing = 0;   ///< of those, with another visit's end-points in their cells
    /// agreeing / revisited: near 1 when revisits overlay, low when the poses drift. NaN when
    /// no place was revisited (a log of one pass cannot be checked this way).
    double share() const {
        return revisited == 0 ? std::numeric_limits<double>::quiet_NaN()
                              : static_cast<double>(agreeing) / static_cast<double>(revisited);
    }
    bool looks_unaligned() const { return revisited > 0 && share() < kUnalignedShare; }
};

/// The share of end-points in revisited places that another visit's end-points explain: for
/// each probed sample, whether a sample of a scan at least `visit_travel` metres of travel away
/// lies in its 3 × 3 cells of `agreement_cell` (agreeing), among those for which one lies
/// within `revisit_reach` (revisited). `samples` is the projection (Eq. 2.1) of `log`. Costs
/// one pass over the samples and a constant per probe. MemoryBudgetError when the cells over
/// the samples' extent exceed the budget.
ScanConsistency scan_consistency(const ScanLog& log, const SampleSet& samples,
                                 const ConsistencyOptions& options = {});

}  // namespace samplemap
