// The memory figures of Sec. 5.5: grid cell counts and their budget, where a grid's memory
// falls below a map's, and the bytes the localisation model holds.
#include "evaluation/memory.h"

#include <gtest/gtest.h>
#include <malloc.h>

#include <cmath>
#include <memory>
#include <stdexcept>
#include <vector>

#include "samplemap/localisation/scan_likelihood.h"
#include "test_data.h"

namespace {

using samplemap::BoundingBox;
using samplemap::Crossover;
using samplemap::grid_cells;
using samplemap::smaller_from;

TEST(GridCells, CoverTheBoxFromItsLowerCorner) {
    const BoundingBox box{{-1.0, 2.0}, {1.9, 3.0}};  // 2.9 m x 1 m
    const samplemap::GridCells cells = grid_cells(box, 0.5);
    EXPECT_EQ(cells.x, 6u);  // 2.9 / 0.5 = 5.8: five whole cells and a part
    EXPECT_EQ(cells.y, 3u);  // 1 / 0.5 = 2: and one for a point on the upper edge
    EXPECT_EQ(cells.count(), 18u);
    EXPECT_EQ(grid_cells(BoundingBox{}, 0.1).count(), 1u);
}

TEST(GridCells, RefusesBadResolutionsAndGridsOverTheBudget) {
    const BoundingBox box{{0, 0}, {100, 100}};
    EXPECT_THROW(grid_cells(box, 0.0), std::invalid_argument);
    EXPECT_THROW(grid_cells(box, -0.1), std::invalid_argument);
    EXPECT_THROW(grid_cells(box, std::nan("")), std::invalid_argument);
    EXPECT_NO_THROW(grid_cells(box, 0.01));                   // 10^8 cells
    EXPECT_THROW(grid_cells(box, 0.005), std::length_error);  // 4 * 10^8 > 2^28
    EXPECT_THROW(grid_cells(box, 1e-300), std::length_error);
}

TEST(SmallerFrom, InterpolatesOnTheLogLogLine) {
    // A dense grid: bytes = c / r^2, so the crossing with m is at r = sqrt(c / m) exactly.
    const std::vector<double> r = {0.01, 0.02, 0.05, 0.1};
    std::vector<double> bytes;
    for (const double x : r)
        bytes.push_back(1.0 / (x * x));
    const double map = 1.0 / (0.03 * 0.03);
    const Crossover c = smaller_from(r, bytes, map);
    ASSERT_EQ(c.kind, Crossover::Kind::Between);
    EXPECT_NEAR(c.resolution, 0.03, 1e-12);

    EXPECT_EQ(smaller_from(r, bytes, 1e9).kind, Crossover::Kind::Always);
    const Crossover never = smaller_from(r, bytes, 1.0);
    EXPECT_EQ(never.kind, Crossover::Kind::Never);
}

TEST(SmallerFrom, TakesTheFirstDropFromFineToCoarse) {
    // Not monotone (an MRPT grid that grew): the first resolution where it drops below counts.
    const Crossover c = smaller_from({0.01, 0.1, 1.0}, {100, 10, 1000}, 50);
    ASSERT_EQ(c.kind, Crossover::Kind::Between);
    EXPECT_NEAR(c.resolution, 0.01 * std::pow(10.0, std::log(0.5) / std::log(0.1)), 1e-12);
}

TEST(SmallerFrom, RefusesInconsistentLists) {
    EXPECT_THROW(smaller_from({}, {}, 1), std::invalid_argument);
    EXPECT_THROW(smaller_from({0.1, 0.2}, {1}, 1), std::invalid_argument);
    EXPECT_THROW(smaller_from({0.2, 0.1}, {2, 1}, 1), std::invalid_argument);
    EXPECT_THROW(smaller_from({0.1}, {0}, 1), std::invalid_argument);
    EXPECT_THROW(smaller_from({0.1}, {1}, 0), std::invalid_argument);
}

/// Bytes the allocator has handed out and not got back, in every arena and mapping; 0 when the
/// allocator does not say (sanitizers replace it, and scripts/test-sanitizers leaves out the
/// test that needs it).
std::size_t heap_in_use() {
    const struct mallinfo2 info = mallinfo2();
    return info.uordblks + info.hblkhd;
}

TEST(ScanLikelihoodMemory, CountsEveryByteTheModelAllocates) {
    std::mt19937 rng(3);
    const std::vector<Eigen::Vector2d> points = samplemap::test::uniform_points(rng, 2000, 0, 20);
    samplemap::ScanLikelihoodOptions options;
    options.sigma = 0.1;
    const samplemap::ScanLikelihood warm_up(points, options);  // starts the thread pool
    ASSERT_GT(heap_in_use(), 0u) << "this allocator does not report its heap in use";
    for (const double step : {0.5, 0.0}) {
        options.lattice_step = step;
        const std::size_t before = heap_in_use();
        const auto model = std::make_unique<samplemap::ScanLikelihood>(points, options);
        const double allocated = static_cast<double>(heap_in_use() - before);
        EXPECT_EQ(model->has_lattice(), step > 0);
        EXPECT_EQ(model->lattice_bytes() > 0, step > 0);
        // Within the allocator's own bookkeeping (16 B a block, pages for mapped blocks).
        EXPECT_NEAR(static_cast<double>(model->memory_bytes()), allocated, 0.01 * allocated + 8192)
            << "lattice step " << step;
    }
    // The lattice replaces the bucket grid: the model then holds no copy of the points.
    options.lattice_step = 0.5;
    const samplemap::ScanLikelihood with_lattice(points, options);
    EXPECT_EQ(with_lattice.memory_bytes(), sizeof(with_lattice) + with_lattice.lattice_bytes());
}

}  // namespace
