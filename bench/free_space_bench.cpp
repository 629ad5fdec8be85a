// Two compact forms of one free space, side by side on real logs: the library's tiles (8 x 8
// cells, two bits for a uniform tile, a 64-bit mask for a mixed one; freespace/free_space.h)
// and run-length rows (per row of the fine grid, the columns where free and not free change,
// 16-bit, found by binary search). Both are checked to agree on every cell before they are
// timed. Printed per log: free cells, bytes of each form (and of a plain bitmap), and the time
// per point query over the same random points, as a ratio.
//
//   free_space_bench [LOG...]   default intel aces; the map is learned as `reduce --reducer ic
//                               --size 5%` learns it, the free space at 5 cm
//
// The logs are read from $SAMPLEMAP_DATA_DIR/carmen (default ../shared/datasets, as bench/run).
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "bench_data.h"
#include "samplemap/freespace/free_space.h"
#include "samplemap/learning/learn.h"

namespace {

using samplemap::FreeSpace;

/// Run-length rows: toggles_[row_start_[y] .. row_start_[y + 1]) are the columns of row y at
/// which the state changes, starting not free.
class RunLengthRows {
  public:
    explicit RunLengthRows(const FreeSpace& space) : space_(space) {
        const Eigen::Vector2i n = space.cells();
        if (n.x() >= 65536) throw std::length_error("rows wider than 16-bit columns");
        for (int y = 0; y < n.y(); ++y) {
            row_start_.push_back(static_cast<std::uint32_t>(toggles_.size()));
            bool free = false;
            for (int x = 0; x < n.x(); ++x)
                if (space.is_free_cell({x, y}) != free) {
                    free = !free;
                    toggles_.push_back(static_cast<std::uint16_t>(x));
                }
        }
        row_start_.push_back(static_cast<std::uint32_t>(toggles_.size()));
        row_start_.shrink_to_fit();  // as FreeSpace trims its words: sizes, not growth, compared
        toggles_.shrink_to_fit();
    }

    bool is_free(const Eigen::Vector2d& p) const {
        const Eigen::Vector2i c = space_.frame().cell_of(p) - space_.first_cell();
        if (c.x() < 0 || c.y() < 0 || c.x() >= space_.cells().x() || c.y() >= space_.cells().y())
            return false;
        const auto begin = toggles_.begin() + row_start_[static_cast<std::size_t>(c.y())];
        const auto end = toggles_.begin() + row_start_[static_cast<std::size_t>(c.y()) + 1];
        return (std::upper_bound(begin, end, static_cast<std::uint16_t>(c.x())) - begin) % 2 == 1;
    }

    std::size_t bytes() const {
        return sizeof(*this) + row_start_.capacity() * sizeof(std::uint32_t) +
               toggles_.capacity() * sizeof(std::uint16_t);
    }

  private:
    const FreeSpace& space_;  // its frame only
    std::vector<std::uint32_t> row_start_;
    std::vector<std::uint16_t> toggles_;
};

template <class Query>
double nanoseconds_per_query(const std::vector<Eigen::Vector2d>& points, Query&& query,
                             std::size_t& free) {
    const auto start = std::chrono::steady_clock::now();
    free = 0;
    for (int repeat = 0; repeat < 5; ++repeat)
        for (const Eigen::Vector2d& p : points)
            free += query(p);
    const double s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return s * 1e9 / (5.0 * static_cast<double>(points.size()));
}

}  // namespace

int main(int argc, char** argv) {
    using namespace samplemap;
    std::vector<std::string> names(argv + 1, argv + argc);
    if (names.empty()) names = {"intel", "aces"};
    for (const std::string& name : names) {
        const ScanLog log = mrpt_adapter::read_log(bench::carmen_log_path(name));
        LearningOptions options;
        set_learning_options(options, {{"reducer", "ic"}, {"size", "5%"}});
        validate(options);
        const LearnedMap learned = learn(log, options);
        const FreeSpace& tiles = *learned.report.free_space;
        const RunLengthRows rows(tiles);
        const Eigen::Vector2i n = tiles.cells();
        for (int y = 0; y < n.y(); ++y)
            for (int x = 0; x < n.x(); ++x) {
                const Eigen::Vector2d centre =
                    tiles.frame().origin +
                    ((tiles.first_cell() + Eigen::Vector2i(x, y)).cast<double>() +
                     Eigen::Vector2d(0.5, 0.5)) *
                        tiles.frame().resolution;
                if (rows.is_free(centre) != tiles.is_free(centre)) {
                    std::fprintf(stderr, "%s: the forms disagree at cell %d,%d\n", name.c_str(), x,
                                 y);
                    return 1;
                }
            }
        std::mt19937_64 rng(1);
        const Eigen::Vector2d lo =
            tiles.frame().origin + tiles.first_cell().cast<double>() * tiles.frame().resolution;
        const Eigen::Vector2d span = n.cast<double>() * tiles.frame().resolution;
        std::vector<Eigen::Vector2d> points(1000000);
        for (Eigen::Vector2d& p : points)
            p = lo + Eigen::Vector2d(static_cast<double>(rng() >> 11) * 0x1p-53 * span.x(),
                                     static_cast<double>(rng() >> 11) * 0x1p-53 * span.y());
        std::size_t free_tiles = 0, free_rows = 0;
        const double tile_ns = nanoseconds_per_query(
            points, [&](const Eigen::Vector2d& p) { return tiles.is_free(p); }, free_tiles);
        const double row_ns = nanoseconds_per_query(
            points, [&](const Eigen::Vector2d& p) { return rows.is_free(p); }, free_rows);
        if (free_tiles != free_rows) return 1;
        const double cells = static_cast<double>(n.x()) * n.y();
        std::printf("%s: %d x %d cells of %g m, %llu free (%zu mixed tiles); map %zu points\n",
                    name.c_str(), n.x(), n.y(), tiles.frame().resolution,
                    static_cast<unsigned long long>(tiles.free_cells()), tiles.tiles().masks.size(),
                    learned.model.size());
        std::printf("  bitmap (1 bit/cell) %.0f B\n", cells / 8);
        std::printf("  tiles               %zu B, %.1f ns per query\n", tiles.memory_bytes(),
                    tile_ns);
        std::printf("  run-length rows     %zu B, %.1f ns per query\n", rows.bytes(), row_ns);
        std::printf("  rows / tiles: bytes %.2f, query time %.2f\n",
                    static_cast<double>(rows.bytes()) / static_cast<double>(tiles.memory_bytes()),
                    row_ns / tile_ns);
    }
}
