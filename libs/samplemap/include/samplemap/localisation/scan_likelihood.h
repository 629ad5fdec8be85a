// The likelihood of one new scan under a learned map, for Monte-Carlo localisation: the
// thesis's mixture (Eq. 2.4, equal weights 1/k, isotropic σ) per beam end-point, over
// truncated neighbourhoods, with a uniform outlier floor.
//
// Each component is the Gaussian truncated at cutoff · σ and bent smoothly to zero there:
// with u = d²/2σ² and u_c = c²/2, K(u) ∝ e^(-u) - e^(-u_c)·(1 + u_c - u) for u <= u_c, the
// Gaussian minus its first-order Taylor expansion at the cutoff. K and its slope are zero at
// the cutoff, so the density is smooth (a plain cut jumps by 1 % of a peak, which no
// interpolation follows), and K is renormalised, so each component still integrates to one.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "samplemap/geometry/memory_budget.h"
#include "samplemap/geometry/point_grid.h"
#include "samplemap/types.h"

namespace samplemap {

struct ScanLikelihoodOptions {
    /// σ of each component, metres. Wider than a learning σ: a particle filter needs a
    /// likelihood that still tells particles apart a few centimetres off the true pose.
    double sigma = 0.20;
    /// Components reach cutoff · σ and no farther; beyond it a Gaussian is below
    /// e^(-cutoff²/2) of its peak (1.1 % at the default 3).
    double cutoff = 3.0;
    /// w in p(z) = (1 - w) · mixture(z) + w / A: the share of end-points explained by no map
    /// point (people, clutter, a changed door), at the density of a uniform spread over the
    /// map's area A (the floor applies everywhere; inside A, p integrates to one). It bounds
    /// what one stray beam can cost, so a single outlier cannot veto the right pose.
    double outlier_weight = 0.05;
    /// Spacing of a precomputed lattice of p, in units of σ, read by bilinear interpolation:
    /// a beam then costs four lookups and a logarithm instead of a neighbourhood sum. p is
    /// smooth (see the kernel above); at the default σ/4, ln p is off by 0.005 nats on average
    /// and 0.19 at worst, where p rises steeply at the edge of a dense wall (measured on intel
    /// by the tests; σ/8 gives 0.001 and 0.06 for four times the memory). 0 evaluates every
    /// end-point exactly.
    double lattice_step = 0.25;
    int threads = 0;  ///< building the lattice; 0 = all; the values do not depend on it

    // What the evaluation is made for: below a cutoff of 1 the kernel's normaliser cancels
    // numerically, above 10 every end-point visits thousands of components.
    static constexpr double kMinSigma = 1e-4, kMaxSigma = 1e3;
    static constexpr double kMinCutoff = 1, kMaxCutoff = 10;
    static constexpr double kMinLatticeStep = 0.01, kMaxLatticeStep = 2;

    /// Empty when the options are usable, else the first problem as "key: what is wrong".
    std::string problem() const;
};

/// Precomputes a bucket grid over the map points; evaluations are const and thread-safe.
class ScanLikelihood {
  public:
    static constexpr std::size_t kMaxLatticeNodes = std::size_t{1} << 25;  // 128 MB of floats
    static constexpr std::size_t kMaxLatticeTiles = std::size_t{1} << 22;  // 16 MB of index

    /// Throws std::invalid_argument when options.problem() is not empty. A lattice that would
    /// need more than kMaxLatticeTiles tiles over the bounding box (a stray point kilometres
    /// away), more than kMaxLatticeNodes stored nodes, or more bytes than `memory` allows is
    /// not built: such a map is evaluated exactly instead (what the lattice approximates),
    /// never on a coarser lattice.
    ScanLikelihood(const std::vector<Eigen::Vector2d>& map_points,
                   const ScanLikelihoodOptions& options, const MemoryBudget& memory = {});

    /// Σ_j ln p(robot_pose ⊕ z_j) over the end-points z_j, given in the robot's frame.
    /// An empty map carries no information and gives 0.
    double log_likelihood(const std::vector<Eigen::Vector2d>& end_points_in_robot_frame,
                          const Pose2& robot_pose) const;

    /// ln p(x) of one end-point x in the world frame: from the lattice when there is one.
    double log_density(const Eigen::Vector2d& x) const;
    /// ln p(x) summed over the truncated neighbourhood, never from the lattice.
    double exact_log_density(const Eigen::Vector2d& x) const;

    /// A: the map's bounding box grown by cutoff · σ on every side, m².
    double outlier_area() const { return area_; }
    /// Memory held by the lattice (0 without one).
    std::size_t lattice_bytes() const;
    /// Every byte the model holds: the object, its bucket grid over the map points and the
    /// lattice, what a localiser using this map keeps in memory besides the points themselves.
    std::size_t memory_bytes() const;
    bool has_lattice() const { return !tile_offset_.empty(); }

  private:
    ScanLikelihoodOptions options_;
    PointGrid grid_;
    double area_ = 1.0;
    double component_scale_ = 0.0;  ///< (1 - w) / (k · ∫K)
    double cut_ = 0.0;              ///< u_c = c²/2
    double exp_cut_ = 0.0;          ///< e^(-u_c)
    double outlier_density_ = 0.0;  ///< w / A

    double density(const Eigen::Vector2d& x) const;  ///< p(x), summed exactly

    /// p at the nodes origin + step · (i, j), 0 <= i < nx, 0 <= j < ny, kept in tiles of
    /// kTile × kTile nodes. Only tiles that reach within the cutoff of a map point are stored
    /// (in lattice_, tile after tile, row-major inside); every other node, and everything
    /// outside the lattice, is exactly the floor w / A. Both vectors are empty without a lattice.
    static constexpr int kTile = 8;
    static constexpr std::uint32_t kFloorTile = 0xffffffffu;
    std::vector<std::uint32_t> tile_offset_;  ///< per tile: its index in lattice_, or kFloorTile
    std::vector<float> lattice_;
    Eigen::Vector2d lattice_origin_ = Eigen::Vector2d::Zero();
    double lattice_step_ = 0.0;
    int nx_ = 0, ny_ = 0, tiles_x_ = 0;
    void build_lattice(const std::vector<Eigen::Vector2d>& map_points, const Eigen::Vector2d& lo,
                       const Eigen::Vector2d& hi, const MemoryBudget& memory);
    double node(int i, int j) const;
};

}  // namespace samplemap
