// Scratch files of the running test: its own folder, and files written into it or read whole.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace samplemap::test {

namespace fs = std::filesystem;

inline std::string slurp(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

/// A folder of this process's own under ::testing::TempDir(), made by mkdtemp: every checkout
/// and CI job on the machine shares TempDir(), and ctest runs each test in a process of its
/// own. Removed with everything in it when the process that made it exits (a child that
/// inherits it, such as a death test's, leaves it alone).
class ProcessScratch {
  public:
    ProcessScratch() : owner_(::getpid()) {
        std::string pattern = (fs::path(::testing::TempDir()) / "samplemap-test-XXXXXX").string();
        if (!::mkdtemp(pattern.data()))
            throw std::runtime_error("cannot make a scratch folder like " + pattern + ": " +
                                     std::strerror(errno));
        root_ = pattern;
    }
    ProcessScratch(const ProcessScratch&) = delete;
    ProcessScratch& operator=(const ProcessScratch&) = delete;
    ~ProcessScratch() {
        if (::getpid() != owner_) return;
        std::error_code ignored;  // nothing to report to at exit; the name is unique anyway
        fs::remove_all(root_, ignored);
    }
    const fs::path& root() const { return root_; }

  private:
    pid_t owner_;
    fs::path root_;
};

/// A folder of the running test's own, inside this process's scratch folder.
inline fs::path scratch_dir() {
    static const ProcessScratch scratch;
    const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = std::string(test->test_suite_name()) + "." + test->name();
    for (char& c : name)
        if (c == '/') c = '_';
    const fs::path dir = scratch.root() / name;
    fs::create_directories(dir);
    return dir;
}

inline fs::path write_file(const std::string& name, const std::string& bytes) {
    const fs::path path = scratch_dir() / name;
    std::ofstream(path, std::ios::binary) << bytes;
    return path;
}

}  // namespace samplemap::test
