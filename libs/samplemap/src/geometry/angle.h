// Headings compared and differenced: one wrap for every pose difference.
#pragma once

#include <cmath>

namespace samplemap {

/// `angle` (rad) wrapped to (−π, π].
inline double wrap_angle(double angle) {
    constexpr double kTwoPi = 2 * 3.14159265358979323846;
    const double a = std::remainder(angle, kTwoPi);
    return a <= -kTwoPi / 2 ? a + kTwoPi : a;
}

}  // namespace samplemap
