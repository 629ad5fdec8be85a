// Occupancy grid sampling (Alg. 3.2): hand-computed counts, the traversal against dense
// sampling of the segment, and the thesis's Fig. 3.3 situation — a person walking past the
// robot — on scans simulated by MRPT's own laser simulator.
#include <gtest/gtest.h>

#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt/obs/CObservation2DRangeScan.h>

#include <numeric>
#include <random>
#include <set>

#include "geometry/ray_casting.h"
#include "reducers/grid_sampling.h"
#include "reducers/occupancy_grid_sampling.h"
#include "samplemap/mrpt/scan_conversion.h"

namespace {

using samplemap::GridFrame;

constexpr double kPi = 3.14159265358979323846;

GridFrame frame(double resolution) {
    GridFrame f;
    f.resolution = resolution;
    return f;
}

TEST(RayCasting, VisitsTheCellsADenseSamplingOfTheSegmentVisits) {
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> u(-3.0, 3.0);
    const GridFrame f = frame(0.37);
    for (int trial = 0; trial < 300; ++trial) {
        const Eigen::Vector2d a(u(rng), u(rng)), b(u(rng), u(rng));
        std::vector<Eigen::Vector2i> walked;
        samplemap::for_each_cell_on_segment(f, a, b, [&](const Eigen::Vector2i& c) {
            if (!walked.empty()) {
                ASSERT_EQ((c - walked.back()).cwiseAbs().sum(), 1);  // 4-connected steps
            }
            walked.push_back(c);
        });
        ASSERT_EQ(walked.front(), f.cell_of(a));
        ASSERT_EQ(walked.back(), f.cell_of(b));
        std::set<std::pair<int, int>> dense;
        for (int s = 0; s <= 20000; ++s) {
            const Eigen::Vector2i c = f.cell_of(a + (b - a) * (s / 20000.0));
            dense.insert({c.x(), c.y()});
        }
        std::set<std::pair<int, int>> traversed;
        for (const auto& c : walked)
            traversed.insert({c.x(), c.y()});
        // A random segment practically never passes exactly through a cell corner, so the
        // traversal finds exactly the cells the dense sampling finds.
        EXPECT_EQ(traversed, dense) << "trial " << trial;
    }
}

TEST(OccupancyCounts, MatchAHandComputedGrid) {
    // 1 m cells; sensor at (0.5, 0.5). Beams: 2.2 m along +x (hit (2,0)); 1.2 m along +y
    // (hit (0,1)); no return along +x (misses up to 3 m: cells 0..3); 2 m at 45°, through the
    // corner (1,1), x first (hit (1,1)); 0 m (nothing).
    samplemap::ScanLog log;
    samplemap::Scan scan;
    scan.robot_pose = {0.5, 0.5, 0.0};
    scan.angles = {0.0, kPi / 2, 0.0, kPi / 4, 1.0};
    scan.ranges = {2.2, 1.2, samplemap::Scan::kNoReturn, 2.0, 0.0};
    log.scans.push_back(scan);
    samplemap::ProjectionOptions ranges;
    ranges.max_range = 3.0;
    const std::vector<Eigen::Vector2i> cells = {{0, 0}, {1, 0}, {2, 0}, {3, 0},
                                                {0, 1}, {1, 1}, {2, 2}};
    const auto counts = samplemap::count_hits_and_misses(log, cells, frame(1.0), ranges);
    EXPECT_EQ(counts.hits, (std::vector<std::uint32_t>{0, 0, 1, 0, 1, 1, 0}));
    EXPECT_EQ(counts.misses, (std::vector<std::uint32_t>{4, 3, 1, 1, 0, 0, 0}));
}

TEST(OccupancyCounts, CellsFarApartAreTalliedWithoutAGridOverTheirExtent) {
    // The hand-computed scan of MatchAHandComputedGrid, plus a second one 90 km away at 5 mm
    // cells: the cells' box spans 1.8e7 x 1 cells, far past the bitmap's budget, so the counts
    // come from the sorted cells alone and must be the same as for the near scan by itself.
    samplemap::ScanLog near_log;
    samplemap::Scan scan;
    scan.robot_pose = {0.5, 0.5, 0.0};
    scan.angles = {0.0, kPi / 2, 0.0, kPi / 4, 1.0};
    scan.ranges = {2.2, 1.2, samplemap::Scan::kNoReturn, 2.0, 0.0};
    near_log.scans.push_back(scan);
    samplemap::ScanLog both = near_log;
    samplemap::Scan far = scan;
    far.robot_pose.x += 90000.0;
    both.scans.push_back(far);
    samplemap::ProjectionOptions ranges;
    ranges.max_range = 3.0;
    std::vector<Eigen::Vector2i> cells;
    for (int x = 0; x < 600; x += 7)
        for (int y = 0; y < 600; y += 11)
            cells.emplace_back(x, y);
    const std::size_t near_cells = cells.size();
    cells.emplace_back(18000000 + 100, 100);  // where the far scan's first beam ends
    const auto alone = samplemap::count_hits_and_misses(
        near_log, {cells.begin(), cells.begin() + static_cast<long>(near_cells)}, frame(0.005),
        ranges);
    const auto together = samplemap::count_hits_and_misses(both, cells, frame(0.005), ranges);
    ASSERT_EQ(together.hits.size(), cells.size());
    EXPECT_EQ(std::vector<std::uint32_t>(together.hits.begin(), together.hits.begin() + near_cells),
              alone.hits);
    EXPECT_EQ(
        std::vector<std::uint32_t>(together.misses.begin(), together.misses.begin() + near_cells),
        alone.misses);
    EXPECT_GT(std::accumulate(alone.misses.begin(), alone.misses.end(), 0u), 0u);
}

TEST(OccupancyGridSampling, ThresholdSelectsCellsByEq3_2) {
    // Two scans from the same spot: the first sees an object at 1.5 m, the second sees 3.5 m
    // through it. Cell (1,0) then has 1 hit, 1 miss: p = 0.5.
    samplemap::ScanLog log;
    for (double r : {1.5, 3.5}) {
        samplemap::Scan s;
        s.robot_pose = {0.5, 0.5, 0.0};
        s.angles = {0.0};
        s.ranges = {r};
        log.scans.push_back(s);
    }
    samplemap::OccupancyGridSamplingOptions o;
    o.frame = frame(1.0);
    const auto samples = samplemap::project(log, o.ranges);
    o.threshold = 0.5;
    EXPECT_EQ(samplemap::occupancy_grid_sampling(log, samples, o), (samplemap::Model{0, 1}));
    o.threshold = 0.51;
    EXPECT_EQ(samplemap::occupancy_grid_sampling(log, samples, o), (samplemap::Model{1}));
}

// A 12 m x 8 m room; the robot drives along its middle while a person (a 0.3 m square)
// walks across in front of it during a few scans only.
class WalkingPerson : public ::testing::Test {
  protected:
    static constexpr int kScans = 40;
    static constexpr int kPersonFrom = 18, kPersonTo = 22;

    static Eigen::Vector2d person_at(int scan) { return {6.0, 1.0 + 0.5 * (scan - kPersonFrom)}; }

    void SetUp() override {
        for (int i = 0; i < kScans; ++i) {
            // MRPT's cells hold the probability of being free: all free, then obstacles at 0.
            mrpt::maps::COccupancyGridMap2D grid;
            grid.setSize(-1.0f, 13.0f, -1.0f, 9.0f, 0.02f, 1.0f);
            draw_box(grid, {0.0, 0.0}, {12.0, 8.0}, 0.05);  // the walls
            const bool person = i >= kPersonFrom && i <= kPersonTo;
            if (person) {
                const Eigen::Vector2d c = person_at(i);
                fill(grid, c.array() - 0.15, c.array() + 0.15);
            }
            mrpt::obs::CObservation2DRangeScan obs;
            obs.aperture = static_cast<float>(2 * kPi);
            obs.maxRange = 20.0f;
            const mrpt::poses::CPose2D pose(1.0 + 10.0 * i / (kScans - 1), 4.0, 0.0);
            grid.laserScanSimulator(obs, pose, 0.5f, 720);
            log_.scans.push_back(samplemap::mrpt_adapter::to_scan(obs, {pose.x(), pose.y(), 0.0}));
            person_scan_.push_back(person);
        }
    }

    static void fill(mrpt::maps::COccupancyGridMap2D& grid, const Eigen::Vector2d& lo,
                     const Eigen::Vector2d& hi) {
        for (double y = lo.y(); y <= hi.y(); y += 0.01)
            for (double x = lo.x(); x <= hi.x(); x += 0.01)
                grid.setPos(static_cast<float>(x), static_cast<float>(y), 0.0f);
    }
    static void draw_box(mrpt::maps::COccupancyGridMap2D& grid, const Eigen::Vector2d& lo,
                         const Eigen::Vector2d& hi, double t) {
        fill(grid, lo, {hi.x(), lo.y() + t});
        fill(grid, {lo.x(), hi.y() - t}, hi);
        fill(grid, lo, {lo.x() + t, hi.y()});
        fill(grid, {hi.x() - t, lo.y()}, hi);
    }

    bool on_person(const samplemap::SampleSet& samples, samplemap::SampleIndex i) const {
        const int scan = static_cast<int>(samples.origins[i].scan);
        if (!person_scan_[scan]) return false;
        return (samples.points[i] - person_at(scan)).cwiseAbs().maxCoeff() < 0.25;
    }

    samplemap::ScanLog log_;
    std::vector<bool> person_scan_;
};

TEST_F(WalkingPerson, OccupancySamplingDropsThePersonAndKeepsTheWalls) {
    samplemap::OccupancyGridSamplingOptions o;
    o.frame = frame(0.05);
    o.threshold = 0.5;
    o.ranges.max_range = 20.0;
    const auto samples = samplemap::project(log_, o.ranges);
    std::size_t person_samples = 0;
    for (samplemap::SampleIndex i = 0; i < samples.size(); ++i)
        person_samples += on_person(samples, i);
    ASSERT_GT(person_samples, 20u) << "the simulated person must be seen";

    const auto all_cells = samplemap::grid_sampling(samples.points, o.frame);
    const auto kept = samplemap::occupancy_grid_sampling(log_, samples, o);
    // Grid sampling keeps the person (Fig. 3.3a); occupancy grid sampling removes it (3.3b)…
    std::size_t person_cells = 0;
    for (auto i : all_cells)
        person_cells += on_person(samples, i);
    EXPECT_GT(person_cells, 0u);
    for (auto i : kept)
        EXPECT_FALSE(on_person(samples, i)) << "kept a sample of the person";
    // …and keeps the walls: every wall sample has a kept sample within one cell. (Grazing
    // beams cross wall cells and lower their occupancy — the "thick beam" of Fig. 3.2 — so
    // not every wall cell survives, but no stretch of wall is lost.)
    for (samplemap::SampleIndex i = 0; i < samples.size(); ++i) {
        if (on_person(samples, i)) continue;
        double nearest = std::numeric_limits<double>::infinity();
        for (auto k : kept)
            nearest = std::min(nearest, (samples.points[i] - samples.points[k]).norm());
        ASSERT_LE(nearest, o.frame.resolution) << "wall sample " << i << " lost";
    }
}

}  // namespace
