// The likelihood of one new scan under a learned map, for Monte-Carlo localisation: the
// thesis's mixture (Eq. 2.4, equal weights 1/k, isotropic σ) per beam end-point, over
// truncated neighbourhoods, with a uniform outlier floor.
//
// Each component is the Gaussian truncated at cutoff · σ and bent smoothly to zero there:
// with u = d²/2σ² and u_c = c²/2, K(u) ∝ e^(-u) - e^(-u_c)·(1 + u_c - u) for u <= u_c, the
// Gaussian minus its first-order Taylor expansion at the cutoff. K and its slope are zero at
// the cutoff, so the density is smooth (a plain cut jumps by a share of a peak, which no
// interpolation follows), and K is renormalised, so each component still integrates to one.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "samplemap/geometry/memory_budget.h"
#include "samplemap/types.h"

namespace samplemap {

class PointGrid;  // the library's bucket grid, an implementation detail

struct ScanLikelihoodOptions {
    /// σ of each component, metres. Wider than a learning σ: a particle filter needs a
    /// likelihood that still tells particles apart a few centimetres off the true pose.
    double sigma = 0.20;
    /// Components reach cutoff · σ and no farther; beyond it a Gaussian is below
    /// e^(-cutoff²/2) of its peak (0.03 % at the default 4). Where the last component ends, ln p
    /// bends from the wall's slope onto the floor; at 4σ that bend is gentle enough for the
    /// lattice to follow (at 3σ its worst error grows: docs/results.md).
    double cutoff = 4.0;
    /// w in p(z) = (1 - w) · mixture(z) + w / A: the share of end-points explained by no map
    /// point (people, clutter, a changed door), at the density of a uniform spread over the
    /// map's area A (the floor applies everywhere; inside A, p integrates to one). It bounds
    /// what one stray beam can cost, so a single outlier cannot veto the right pose.
    double outlier_weight = 0.05;
    /// Spacing of a precomputed lattice of ln p, in units of σ, read by bicubic (Catmull-Rom)
    /// interpolation: a beam then costs sixteen 16-bit lookups and no logarithm instead of a
    /// neighbourhood sum. Only tiles near map points are stored; everywhere else ln p is the
    /// floor. At the default σ/2 the tests hold ln p on intel's real end-points within 0.005
    /// nats of the exact value on average and 0.2 at worst (σ = 0.05–0.20 m). 0 evaluates
    /// every end-point exactly.
    double lattice_step = 0.5;
    int threads = 0;  ///< building the lattice; 0 = all; the values do not depend on it

    // What the evaluation is made for: below a cutoff of 1 the kernel's normaliser cancels
    // numerically, above 10 every end-point visits thousands of components.
    static constexpr double kMinSigma = 1e-4, kMaxSigma = 1e3;
    static constexpr double kMinCutoff = 1, kMaxCutoff = 10;
    static constexpr double kMinLatticeStep = 0.01, kMaxLatticeStep = 2;

    /// Empty when the options are usable, else the first problem as "key: what is wrong".
    std::string problem() const;
};

/// How a localiser uses a learned map: the mixture and how many beams of a scan it reads. A
/// map file records it; CSampleBasedMap reads it from its .ini's _likelihoodOpts section.
struct MapLikelihoodOptions {
    ScanLikelihoodOptions mixture;
    unsigned decimation = 10;  ///< use every n-th beam of a scan

    /// Empty when the options can be used, else the first problem as "key: what is wrong".
    std::string problem() const;
    /// Equal in every value a map file records (the thread count is not one).
    bool operator==(const MapLikelihoodOptions& other) const;
};

/// The model of one map: a lattice when the options ask for one (the points are then not
/// kept), else a bucket grid over the points for exact sums. Evaluations are const and
/// thread-safe.
class ScanLikelihood {
  public:
    static constexpr std::size_t kMaxLatticeNodes = std::size_t{1} << 25;  // 64 MB of codes
    static constexpr std::size_t kMaxLatticeTiles = std::size_t{1} << 22;  // 16 MB of index

    /// Throws std::invalid_argument when options.problem() is not empty. A lattice that would
    /// need more than kMaxLatticeTiles tiles over the bounding box (a stray point kilometres
    /// away), more than kMaxLatticeNodes stored nodes, or more bytes than `memory` allows is
    /// not built: such a map is evaluated exactly instead (what the lattice approximates),
    /// never on a coarser lattice.
    ScanLikelihood(const std::vector<Eigen::Vector2d>& map_points,
                   const ScanLikelihoodOptions& options, const MemoryBudget& memory = {});

    /// Σ_j ln p(frame_pose ⊕ z_j) over the end-points z_j, given in the frame whose pose in
    /// the world is frame_pose (the robot's, or the sensor's). An empty map carries no
    /// information and gives 0.
    double log_likelihood(const std::vector<Eigen::Vector2d>& end_points,
                          const Pose2& frame_pose) const;
    /// The same over end_points[0 … count).
    double log_likelihood(const Eigen::Vector2d* end_points, std::size_t count,
                          const Pose2& frame_pose) const;

    /// ln p(x) of one end-point x in the world frame: from the lattice when there is one, else
    /// summed over the truncated neighbourhood.
    double log_density(const Eigen::Vector2d& x) const;

    /// A: the map's bounding box grown by cutoff · σ on every side, m².
    double outlier_area() const { return area_; }
    /// Memory held by the lattice: its codes and tile index (0 without one).
    std::size_t lattice_bytes() const;
    /// Every byte the model holds: the object, and its lattice or its bucket grid over the map
    /// points; what a localiser using this map keeps in memory besides the points themselves.
    std::size_t memory_bytes() const;
    bool has_lattice() const { return !tile_offset_.empty(); }

  private:
    ScanLikelihoodOptions options_;
    bool empty_ = true;
    double area_ = 1.0;
    double component_scale_ = 0.0;  ///< (1 - w) / (k · ∫K)
    double cut_ = 0.0;              ///< u_c = c²/2
    double exp_cut_ = 0.0;          ///< e^(-u_c)
    double outlier_density_ = 0.0;  ///< w / A
    double log_floor_ = 0.0;        ///< ln(w / A)

    /// The exact evaluation's search structure; not kept when there is a lattice. Immutable
    /// once built, so copies of the model share it.
    std::shared_ptr<const PointGrid> grid_;
    double density(const PointGrid& grid, const Eigen::Vector2d& x) const;  ///< p(x), exact

    /// ln p at the nodes origin + step · (i, j), 0 <= i < nx, 0 <= j < ny, as 16-bit codes:
    /// ln p = ln(w / A) + code_scale · code, so the floor is code 0. The nodes are kept in tiles
    /// of kTile × kTile, row-major inside, after kPadding codes; tile_offset_ gives each tile's
    /// first node in codes_. Tiles that reach within the cutoff of no map point share the
    /// all-zero tile at kPadding, so a lookup never branches. Both vectors are empty without a
    /// lattice.
    static constexpr int kTileBits = 3, kTile = 1 << kTileBits;
    static constexpr std::uint32_t kPadding = kTile;  ///< codes before and after the tiles
    std::vector<std::uint32_t> tile_offset_;
    std::vector<std::uint16_t> codes_;
    Eigen::Vector2d lattice_origin_ = Eigen::Vector2d::Zero();
    double inverse_step_ = 0.0;
    double code_scale_ = 0.0;         ///< nats per code
    double last_x_ = 0, last_y_ = 0;  ///< nx - 3, ny - 3: a query needs nodes i-1 … i+2
    int tiles_x_ = 0;
    void build_lattice(const PointGrid& grid, const std::vector<Eigen::Vector2d>& map_points,
                       const Eigen::Vector2d& lo, const Eigen::Vector2d& hi,
                       const MemoryBudget& memory);
    /// The bicubic at q = (x - origin) / step in four terms, one per column of nodes, whose sum
    /// is (ln p - ln(w / A)) / code_scale before the clamp at 0; all 0 outside the lattice.
    void lattice_terms(double qx, double qy, float terms[4]) const;
};

}  // namespace samplemap
