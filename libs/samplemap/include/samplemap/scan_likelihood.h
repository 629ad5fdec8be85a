// The likelihood of one new scan under a learned map, for Monte-Carlo localisation: the
// thesis's mixture (Eq. 2.4, equal weights 1/k, isotropic σ) per beam end-point, over
// truncated neighbourhoods, with a uniform outlier floor.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "samplemap/point_grid.h"
#include "samplemap/types.h"

namespace samplemap {

struct ScanLikelihoodOptions {
    /// σ of each component, metres. Wider than a learning σ: a particle filter needs a
    /// likelihood that still tells particles apart a few centimetres off the true pose.
    double sigma = 0.20;
    /// Components farther than cutoff · σ from an end-point are dropped; each dropped term is
    /// below e^(-cutoff²/2) of a component's peak (1.1 % at the default 3).
    double cutoff = 3.0;
    /// w in p(z) = (1 - w) · mixture(z) + w / A: the share of end-points explained by no map
    /// point (people, clutter, a changed door), uniform over the map's area A. It bounds
    /// what one stray beam can cost, so a single outlier cannot veto the right pose.
    double outlier_weight = 0.05;
};

/// Precomputes a bucket grid over the map points; evaluations are const and thread-safe.
class ScanLikelihood {
  public:
    /// Throws std::invalid_argument for a non-positive σ or cutoff, or a weight outside (0, 1].
    ScanLikelihood(const std::vector<Eigen::Vector2d>& map_points,
                   const ScanLikelihoodOptions& options);

    /// Σ_j ln p(robot_pose ⊕ z_j) over the end-points z_j, given in the robot's frame.
    /// An empty map carries no information and gives 0.
    double log_likelihood(const std::vector<Eigen::Vector2d>& end_points_in_robot_frame,
                          const Pose2& robot_pose) const;

    /// ln p(x) of one end-point x in the world frame.
    double log_density(const Eigen::Vector2d& x) const;

    /// A: the map's bounding box grown by cutoff · σ on every side, m².
    double outlier_area() const { return area_; }

  private:
    ScanLikelihoodOptions options_;
    PointGrid grid_;
    double area_ = 1.0;
    double component_scale_ = 0.0;  ///< (1 - w) / (k · 2πσ²)
    double outlier_density_ = 0.0;  ///< w / A
};

}  // namespace samplemap
