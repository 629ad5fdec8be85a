// Simulated wheel odometry (the localisation experiment, the alignment tests): the true motion
// between two aligned poses, corrupted as a differential-drive robot's odometry is, following the
// odometry motion model of Thrun, Burgard and Fox, Probabilistic Robotics (2005), Sec. 5.4, with
// the standard deviations linear in the motion (the form MRPT's CActionRobotMovement2D uses).
//
// The step from pose a to pose b is decomposed, in a's frame, as a turn rot1 towards the
// destination, a straight line trans, and a turn rot2 to the final heading:
//
//     (dx, dy, dθ) = a ⊖ b,  trans = √(dx² + dy²),
//     rot1 = atan2(dy, dx), or 0 when trans < t_min,
//     rot2 = wrap(dθ − rot1).
//
// Each part gets independent zero-mean Gaussian noise with standard deviation
//
//     σ_rot1  = α1·|rot1|′ + α2·trans
//     σ_trans = α3·trans   + α4·(|rot1|′ + |rot2|′)
//     σ_rot2  = α1·|rot2|′ + α2·trans
//
// where |r|′ = min(|r|, π − |r|), and the noisy step is (trans′ cos rot1′, trans′ sin rot1′,
// rot1′ + rot2′). Two refinements over the book, both for steps that are not driving: the
// fold (as in ROS's amcl) keeps a step backwards from being charged as a half turn, and
// t_min (amcl: 1 cm; here 5 cm) treats short steps as turns on the spot. The poses are the
// laser's, which is off the robot's turning axis (a turn on the spot moves it sideways); the
// decomposition would read a short sideways step as a quarter turn, a drive and a quarter turn
// back, with the rotation noise of both quarter turns.
#pragma once

#include <algorithm>
#include <cmath>
#include <random>

#include "samplemap/types.h"

namespace samplemap {

struct OdometryNoise {
    double rot_per_rot = 0.05;      ///< α1, rad/rad: 2.9° per radian turned
    double rot_per_trans = 0.035;   ///< α2, rad/m: 2° per metre driven
    double trans_per_trans = 0.08;  ///< α3, m/m: 8 % of the distance
    double trans_per_rot = 0.01;    ///< α4, m/rad: 1 cm per radian turned
    double min_trans = 0.05;        ///< t_min, m: shorter steps are turns on the spot
};

inline double wrap_angle(double angle) {
    constexpr double kPi = 3.14159265358979323846;
    return std::remainder(angle, 2.0 * kPi);
}

/// The step from `from` to `to` as the odometry would report it, one draw of the model above.
template <class Random>
Pose2 noisy_step(const Pose2& from, const Pose2& to, const OdometryNoise& noise, Random& random) {
    constexpr double kPi = 3.14159265358979323846;
    const Pose2 step = compose(inverse(from), to);
    const double trans = std::hypot(step.x, step.y);
    const double rot1 = trans < noise.min_trans ? 0.0 : std::atan2(step.y, step.x);
    const double rot2 = wrap_angle(step.theta - rot1);
    const auto folded = [&](double r) { return std::min(std::abs(r), kPi - std::abs(r)); };
    std::normal_distribution<double> gauss(0.0, 1.0);
    const double noisy_rot1 =
        rot1 + (noise.rot_per_rot * folded(rot1) + noise.rot_per_trans * trans) * gauss(random);
    const double noisy_trans = trans + (noise.trans_per_trans * trans +
                                        noise.trans_per_rot * (folded(rot1) + folded(rot2))) *
                                           gauss(random);
    const double noisy_rot2 =
        rot2 + (noise.rot_per_rot * folded(rot2) + noise.rot_per_trans * trans) * gauss(random);
    return {noisy_trans * std::cos(noisy_rot1), noisy_trans * std::sin(noisy_rot1),
            wrap_angle(noisy_rot1 + noisy_rot2)};
}

}  // namespace samplemap
