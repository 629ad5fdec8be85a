// Locating the real logs the tests read in place. Tests that need them skip, visibly, when the
// data is absent (GTEST_SKIP prints the reason).
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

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

}  // namespace samplemap::test

/// Skips the current test with a message naming the missing file.
#define SAMPLEMAP_REQUIRE_FILE(path)                                                      \
    do {                                                                                  \
        if (!std::filesystem::exists(path)) GTEST_SKIP() << "data not found: " << (path); \
    } while (0)
