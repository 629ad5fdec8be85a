// Locating the real logs the tests read in place. Tests that need them skip, visibly, when the
// data is absent (GTEST_SKIP prints the reason).
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "samplemap/geometry/projection.h"
#include "samplemap/io/carmen_reader.h"

namespace samplemap::test {

/// Folder with carmen/*.log.gz: $SAMPLEMAP_DATA_DIR, or the one configured at build time.
inline std::string data_dir() {
    if (const char* env = std::getenv("SAMPLEMAP_DATA_DIR")) return env;
    return SAMPLEMAP_TEST_DATA_DIR;
}

/// Path of a shared CARMEN log, e.g. carmen_log("intel") -> .../carmen/intel-corrected.log.gz.
inline std::string carmen_log(const std::string& name) {
    return data_dir() + "/carmen/" + name + "-corrected.log.gz";
}

/// Path of a file installed by Debian's mrpt-common.
inline std::string mrpt_dataset(const std::string& file) {
    return "/usr/share/mrpt/datasets/" + file;
}

/// The samples of a shared CARMEN log (0 < d <= 10 m), read once per test process.
inline const std::vector<Eigen::Vector2d>& carmen_samples(const std::string& name) {
    static std::map<std::string, std::vector<Eigen::Vector2d>> cache;
    auto it = cache.find(name);
    if (it == cache.end())
        it = cache.emplace(name, project(read_carmen(carmen_log(name))).points).first;
    return it->second;
}

/// n points uniformly distributed over the square [lo, hi]², from `rng`.
inline std::vector<Eigen::Vector2d> uniform_points(std::mt19937& rng, std::size_t n, double lo,
                                                   double hi) {
    std::uniform_real_distribution<double> u(lo, hi);
    std::vector<Eigen::Vector2d> points(n);
    for (Eigen::Vector2d& p : points)
        p = {u(rng), u(rng)};
    return points;
}

/// points[offset], points[offset + step], ...: a deterministic subset spread over the log.
inline std::vector<Eigen::Vector2d> every_nth(const std::vector<Eigen::Vector2d>& points,
                                              std::size_t step, std::size_t offset = 0) {
    std::vector<Eigen::Vector2d> out;
    for (std::size_t i = offset; i < points.size(); i += step)
        out.push_back(points[i]);
    return out;
}

}  // namespace samplemap::test

/// Skips the current test with a message naming the missing file.
#define SAMPLEMAP_REQUIRE_FILE(path)                                                      \
    do {                                                                                  \
        if (!std::filesystem::exists(path)) GTEST_SKIP() << "data not found: " << (path); \
    } while (0)
