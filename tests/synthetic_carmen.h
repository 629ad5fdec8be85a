// CARMEN logs made by tests: FLASER lines of chosen ranges and poses.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

namespace samplemap::test {

/// A CARMEN FLASER line: beams spread over 180 degrees, the robot (and its odometry) at
/// (x, y, theta).
inline std::string flaser(const std::vector<double>& ranges, double x, double y, double theta = 0) {
    char pose[160];
    std::snprintf(pose, sizeof pose, "%.9f %.9f %.9f", x, y, theta);
    std::string line = "FLASER " + std::to_string(ranges.size());
    for (const double r : ranges)
        line += " " + std::to_string(r);
    return line + " " + pose + " " + pose + " 1.0 host 1.0\n";
}

/// A small room: `scans` scans of 181 beams, the walls 3 to 3.25 m from the robot's path, which
/// starts at (dx, 0).
inline std::string room_log_text(double dx, int scans = 20) {
    std::string text;
    for (int s = 0; s < scans; ++s) {
        std::vector<double> ranges;
        for (int b = 0; b <= 180; ++b)
            ranges.push_back(3.0 + 0.005 * ((b * 7 + s * 3) % 50));
        text += flaser(ranges, dx + 0.2 * s, 0.0, 0.01 * s);
    }
    return text;
}

}  // namespace samplemap::test
