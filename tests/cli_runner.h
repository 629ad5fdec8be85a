// Running the real rawlog-reducer binary from tests, and scratch files for its input.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <string>

namespace samplemap::test {

namespace fs = std::filesystem;

struct CliResult {
    int exit_code = -1;
    std::string out, err;
};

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

/// `text` as one word for the shell.
inline std::string shell_quoted(const std::string& text) {
    std::string out = "'";
    for (const char c : text)
        out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return out + "'";
}

/// rawlog-reducer's flag of a learning option key: "max_range" -> "--max-range".
inline std::string flag_of(const std::string& key) {
    std::string flag = "--" + key;
    for (char& c : flag)
        if (c == '_') c = '-';
    return flag;
}

/// Runs rawlog-reducer with `arguments`, which the caller shell-quotes; `shell_before` is run
/// by the same shell first, e.g. "ulimit -v 4000000; exec".
inline CliResult rawlog_reducer(const std::string& arguments,
                                const std::string& shell_before = "") {
    const fs::path dir = scratch_dir();
    const std::string command = shell_before + " '" + RAWLOG_REDUCER_EXE + "' " + arguments +
                                " >'" + (dir / "stdout").string() + "' 2>'" +
                                (dir / "stderr").string() + "'";
    const int status = std::system(command.c_str());
    CliResult run;
    // A signal (a crash) leaves exit_code at -1, which every test below rejects.
    if (WIFEXITED(status)) run.exit_code = WEXITSTATUS(status);
    run.out = slurp(dir / "stdout");
    run.err = slurp(dir / "stderr");
    return run;
}

/// The standard output of a --json run, parsed: one JSON document on one line. Anything else
/// fails the test (nlohmann::json::parse throws on text that is not exactly one document).
inline nlohmann::json parse_json(const std::string& out) {
    EXPECT_FALSE(out.empty()) << "no JSON on stdout";
    EXPECT_EQ(out.find('\n'), out.size() - 1) << "not one line of JSON:\n" << out;
    return nlohmann::json::parse(out);
}

inline fs::path write_file(const std::string& name, const std::string& bytes) {
    const fs::path path = scratch_dir() / name;
    std::ofstream(path, std::ios::binary) << bytes;
    return path;
}

}  // namespace samplemap::test
