// The free space a sample-based map lacks (thesis Ch. 6 names it the representation's main
// limit): which cells of a fine grid the laser beams crossed and found empty, learned from the
// same rays and the same counting model as occupancy grid sampling (Alg. 3.2, Eq. 3.2), kept
// as tiles of 8 x 8 cells where a tile entirely free or entirely not free costs two bits and
// only the tiles along free space's border keep a 64-bit mask.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "samplemap/defaults.h"
#include "samplemap/geometry/grid_frame.h"
#include "samplemap/geometry/memory_budget.h"
#include "samplemap/geometry/projection.h"
#include "samplemap/types.h"

namespace samplemap {

class FreeSpace {
  public:
    static constexpr int kTileSide = 8;  ///< cells a tile side: a tile's mask is 64 bits
    /// The largest grid a free space covers, the memory comparison's cap (2^28 cells).
    static constexpr std::uint64_t kMaxCells = std::uint64_t{1} << 28;

    /// The tiles' content as stored: per tile one bit "all free" and one bit "mixed", 64
    /// tiles a word, tiles in row-major order; one mask per mixed tile, in tile order, bit
    /// 8·y + x for the tile's cell (x, y).
    struct Tiles {
        std::vector<std::uint64_t> all_free, mixed, masks;
    };

    FreeSpace() = default;
    /// `free[x + cells.x() * y]` for the cells first_cell + (x, y) of `frame`. Throws
    /// std::invalid_argument for sizes that do not match or exceed kMaxCells, a frame that
    /// is not finite and positive, or a negative or non-finite occupied_radius.
    static FreeSpace from_cells(const GridFrame& frame, const Eigen::Vector2i& first_cell,
                                const Eigen::Vector2i& cells, const std::vector<bool>& free,
                                double occupied_radius);
    /// From stored tiles; throws std::invalid_argument, one phrase, for tiles that do not fit
    /// the size or are not in their canonical form (a tile both all free and mixed, a mixed
    /// tile whose mask is uniform, free bits past the grid).
    static FreeSpace from_tiles(const GridFrame& frame, const Eigen::Vector2i& first_cell,
                                const Eigen::Vector2i& cells, Tiles tiles, double occupied_radius);

    const GridFrame& frame() const { return frame_; }
    /// The grid's lower-left cell in frame() and its size in cells.
    const Eigen::Vector2i& first_cell() const { return first_cell_; }
    const Eigen::Vector2i& cells() const { return cells_; }
    const Tiles& tiles() const { return tiles_; }
    /// Points not free within this distance of a map point are occupied: the largest distance
    /// from an occupied cell's centre (the counting model's occupancy >= 0.5) to the nearest
    /// map point, so that a sparse map's walls have no gaps.
    double occupied_radius() const { return occupied_radius_; }

    /// True when p lies in a free cell.
    bool is_free(const Eigen::Vector2d& p) const;
    /// True when the cell first_cell() + c is free (c in [0, cells()), else false).
    bool is_free_cell(const Eigen::Vector2i& c) const;
    std::uint64_t free_cells() const { return free_total_; }
    /// The k-th free cell (k < free_cells()), relative to first_cell(), counting tiles in
    /// row-major order and a tile's cells row by row.
    Eigen::Vector2i free_cell(std::uint64_t k) const;

    /// Every byte it holds: the object, the tile bits, the masks and the two per-word counts
    /// that make is_free() and free_cell() constant time.
    std::size_t memory_bytes() const;

    bool operator==(const FreeSpace& other) const;
    bool operator!=(const FreeSpace& other) const { return !(*this == other); }

  private:
    /// The grid's checked frame and size, without tiles.
    static FreeSpace empty_grid(const GridFrame& frame, const Eigen::Vector2i& first_cell,
                                const Eigen::Vector2i& cells, double occupied_radius);
    Eigen::Vector2i tiles_size() const;
    std::size_t tile_words() const;  ///< 64 tiles a word
    void index();  // the per-word counts, from tiles_, which it trims to their size

    GridFrame frame_;
    Eigen::Vector2i first_cell_ = Eigen::Vector2i::Zero();
    Eigen::Vector2i cells_ = Eigen::Vector2i::Zero();
    double occupied_radius_ = 0.0;
    Tiles tiles_;
    std::vector<std::uint32_t> masks_before_;  ///< per word: mixed tiles in the words before
    std::vector<std::uint64_t> free_before_;   ///< per word: free cells in the words before
    std::uint64_t free_total_ = 0;
};

struct FreeSpaceOptions {
    double resolution = defaults::free_space_resolution;  ///< cell side, metres
    ProjectionOptions ranges;  ///< the range filter the samples were projected with
    MemoryBudget memory;       ///< for the tallies over the rays' extent
};

/// A cell is free when a beam crossed it and its counting-model occupancy hits / (hits +
/// misses) (Eq. 3.2) is below 0.5: cast_beams() over a grid of options.resolution anchored at
/// the origin, spanning every sensor position and every beam's (clipped) end. The occupied
/// radius is measured against `map_points`. Throws MemoryBudgetError when the tallies exceed
/// the budget and std::length_error for a grid beyond FreeSpace::kMaxCells.
FreeSpace learn_free_space(const ScanLog& log, const std::vector<Eigen::Vector2d>& map_points,
                           const FreeSpaceOptions& options = {});

}  // namespace samplemap
