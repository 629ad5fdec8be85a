#include "samplemap/localisation/scan_likelihood.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#include <limits>
#include <stdexcept>

#include "geometry/bounding_box.h"
#include "geometry/point_grid.h"
#include "thread_count.h"

namespace samplemap {

namespace {

using Floats4 = float __attribute__((vector_size(16)));

/// Four consecutive lattice codes as floats, lane c from `here` or, when column + c reaches the
/// next tile, from `beyond` (the same row's continuation there).
class FourCodes {
  public:
    explicit FourCodes(int column) {
#if defined(__SSE2__)
        mask_ = _mm_loadl_epi64(reinterpret_cast<const __m128i*>(kBeyond[column]));
#else
        column_ = column;
#endif
    }
    Floats4 operator()(const std::uint16_t* here, const std::uint16_t* beyond) const {
#if defined(__SSE2__)
        const __m128i a = _mm_loadl_epi64(reinterpret_cast<const __m128i*>(here));
        const __m128i b = _mm_loadl_epi64(reinterpret_cast<const __m128i*>(beyond));
        const __m128i codes = _mm_or_si128(_mm_andnot_si128(mask_, a), _mm_and_si128(mask_, b));
        Floats4 out;
        const __m128 f = _mm_cvtepi32_ps(_mm_unpacklo_epi16(codes, _mm_setzero_si128()));
        std::memcpy(&out, &f, sizeof out);
        return out;
#else
        Floats4 out;
        for (int c = 0; c < 4; ++c)
            out[c] = kBeyond[column_][c] ? beyond[c] : here[c];
        return out;
#endif
    }

  private:
    /// Row `column`: all ones in the lanes c with column + c >= 8.
    alignas(16) static constexpr std::uint16_t kBeyond[8][4] = {
        {0, 0, 0, 0}, {0, 0, 0, 0},      {0, 0, 0, 0},           {0, 0, 0, 0},
        {0, 0, 0, 0}, {0, 0, 0, 0xffff}, {0, 0, 0xffff, 0xffff}, {0, 0xffff, 0xffff, 0xffff}};
#if defined(__SSE2__)
    __m128i mask_;
#else
    int column_;
#endif
};

const ScanLikelihoodOptions& checked(const ScanLikelihoodOptions& options) {
    const std::string problem = options.problem();
    if (!problem.empty()) throw std::invalid_argument("scan likelihood: " + problem);
    return options;
}

/// The Catmull-Rom weights of nodes -1, 0, 1, 2 at t in [0, 1) between nodes 0 and 1: the
/// cubic through the node values with central-difference slopes. It reproduces quadratics,
/// which is what ln p is across a wall (-d²/2σ² plus a constant), and needs no prefiltering,
/// so the nodes hold ln p itself and each tile can be computed on its own.
Floats4 catmull_rom_weights(float t) {
    constexpr Floats4 a = {-0.5f, 1.5f, -1.5f, 0.5f}, b = {1, -2.5f, 2, -0.5f},
                      c = {-0.5f, 0, 0.5f, 0}, d = {0, 1, 0, 0};
    const Floats4 t4 = {t, t, t, t};
    return ((a * t4 + b) * t4 + c) * t4 + d;
}

/// A lattice code from its four terms, clamped at 0: the cubic may undershoot, and p never
/// falls below the floor. As a max instruction, not a branch: the sign of the sum is anyone's
/// guess off the true pose.
float clamped_sum(const float terms[4]) {
    const float sum = (terms[0] + terms[2]) + (terms[1] + terms[3]);
#if defined(__SSE2__)
    return _mm_cvtss_f32(_mm_max_ss(_mm_set_ss(sum), _mm_setzero_ps()));
#else
    return std::max(0.0f, sum);
#endif
}

}  // namespace

std::string ScanLikelihoodOptions::problem() const {
    const auto between = [](double v, double lo, double hi) { return v >= lo && v <= hi; };
    if (!between(sigma, kMinSigma, kMaxSigma)) return "sigma: must lie between 0.0001 and 1000 m";
    if (!between(cutoff, kMinCutoff, kMaxCutoff)) return "cutoff: must lie between 1 and 10";
    if (!(outlier_weight > 0 && outlier_weight <= 1)) return "outlier_weight: must be > 0 and <= 1";
    if (lattice_step != 0 && !between(lattice_step, kMinLatticeStep, kMaxLatticeStep))
        return "lattice_step: must be 0 (exact) or lie between 0.01 and 2";
    return "";
}

std::string MapLikelihoodOptions::problem() const {
    if (decimation < 1 || decimation > 100000) return "decimation: must lie between 1 and 100000";
    return mixture.problem();
}

bool MapLikelihoodOptions::operator==(const MapLikelihoodOptions& o) const {
    return mixture.sigma == o.mixture.sigma && mixture.cutoff == o.mixture.cutoff &&
           mixture.outlier_weight == o.mixture.outlier_weight &&
           mixture.lattice_step == o.mixture.lattice_step && decimation == o.decimation;
}

ScanLikelihood::ScanLikelihood(const std::vector<Eigen::Vector2d>& map_points,
                               const ScanLikelihoodOptions& options, const MemoryBudget& memory)
    : options_(checked(options)) {
    if (map_points.empty()) return;
    empty_ = false;
    const double margin = options.cutoff * options.sigma;
    const BoundingBox box = bounding_box(map_points);
    const Eigen::Vector2d lo = box.lo.array() - margin, hi = box.hi.array() + margin;
    area_ = (hi - lo).prod();
    const double k = static_cast<double>(map_points.size());
    cut_ = options.cutoff * options.cutoff / 2;
    exp_cut_ = std::exp(-cut_);
    // ∫ K over the disc r <= cσ (substitute u = r²/2σ²), so each component integrates to one.
    const double kernel_mass =
        2 * M_PI * options.sigma * options.sigma * (1 - exp_cut_ * (1 + cut_ + cut_ * cut_ / 2));
    component_scale_ = (1 - options.outlier_weight) / (k * kernel_mass);
    outlier_density_ = options.outlier_weight / area_;
    log_floor_ = std::log(outlier_density_);
    PointGrid grid(map_points, margin);
    if (options.lattice_step > 0) build_lattice(grid, map_points, lo, hi, memory);
    if (!has_lattice()) grid_ = std::make_shared<const PointGrid>(std::move(grid));
}

void ScanLikelihood::build_lattice(const PointGrid& grid,
                                   const std::vector<Eigen::Vector2d>& map_points,
                                   const Eigen::Vector2d& lo, const Eigen::Vector2d& hi,
                                   const MemoryBudget& memory) {
    const double step = options_.lattice_step * options_.sigma;
    // Two nodes beyond [lo, hi] on every side, so that the 4 × 4 nodes around any point where
    // p is above the floor lie inside the lattice.
    const Eigen::Vector2d origin = lo.array() - 2 * step;
    const double nodes_x = std::floor((hi.x() - lo.x()) / step) + 6;  // in double: no overflow
    const double nodes_y = std::floor((hi.y() - lo.y()) / step) + 6;
    const double tiles = std::ceil(nodes_x / kTile) * std::ceil(nodes_y / kTile);
    const double index_bytes = sizeof(std::uint32_t) * tiles;
    if (!(tiles <= static_cast<double>(kMaxLatticeTiles)) || !memory.allows(index_bytes))
        return;  // evaluate exactly
    const int nx = static_cast<int>(nodes_x), ny = static_cast<int>(nodes_y);
    const int tiles_x = (nx + kTile - 1) / kTile, tiles_y = (ny + kTile - 1) / kTile;

    // A tile is stored when a node of it may lie within the cutoff of a map point; every other
    // node holds exactly the floor.
    std::vector<std::uint32_t> tile_offset(static_cast<std::size_t>(tiles_x) * tiles_y,
                                           0);  // 1: stored
    const double reach = options_.cutoff * options_.sigma;
    for (const Eigen::Vector2d& p : map_points) {
        const Eigen::Vector2d a = (p - origin).array() - reach, b = (p - origin).array() + reach;
        const int i0 = std::max(0, static_cast<int>(std::floor(a.x() / step)) >> kTileBits);
        const int j0 = std::max(0, static_cast<int>(std::floor(a.y() / step)) >> kTileBits);
        const int i1 =
            std::min(tiles_x - 1, static_cast<int>(std::ceil(b.x() / step)) >> kTileBits);
        const int j1 =
            std::min(tiles_y - 1, static_cast<int>(std::ceil(b.y() / step)) >> kTileBits);
        for (int j = j0; j <= j1; ++j)
            for (int i = i0; i <= i1; ++i)
                tile_offset[static_cast<std::size_t>(j) * tiles_x + i] = 1;
    }
    constexpr std::size_t kTileNodes = kTile * kTile;
    std::vector<std::size_t> stored;
    for (std::size_t t = 0; t < tile_offset.size(); ++t)
        if (tile_offset[t] != 0) {
            stored.push_back(t);
            tile_offset[t] = static_cast<std::uint32_t>(kPadding + stored.size() * kTileNodes);
        } else {
            tile_offset[t] = kPadding;  // the floor tile
        }
    // The codes, and the float values they are scaled from while the lattice is built.
    const std::size_t nodes = (stored.size() + 1) * kTileNodes;
    if (nodes > kMaxLatticeNodes ||
        !memory.allows(index_bytes +
                       (sizeof(std::uint16_t) + sizeof(float)) * static_cast<double>(nodes)))
        return;  // evaluate exactly

    // ln p - ln(w / A) at every stored node, then scaled to 16 bits over its range.
    std::vector<float> excess(stored.size() * kTileNodes);
#pragma omp parallel for schedule(dynamic) num_threads(thread_count(options_.threads))
    for (std::size_t n = 0; n < stored.size(); ++n) {
        const int ti = static_cast<int>(stored[n] % tiles_x) * kTile;
        const int tj = static_cast<int>(stored[n] / tiles_x) * kTile;
        float* tile = &excess[n * kTileNodes];
        for (int j = 0; j < kTile; ++j)
            for (int i = 0; i < kTile; ++i) {
                const Eigen::Vector2d x = origin + step * Eigen::Vector2d(ti + i, tj + j);
                tile[j * kTile + i] = static_cast<float>(std::log(density(grid, x)) - log_floor_);
            }
    }
    const float top = excess.empty() ? 0.0f : *std::max_element(excess.begin(), excess.end());
    constexpr double kMaxCode = std::numeric_limits<std::uint16_t>::max();
    code_scale_ = top > 0 ? top / kMaxCode : 1.0;
    // Padding, the shared all-floor tile, the stored tiles, padding.
    codes_.assign(kPadding + kTileNodes + excess.size() + kPadding, 0);
    for (std::size_t n = 0; n < excess.size(); ++n)
        codes_[kPadding + kTileNodes + n] = static_cast<std::uint16_t>(
            std::clamp(std::lround(excess[n] / code_scale_), 0L, static_cast<long>(kMaxCode)));
    tile_offset_ = std::move(tile_offset);
    lattice_origin_ = origin;
    inverse_step_ = 1 / step;
    last_x_ = nx - 3;
    last_y_ = ny - 3;
    tiles_x_ = tiles_x;
}

inline void ScanLikelihood::lattice_terms(double qx, double qy, float terms[4]) const {
    // Beyond the lattice p is the floor (also for NaN: no map point is near).
    if (!(qx >= 1 && qy >= 1 && qx < last_x_ && qy < last_y_)) {
        std::fill(terms, terms + 4, 0.0f);
        return;
    }
    const int i = static_cast<int>(qx), j = static_cast<int>(qy);
    // The 4 × 4 nodes i-1 … i+2, j-1 … j+2, row by row, at most two tiles each way. Each row
    // is read as 4 codes from its left tile (where the four start) and 4 from its right tile
    // (as if that row ran on to the left), and each node taken from the one it lies in; codes_
    // is padded so that both reads stay inside it. The columns are side by side in vectors
    // (GCC and Clang vector extensions: SSE on x86-64, plain code elsewhere). Far from the map
    // all four tiles are the shared floor tile, read like any other: a test for it would cost
    // more in mispredicted branches than the reads it saves.
    constexpr int kMask = kTile - 1;
    const int tx = (i - 1) >> kTileBits, ty = (j - 1) >> kTileBits;
    const int tx1 = (i + 2) >> kTileBits, ty1 = (j + 2) >> kTileBits;
    const int column = (i - 1) & kMask, row = (j - 1) & kMask;
    // Rows r < upper_rows of the four lie in the upper tiles, the others in the lower ones (the
    // same tiles when the four do not cross); row r starts at upper_start or lower_start
    // + r · kTile in codes_, and its part in the right-hand tile `across` codes further on.
    const int upper_rows = kTile - row;
    const std::uint32_t* upper = &tile_offset_[static_cast<std::size_t>(ty) * tiles_x_];
    const std::uint32_t* lower = &tile_offset_[static_cast<std::size_t>(ty1) * tiles_x_];
    const std::ptrdiff_t upper_start = std::ptrdiff_t{upper[tx]} + column + row * kTile;
    const std::ptrdiff_t lower_start = std::ptrdiff_t{lower[tx]} + column - upper_rows * kTile;
    const std::ptrdiff_t upper_across = std::ptrdiff_t{upper[tx1]} - upper[tx] - kTile;
    const std::ptrdiff_t lower_across = std::ptrdiff_t{lower[tx1]} - lower[tx] - kTile;
    const std::uint16_t* codes = codes_.data();
    const FourCodes pick(column);
    const Floats4 wx = catmull_rom_weights(static_cast<float>(qx - i));
    const Floats4 wy = catmull_rom_weights(static_cast<float>(qy - j));
    Floats4 columns = {0, 0, 0, 0};
    // Selected by a mask, not a branch: where the four rows cross is anyone's guess.
    const std::ptrdiff_t to_lower_start = lower_start - upper_start;
    const std::ptrdiff_t to_lower_across = lower_across - upper_across;
    for (int r = 0; r < 4; ++r) {
        const std::ptrdiff_t below = -std::ptrdiff_t{r >= upper_rows};  // all ones or zero
        const std::uint16_t* p = codes + upper_start + (to_lower_start & below) + r * kTile;
        columns += wy[r] * pick(p, p + upper_across + (to_lower_across & below));
    }
    const Floats4 weighted = wx * columns;
    std::memcpy(terms, &weighted, sizeof weighted);
}

double ScanLikelihood::log_density(const Eigen::Vector2d& x) const {
    if (empty_) return 0;
    if (has_lattice()) {
        const Eigen::Vector2d q = (x - lattice_origin_) * inverse_step_;
        float terms[4];
        lattice_terms(q.x(), q.y(), terms);
        return log_floor_ + code_scale_ * clamped_sum(terms);
    }
    return std::log(density(*grid_, x));
}

std::size_t ScanLikelihood::lattice_bytes() const {
    return codes_.capacity() * sizeof(std::uint16_t) +
           tile_offset_.capacity() * sizeof(std::uint32_t);
}

std::size_t ScanLikelihood::memory_bytes() const {
    return sizeof(*this) + (grid_ ? sizeof(PointGrid) + grid_->heap_bytes() : 0) + lattice_bytes();
}

double ScanLikelihood::density(const PointGrid& grid, const Eigen::Vector2d& x) const {
    const double inverse_two_var = 1 / (2 * options_.sigma * options_.sigma);
    double sum = 0;
    grid.for_each_within(x, options_.cutoff * options_.sigma, [&](std::size_t, double d2) {
        const double u = d2 * inverse_two_var;
        sum += std::exp(-u) - exp_cut_ * (1 + cut_ - u);
    });
    return component_scale_ * sum + outlier_density_;
}

double ScanLikelihood::log_likelihood(const std::vector<Eigen::Vector2d>& end_points,
                                      const Pose2& frame_pose) const {
    return log_likelihood(end_points.data(), end_points.size(), frame_pose);
}

double ScanLikelihood::log_likelihood(const Eigen::Vector2d* end_points, std::size_t count,
                                      const Pose2& frame_pose) const {
    if (empty_) return 0;
    const double c = std::cos(frame_pose.theta), s = std::sin(frame_pose.theta);
    if (!has_lattice()) {
        double total = 0;
        for (std::size_t n = 0; n < count; ++n) {
            const Eigen::Vector2d& z = end_points[n];
            total += std::log(density(*grid_, {frame_pose.x + c * z.x() - s * z.y(),
                                               frame_pose.y + s * z.x() + c * z.y()}));
        }
        return total;
    }
    // The end-points in lattice units, q = (world(z) - origin) / step, as one affine map; and
    // ln p is linear in the codes: sum them, and scale once.
    const double k = inverse_step_;
    const double ax = (frame_pose.x - lattice_origin_.x()) * k, cx = c * k, sx = s * k;
    const double ay = (frame_pose.y - lattice_origin_.y()) * k;
    const auto terms_of = [&](std::size_t n, float terms[4]) {
        const Eigen::Vector2d& z = end_points[n];
        lattice_terms(ax + cx * z.x() - sx * z.y(), ay + sx * z.x() + cx * z.y(), terms);
    };
    double codes = 0;
    std::size_t n = 0;
#if defined(__SSE2__)
    // Four end-points at a time: their terms transposed and summed together, clamped by one
    // max, in the order clamped_sum adds them, so each end-point's code is the one log_density
    // sees.
    __m128d pair = _mm_setzero_pd();
    for (; n + 4 <= count; n += 4) {
        alignas(16) float t[4][4];
        for (int b = 0; b < 4; ++b)
            terms_of(n + b, t[b]);
        const __m128 t0 = _mm_load_ps(t[0]), t1 = _mm_load_ps(t[1]);
        const __m128 t2 = _mm_load_ps(t[2]), t3 = _mm_load_ps(t[3]);
        const __m128 s01 = _mm_add_ps(_mm_unpacklo_ps(t0, t1), _mm_unpackhi_ps(t0, t1));
        const __m128 s23 = _mm_add_ps(_mm_unpacklo_ps(t2, t3), _mm_unpackhi_ps(t2, t3));
        const __m128 sums = _mm_max_ps(_mm_add_ps(_mm_movelh_ps(s01, s23), _mm_movehl_ps(s23, s01)),
                                       _mm_setzero_ps());
        pair = _mm_add_pd(pair,
                          _mm_add_pd(_mm_cvtps_pd(sums), _mm_cvtps_pd(_mm_movehl_ps(sums, sums))));
    }
    alignas(16) double halves[2];
    _mm_store_pd(halves, pair);
    codes = halves[0] + halves[1];
#endif
    for (; n < count; ++n) {
        float terms[4];
        terms_of(n, terms);
        codes += clamped_sum(terms);
    }
    return static_cast<double>(count) * log_floor_ + code_scale_ * codes;
}

}  // namespace samplemap
