#include "samplemap/freespace/free_space.h"

#include <algorithm>
#include <bitset>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "geometry/point_grid.h"
#include "geometry/ray_casting.h"

namespace samplemap {
namespace {

constexpr int kTileCells = FreeSpace::kTileSide * FreeSpace::kTileSide;
constexpr std::uint64_t kAllOnes = ~std::uint64_t{0};

int popcount(std::uint64_t word) {
    return static_cast<int>(std::bitset<64>(word).count());
}

bool bit(const std::vector<std::uint64_t>& words, std::uint64_t i) {
    return (words[i / 64] >> (i % 64)) & 1;
}

/// The position of the k-th set bit of `word` (k < popcount(word)).
int select_bit(std::uint64_t word, int k) {
    for (int i = 0; i < 64; ++i)
        if ((word >> i & 1) && k-- == 0) return i;
    throw std::logic_error("select_bit past the word's bits");
}

void check_grid(const GridFrame& frame, const Eigen::Vector2i& first_cell,
                const Eigen::Vector2i& cells, double occupied_radius) {
    if (!(frame.resolution > 0) || !std::isfinite(frame.resolution) || !frame.origin.allFinite())
        throw std::invalid_argument("free space: the grid's resolution or origin is not usable");
    if (cells.x() < 0 || cells.y() < 0 ||
        static_cast<double>(cells.x()) * cells.y() > static_cast<double>(FreeSpace::kMaxCells))
        throw std::invalid_argument("free space: " + std::to_string(cells.x()) + " x " +
                                    std::to_string(cells.y()) + " cells exceed 2^28");
    // The grid's cells must stay within int once offset by first_cell.
    const double last_x = static_cast<double>(first_cell.x()) + cells.x();
    const double last_y = static_cast<double>(first_cell.y()) + cells.y();
    const double limit = std::numeric_limits<int>::max();
    if (std::abs(last_x) >= limit || std::abs(last_y) >= limit ||
        std::abs(static_cast<double>(first_cell.x())) >= limit ||
        std::abs(static_cast<double>(first_cell.y())) >= limit)
        throw std::invalid_argument("free space: the grid's cells lie beyond 2^31");
    if (!(occupied_radius >= 0) || !std::isfinite(occupied_radius))
        throw std::invalid_argument("free space: the occupied radius is not a distance");
}

}  // namespace

Eigen::Vector2i FreeSpace::tiles_size() const {
    return {(cells_.x() + kTileSide - 1) / kTileSide, (cells_.y() + kTileSide - 1) / kTileSide};
}

FreeSpace FreeSpace::empty_grid(const GridFrame& frame, const Eigen::Vector2i& first_cell,
                                const Eigen::Vector2i& cells, double occupied_radius) {
    check_grid(frame, first_cell, cells, occupied_radius);
    FreeSpace space;
    space.frame_ = frame;
    space.first_cell_ = first_cell;
    space.cells_ = cells;
    space.occupied_radius_ = occupied_radius;
    return space;
}

std::size_t FreeSpace::tile_words() const {
    const Eigen::Vector2i size = tiles_size();
    return static_cast<std::size_t>((static_cast<std::uint64_t>(size.x()) * size.y() + 63) / 64);
}

FreeSpace FreeSpace::from_cells(const GridFrame& frame, const Eigen::Vector2i& first_cell,
                                const Eigen::Vector2i& cells, const std::vector<bool>& free,
                                double occupied_radius) {
    FreeSpace space = empty_grid(frame, first_cell, cells, occupied_radius);
    if (free.size() != static_cast<std::size_t>(cells.x()) * static_cast<std::size_t>(cells.y()))
        throw std::invalid_argument("free space: the cell flags do not match the grid's size");
    const Eigen::Vector2i tiles = space.tiles_size();
    const std::size_t words = space.tile_words();
    space.tiles_.all_free.assign(words, 0);
    space.tiles_.mixed.assign(words, 0);
    for (int ty = 0; ty < tiles.y(); ++ty)
        for (int tx = 0; tx < tiles.x(); ++tx) {
            std::uint64_t mask = 0;
            for (int y = 0; y < kTileSide; ++y)
                for (int x = 0; x < kTileSide; ++x) {
                    const int cx = tx * kTileSide + x, cy = ty * kTileSide + y;
                    if (cx < cells.x() && cy < cells.y() &&
                        free[static_cast<std::size_t>(cx) +
                             static_cast<std::size_t>(cells.x()) * static_cast<std::size_t>(cy)])
                        mask |= std::uint64_t{1} << (y * kTileSide + x);
                }
            const std::uint64_t t = static_cast<std::uint64_t>(ty) * tiles.x() + tx;
            if (mask == kAllOnes) {
                space.tiles_.all_free[t / 64] |= std::uint64_t{1} << (t % 64);
            } else if (mask != 0) {
                space.tiles_.mixed[t / 64] |= std::uint64_t{1} << (t % 64);
                space.tiles_.masks.push_back(mask);
            }
        }
    space.index();
    return space;
}

FreeSpace FreeSpace::from_tiles(const GridFrame& frame, const Eigen::Vector2i& first_cell,
                                const Eigen::Vector2i& cells, Tiles tiles, double occupied_radius) {
    FreeSpace space = empty_grid(frame, first_cell, cells, occupied_radius);
    const Eigen::Vector2i size = space.tiles_size();
    const std::uint64_t count = static_cast<std::uint64_t>(size.x()) * size.y();
    const std::size_t words = space.tile_words();
    if (tiles.all_free.size() != words || tiles.mixed.size() != words)
        throw std::invalid_argument("free space: the tile words do not match the grid's size");
    std::size_t mixed = 0;
    for (std::size_t w = 0; w < words; ++w) {
        if (tiles.all_free[w] & tiles.mixed[w])
            throw std::invalid_argument("free space: a tile is both all free and mixed");
        const std::uint64_t past = count - 64 * w >= 64 ? 0 : kAllOnes << (count - 64 * w);
        if ((tiles.all_free[w] | tiles.mixed[w]) & past)
            throw std::invalid_argument("free space: tile bits past the grid");
        mixed += static_cast<std::size_t>(popcount(tiles.mixed[w]));
    }
    if (tiles.masks.size() != mixed)
        throw std::invalid_argument("free space: the masks do not match the mixed tiles");
    // Canonical masks: a mixed tile holds free and not free cells, and nothing outside the grid.
    std::size_t m = 0;
    for (std::uint64_t t = 0; t < count; ++t) {
        const int tx = static_cast<int>(t % static_cast<std::uint64_t>(size.x()));
        const int ty = static_cast<int>(t / static_cast<std::uint64_t>(size.x()));
        const int wide = std::min(kTileSide, cells.x() - tx * kTileSide);
        const int high = std::min(kTileSide, cells.y() - ty * kTileSide);
        std::uint64_t inside = 0;
        for (int y = 0; y < high; ++y)
            inside |= ((std::uint64_t{1} << wide) - 1) << (y * kTileSide);
        if (bit(tiles.all_free, t) && inside != kAllOnes)
            throw std::invalid_argument("free space: a tile on the grid's edge is all free");
        if (!bit(tiles.mixed, t)) continue;
        const std::uint64_t mask = tiles.masks[m++];
        if (mask == 0 || mask == kAllOnes || (mask & ~inside))
            throw std::invalid_argument("free space: a mixed tile's mask is not mixed");
    }
    space.tiles_ = std::move(tiles);
    space.index();
    return space;
}

void FreeSpace::index() {
    // Grown word by word, the vectors hold spare capacity that memory_bytes() would count.
    for (auto* words : {&tiles_.all_free, &tiles_.mixed, &tiles_.masks})
        words->shrink_to_fit();
    const std::size_t words = tiles_.mixed.size();
    masks_before_.assign(words, 0);
    free_before_.assign(words, 0);
    std::uint32_t masks = 0;
    std::uint64_t free = 0;
    for (std::size_t w = 0; w < words; ++w) {
        masks_before_[w] = masks;
        free_before_[w] = free;
        free += static_cast<std::uint64_t>(kTileCells) * popcount(tiles_.all_free[w]);
        for (std::uint64_t bits = tiles_.mixed[w]; bits; bits &= bits - 1) {
            ++masks;
            free += static_cast<std::uint64_t>(popcount(tiles_.masks[masks - 1]));
        }
    }
    free_total_ = free;
}

bool FreeSpace::is_free_cell(const Eigen::Vector2i& c) const {
    if (c.x() < 0 || c.y() < 0 || c.x() >= cells_.x() || c.y() >= cells_.y()) return false;
    const std::uint64_t t = static_cast<std::uint64_t>(c.y() / kTileSide) * tiles_size().x() +
                            static_cast<std::uint64_t>(c.x() / kTileSide);
    const std::size_t w = static_cast<std::size_t>(t / 64);
    const std::uint64_t below = (std::uint64_t{1} << (t % 64)) - 1;
    if (tiles_.all_free[w] >> (t % 64) & 1) return true;
    if (!(tiles_.mixed[w] >> (t % 64) & 1)) return false;
    const std::uint64_t mask =
        tiles_.masks[masks_before_[w] +
                     static_cast<std::uint32_t>(popcount(tiles_.mixed[w] & below))];
    return mask >> ((c.y() % kTileSide) * kTileSide + c.x() % kTileSide) & 1;
}

bool FreeSpace::is_free(const Eigen::Vector2d& p) const {
    if (cells_.x() == 0 || !p.allFinite()) return false;
    // Far points would overflow cell_of's int: they lie outside the grid anyway.
    const Eigen::Vector2d q = (p - frame_.origin) / frame_.resolution;
    if (q.cwiseAbs().maxCoeff() > 2e9) return false;
    return is_free_cell(frame_.cell_of(p) - first_cell_);
}

Eigen::Vector2i FreeSpace::free_cell(std::uint64_t k) const {
    if (k >= free_total_) throw std::out_of_range("free space: no such free cell");
    const auto w = static_cast<std::size_t>(
        std::upper_bound(free_before_.begin(), free_before_.end(), k) - free_before_.begin() - 1);
    std::uint64_t left = k - free_before_[w];
    std::uint32_t mask_at = masks_before_[w];
    for (int b = 0; b < 64; ++b) {
        std::uint64_t mask = 0;
        if (tiles_.all_free[w] >> b & 1)
            mask = kAllOnes;
        else if (tiles_.mixed[w] >> b & 1)
            mask = tiles_.masks[mask_at++];
        const auto here = static_cast<std::uint64_t>(popcount(mask));
        if (left >= here) {
            left -= here;
            continue;
        }
        const std::uint64_t t = 64 * static_cast<std::uint64_t>(w) + static_cast<std::uint64_t>(b);
        const int i = select_bit(mask, static_cast<int>(left));
        const int tx = static_cast<int>(t % static_cast<std::uint64_t>(tiles_size().x()));
        const int ty = static_cast<int>(t / static_cast<std::uint64_t>(tiles_size().x()));
        return {tx * kTileSide + i % kTileSide, ty * kTileSide + i / kTileSide};
    }
    throw std::logic_error("free space: the per-word counts disagree with the tiles");
}

std::size_t FreeSpace::memory_bytes() const {
    return sizeof(*this) +
           sizeof(std::uint64_t) * (tiles_.all_free.capacity() + tiles_.mixed.capacity() +
                                    tiles_.masks.capacity() + free_before_.capacity()) +
           sizeof(std::uint32_t) * masks_before_.capacity();
}

bool FreeSpace::operator==(const FreeSpace& o) const {
    return frame_.resolution == o.frame_.resolution && frame_.origin == o.frame_.origin &&
           first_cell_ == o.first_cell_ && cells_ == o.cells_ &&
           occupied_radius_ == o.occupied_radius_ && tiles_.all_free == o.tiles_.all_free &&
           tiles_.mixed == o.tiles_.mixed && tiles_.masks == o.tiles_.masks;
}

FreeSpace learn_free_space(const ScanLog& log, const std::vector<Eigen::Vector2d>& map_points,
                           const FreeSpaceOptions& options) {
    GridFrame frame;
    frame.resolution = options.resolution;
    // The rays' extent: every sensor position and every beam's end, clipped as cast.
    Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
    Eigen::Vector2d hi = -lo;
    for (const Scan& scan : log.scans) {
        const Pose2 sensor = scan.sensor_in_world();
        const Eigen::Vector2d origin(sensor.x, sensor.y);
        lo = lo.cwiseMin(origin);
        hi = hi.cwiseMax(origin);
        for (std::size_t b = 0; b < scan.ranges.size(); ++b) {
            const double d = scan.ranges[b];
            const bool sample = is_sample_range(d, options.ranges);
            if (!sample && !is_no_return(d) && !(d > options.ranges.max_range)) continue;
            const Eigen::Vector2d end =
                beam_end(sensor, scan.angles[b], sample ? d : options.ranges.max_range);
            lo = lo.cwiseMin(end);
            hi = hi.cwiseMax(end);
        }
    }
    if (!(lo.x() <= hi.x())) return FreeSpace::from_cells(frame, {0, 0}, {0, 0}, {}, 0.0);
    const Eigen::Vector2d span = (hi - lo) / frame.resolution;
    if ((span.x() + 2) * (span.y() + 2) > static_cast<double>(FreeSpace::kMaxCells))
        throw std::length_error("a free-space grid of " + std::to_string(frame.resolution) +
                                " m over the rays' extent would exceed 2^28 cells");
    const Eigen::Vector2i first = frame.cell_of(lo);
    const Eigen::Vector2i cells = frame.cell_of(hi) - first + Eigen::Vector2i::Ones();
    const std::size_t count =
        static_cast<std::size_t>(cells.x()) * static_cast<std::size_t>(cells.y());
    options.memory.require(
        static_cast<double>(count) * (2 * sizeof(std::uint32_t) + 1),
        "the free space's hit and miss tallies of " + std::to_string(count) + " cells");
    std::vector<std::uint32_t> hits(count, 0), misses(count, 0);
    const auto slot = [&](const Eigen::Vector2i& c) {
        const Eigen::Vector2i r = c - first;
        return static_cast<std::size_t>(r.x()) +
               static_cast<std::size_t>(cells.x()) * static_cast<std::size_t>(r.y());
    };
    cast_beams(
        log, frame, options.ranges, [&](const Eigen::Vector2i& c) { ++misses[slot(c)]; },
        [&](const Eigen::Vector2i& c) { ++hits[slot(c)]; });
    std::vector<bool> free(count, false);
    const PointGrid grid(map_points, std::max(4 * frame.resolution, 1e-3));
    double radius = 0.0;
    for (std::size_t i = 0; i < count; ++i) {
        const double h = hits[i], m = misses[i];
        // Eq. 3.2's occupancy against ogs's default ψ = 0.5: below it a crossed cell is free.
        if (m > 0 && h / (h + m) < 0.5) {
            free[i] = true;
        } else if (h > 0 && !grid.empty()) {
            const int x = static_cast<int>(i % static_cast<std::size_t>(cells.x()));
            const int y = static_cast<int>(i / static_cast<std::size_t>(cells.x()));
            const Eigen::Vector2d centre =
                frame.origin + (first + Eigen::Vector2i(x, y)).cast<double>() * frame.resolution +
                Eigen::Vector2d::Constant(frame.resolution / 2);
            radius = std::max(radius, std::sqrt(grid.nearest(centre).squared_distance));
        }
    }
    return FreeSpace::from_cells(frame, first, cells, free, radius);
}

}  // namespace samplemap
