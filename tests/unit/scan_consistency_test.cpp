// The scan consistency check: its cell aggregates against a pass over every sample, and its
// figure separating every corrected log from the same building's raw odometry.
#include "evaluation/scan_consistency.h"

#include <gtest/gtest.h>

#include <cmath>

#include "geometry/bounding_box.h"
#include "geometry/cell_bucketing.h"
#include "raw_logs.h"
#include "samplemap/geometry/projection.h"
#include "samplemap/io/log_reader.h"
#include "test_data.h"

namespace {

// The figure by its definition: for each probe, every sample of a scan `visit_travel` or more
// away along the path is looked at.
samplemap::ScanConsistency slow_consistency(const samplemap::ScanLog& log,
                                            const samplemap::SampleSet& samples,
                                            const samplemap::ConsistencyOptions& options) {
    std::vector<double> travel(log.scans.size(), 0.0);
    for (std::size_t k = 1; k < log.scans.size(); ++k)
        travel[k] =
            travel[k - 1] + std::hypot(log.scans[k].robot_pose.x - log.scans[k - 1].robot_pose.x,
                                       log.scans[k].robot_pose.y - log.scans[k - 1].robot_pose.y);
    // The scans that take part: each after `scan_spacing` of motion or turn since the last.
    std::vector<bool> taken(log.scans.size(), false);
    std::size_t last = 0;
    for (std::size_t k = 0; k < log.scans.size(); ++k) {
        const samplemap::Pose2 &p = log.scans[k].robot_pose, &q = log.scans[last].robot_pose;
        taken[k] = k == 0 || std::hypot(p.x - q.x, p.y - q.y) >= options.scan_spacing ||
                   std::abs(std::remainder(p.theta - q.theta, 2 * M_PI)) >= options.scan_spacing;
        if (taken[k]) last = k;
    }
    const samplemap::BoundingBox box = samplemap::bounding_box(samples.points);
    const double s = options.agreement_cell;
    const samplemap::CellGrid grid(
        box.lo, s, static_cast<int>(samplemap::CellGrid::cells_along(box.extent().x(), s)),
        static_cast<int>(samplemap::CellGrid::cells_along(box.extent().y(), s)));
    const auto inside = [](const samplemap::CellBox& b, const Eigen::Vector2i& c) {
        return c.x() >= b.x0 && c.x() <= b.x1 && c.y() >= b.y0 && c.y() <= b.y1;
    };
    samplemap::ScanConsistency result;
    std::vector<std::size_t> eligible;
    for (std::size_t i = 0; i < samples.size(); ++i)
        if (taken[samples.origins[i].scan]) eligible.push_back(i);
    const std::size_t stride = (eligible.size() + options.max_probes - 1) / options.max_probes;
    for (std::size_t e = 0; e < eligible.size(); e += stride) {
        const std::size_t i = eligible[e];
        ++result.probes;
        const Eigen::Vector2i own = grid.cell_of(samples.points[i]);
        const samplemap::CellBox reach =
            grid.cells_within(samples.points[i], options.revisit_reach);
        const samplemap::CellBox block{own.x() - 1, own.x() + 1, own.y() - 1, own.y() + 1};
        bool revisited = false, agreeing = false;
        for (std::size_t j = 0; j < samples.size(); ++j) {
            if (!taken[samples.origins[j].scan]) continue;
            const double apart =
                std::abs(travel[samples.origins[j].scan] - travel[samples.origins[i].scan]);
            if (apart < options.visit_travel) continue;
            const Eigen::Vector2i c = grid.cell_of(samples.points[j]);
            revisited |= inside(reach, c);
            agreeing |= inside(block, c);
        }
        result.revisited += revisited;
        result.agreeing += revisited && agreeing;
    }
    return result;
}

TEST(ScanConsistency, CellAggregatesAgreeWithEverySample) {
    for (const std::string name : {"aces", "intel"}) {
        const std::string path = samplemap::test::carmen_log(name);
        SAMPLEMAP_REQUIRE_FILE(path);
        samplemap::ScanLog log = samplemap::read_log(path);
        // A drifting copy too, so that the figure is far from 1 as well.
        samplemap::ScanLog drifting = log;
        for (std::size_t k = 0; k < drifting.scans.size(); ++k)
            drifting.scans[k].robot_pose.theta += 2e-4 * static_cast<double>(k);
        for (const samplemap::ScanLog* l : {&log, &drifting}) {
            const samplemap::SampleSet samples = samplemap::project(*l);
            samplemap::ConsistencyOptions options;
            options.max_probes = 400;
            const samplemap::ScanConsistency fast =
                samplemap::scan_consistency(*l, samples, options);
            const samplemap::ScanConsistency slow = slow_consistency(*l, samples, options);
            EXPECT_EQ(fast.probes, slow.probes) << name;
            EXPECT_EQ(fast.revisited, slow.revisited) << name;
            EXPECT_EQ(fast.agreeing, slow.agreeing) << name;
            EXPECT_GT(slow.revisited, 0u) << name;
        }
    }
}

// Every corrected log is consistent, and its raw odometry is not, by a margin.
TEST(ScanConsistency, SeparatesEveryCorrectedLogFromItsRawOdometry) {
    constexpr double kMargin = 0.1;
    for (const samplemap::test::RawLogPair& pair : samplemap::test::raw_log_pairs()) {
        const std::string corrected_path = samplemap::test::carmen_log(pair.corrected);
        const std::string raw_path = samplemap::test::raw_log(pair.raw);
        SAMPLEMAP_REQUIRE_FILE(corrected_path);
        SAMPLEMAP_REQUIRE_FILE(raw_path);
        const samplemap::ScanLog corrected = samplemap::read_log(corrected_path);
        samplemap::LogReadOptions accept;
        accept.accept_odometry = true;
        const samplemap::ScanLog raw = samplemap::read_log(raw_path, accept);
        const samplemap::ScanConsistency good =
            samplemap::scan_consistency(corrected, samplemap::project(corrected));
        const samplemap::ScanConsistency bad =
            samplemap::scan_consistency(raw, samplemap::project(raw));
        EXPECT_FALSE(good.looks_unaligned()) << pair.corrected << ": " << good.share();
        EXPECT_TRUE(bad.looks_unaligned()) << pair.raw << ": " << bad.share();
        EXPECT_GE(good.share() - samplemap::kUnalignedShare, kMargin) << pair.corrected;
        EXPECT_GE(samplemap::kUnalignedShare - bad.share(), kMargin) << pair.raw;
    }
}

}  // namespace
