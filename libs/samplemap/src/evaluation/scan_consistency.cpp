#include "evaluation/scan_consistency.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "geometry/bounding_box.h"
#include "geometry/cell_bucketing.h"

namespace samplemap {
namespace {

// The distance travelled along the robot's path to each scan, metres.
std::vector<double> travel_along_path(const ScanLog& log) {
    std::vector<double> travel(log.scans.size(), 0.0);
    for (std::size_t k = 1; k < log.scans.size(); ++k) {
        const Pose2& a = log.scans[k - 1].robot_pose;
        const Pose2& b = log.scans[k].robot_pose;
        travel[k] = travel[k - 1] + std::hypot(b.x - a.x, b.y - a.y);
    }
    return travel;
}

// Which scans take part: one each time the robot has moved `spacing` metres or turned
// `spacing` radians since the last taken, as a mapper keeps its scans, so that a log of every
// scan and one of a mapper's keyframes are compared at one density.
std::vector<bool> spaced_scans(const ScanLog& log, double spacing) {
    std::vector<bool> taken(log.scans.size(), false);
    const Pose2* last = nullptr;
    for (std::size_t k = 0; k < log.scans.size(); ++k) {
        const Pose2& p = log.scans[k].robot_pose;
        if (last && std::hypot(p.x - last->x, p.y - last->y) < spacing &&
            std::abs(std::remainder(p.theta - last->theta, 2 * 3.14159265358979323846)) < spacing)
            continue;
        taken[k] = true;
        last = &p;
    }
    return taken;
}

}  // namespace

ScanConsistency scan_consistency(const ScanLog& log, const SampleSet& samples,
                                 const ConsistencyOptions& options) {
    ScanConsistency result;
    if (samples.empty()) return result;
    const std::vector<double> travel = travel_along_path(log);
    const std::vector<bool> taken = spaced_scans(log, options.scan_spacing);
    const BoundingBox box = bounding_box(samples.points);
    const double s = options.agreement_cell;
    const double nx = CellGrid::cells_along(box.extent().x(), s);
    const double ny = CellGrid::cells_along(box.extent().y(), s);
    // Per cell the least and the most travel of the scans whose end-points fall in it: a
    // cell holds another visit's end-point for a probe at travel t exactly when one of them
    // lies `visit_travel` or more from t.
    options.memory.require(nx * ny * 2 * sizeof(float), "the consistency check's cells");
    const CellGrid grid(box.lo, s, static_cast<int>(nx), static_cast<int>(ny));
    std::vector<float> least(grid.cell_count(), std::numeric_limits<float>::infinity());
    std::vector<float> most(grid.cell_count(), -std::numeric_limits<float>::infinity());
    for (std::size_t i = 0; i < samples.size(); ++i) {
        if (!taken[samples.origins[i].scan]) continue;
        const std::size_t key = grid.key_of(samples.points[i]);
        const auto t = static_cast<float>(travel[samples.origins[i].scan]);
        least[key] = std::min(least[key], t);
        most[key] = std::max(most[key], t);
    }
    const auto other_visit_within = [&](const Eigen::Vector2d& p, double reach, double t) {
        const CellBox cells = grid.cells_within(p, reach);
        const auto early = static_cast<float>(t - options.visit_travel);
        const auto late = static_cast<float>(t + options.visit_travel);
        for (int y = cells.y0; y <= cells.y1; ++y)
            for (int x = cells.x0; x <= cells.x1; ++x) {
                const std::size_t key = grid.key(x, y);
                if (least[key] <= early || most[key] >= late) return true;
            }
        return false;
    };
    // Probes are spread over the samples of the scans taking part.
    std::vector<std::size_t> eligible;
    for (std::size_t i = 0; i < samples.size(); ++i)
        if (taken[samples.origins[i].scan]) eligible.push_back(i);
    const std::size_t stride =
        std::max<std::size_t>(1, (eligible.size() + options.max_probes - 1) / options.max_probes);
    for (std::size_t e = 0; e < eligible.size(); e += stride) {
        const std::size_t i = eligible[e];
        const Eigen::Vector2d& p = samples.points[i];
        const double t = travel[samples.origins[i].scan];
        ++result.probes;
        if (!other_visit_within(p, options.revisit_reach, t)) continue;
        ++result.revisited;
        // The probe's own cell and the 8 around it: reach of half a cell from its centre
        // would depend on where in its cell it lies, so the 3 x 3 block is taken by cell.
        const Eigen::Vector2i c = grid.cell_of(p);
        const Eigen::Vector2d centre =
            grid.origin() + (c.cast<double>().array() + 0.5).matrix() * s;
        if (other_visit_within(centre, s, t)) ++result.agreeing;
    }
    return result;
}

}  // namespace samplemap
