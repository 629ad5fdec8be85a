// The memory a map representation needs (thesis Sec. 5.5, Fig. 5.15): a sample-based map
// stores its points, the thesis's counting grid two tallies per cell.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "geometry/bounding_box.h"

namespace samplemap {

/// Bytes per point of a sample-based map: x and y in double precision (2 × 8 B, as Sec. 5.5
/// counts them) or in float (2 × 4 B, what MRPT's points maps store).
constexpr std::size_t kDoublePointBytes = 2 * sizeof(double);
constexpr std::size_t kFloatPointBytes = 2 * sizeof(float);

/// Bytes per cell of the counting model (Sec. 3.1.1, Eq. 3.2): hits and misses, 2 × 4 B.
constexpr std::size_t kCountingCellBytes = 2 * sizeof(std::uint32_t);

/// The largest grid the memory comparison builds: 2^28 cells (268 million; 256 MiB of MRPT's
/// 1-byte cells, 2 GiB for a tally of 8 B per cell), far above a building's box at 1 cm.
constexpr std::uint64_t kMaxGridCells = std::uint64_t{1} << 28;

/// The cells of side `resolution` that cover a box from its lower corner: ⌊w/r⌋ + 1 by
/// ⌊h/r⌋ + 1, so that a point on the upper edge has a cell too.
struct GridCells {
    std::uint64_t x = 0, y = 0;
    std::uint64_t count() const { return x * y; }
};

/// Throws std::invalid_argument for a resolution that is not finite and positive, and
/// std::length_error when the grid would have more than kMaxGridCells cells (counted in
/// double, so a tiny resolution cannot overflow).
GridCells grid_cells(const BoundingBox& box, double resolution);

/// Where a grid's memory, falling as its cells grow, drops below a map's.
struct Crossover {
    enum class Kind {
        Between,  ///< smaller from `resolution` on, interpolated between two measured ones
        Always,   ///< already smaller at the finest resolution measured
        Never,    ///< still larger at the coarsest resolution measured
    };
    Kind kind = Kind::Never;
    double resolution = 0.0;  ///< for Between; the finest resolution for Always
};

/// The resolution from which the grid (grid_bytes[i] at resolutions[i], ascending) needs fewer
/// bytes than `map_bytes`: the first step from fine to coarse where it drops below, located
/// on the straight line through the two measurements on log-log axes (memory falls as a power
/// of the resolution, r^-2 for a dense grid). Throws std::invalid_argument for lists of
/// different or zero length, resolutions not ascending, or a value that is not positive.
Crossover smaller_from(const std::vector<double>& resolutions,
                       const std::vector<double>& grid_bytes, double map_bytes);

}  // namespace samplemap
