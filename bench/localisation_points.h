// The points of a map pf-localization saved ("x y" per line, map_*_points.txt), for the tools
// of bench/localisation_experiment that rebuild that map's likelihood model.
#pragma once

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace samplemap::bench {

/// Every line that starts with two numbers gives a point; throws std::runtime_error when the
/// file cannot be read.
inline std::vector<Eigen::Vector2d> read_saved_points(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw std::runtime_error("cannot read " + path);
    std::vector<Eigen::Vector2d> points;
    std::string line;
    while (std::getline(in, line)) {
        std::istringstream fields(line);
        double x, y;
        if (fields >> x >> y) points.emplace_back(x, y);
    }
    return points;
}

}  // namespace samplemap::bench
