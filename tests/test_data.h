// Locating the real logs the tests read in place. A test whose data or program is missing fails,
// naming it, so that a passing suite has run every test; SAMPLEMAP_ALLOW_MISSING_DATA=1 in the
// environment makes it skip instead, visibly (GTEST_SKIP prints the reason).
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

/// Whether a test whose data or program is missing may skip: SAMPLEMAP_ALLOW_MISSING_DATA=1.
inline bool missing_data_may_skip() {
    const char* allow = std::getenv("SAMPLEMAP_ALLOW_MISSING_DATA");
    return allow && std::string(allow) == "1";
}

/// Path of a shared CARMEN log, e.g. carmen_log("intel") -> .../carmen/intel-corrected.log.gz.
inline std::string carmen_log(const std::string& name) {
    return data_dir() + "/carmen/" + name + "-corrected.log.gz";
}

/// Path of a raw CARMEN log as recorded, e.g. raw_log("intel") -> .../radish-raw/intel.clf.bz2.
inline std::string raw_log(const std::string& name) {
    return data_dir() + "/radish-raw/" + name + ".clf.bz2";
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

/// Unless `present`, ends the current test (or its SetUp) as a failure whose message streams
/// `missing`, or as a skip when missing data may skip.
#define SAMPLEMAP_REQUIRE(present, missing)                                         \
    do {                                                                            \
        if (!(present)) {                                                           \
            if (samplemap::test::missing_data_may_skip()) GTEST_SKIP() << missing;  \
            FAIL() << missing << " (SAMPLEMAP_ALLOW_MISSING_DATA=1 skips instead)"; \
        }                                                                           \
    } while (0)

/// Requires the data file `path`.
#define SAMPLEMAP_REQUIRE_FILE(path) \
    SAMPLEMAP_REQUIRE(std::filesystem::exists(path), "data not found: " << (path))
