// Running the real rawlog-reducer binary from tests (command-line tests only: the unit tests'
// program is built without RAWLOG_REDUCER_EXE).
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <nlohmann/json.hpp>
#include <string>

#include "scratch_files.h"

namespace samplemap::test {

struct CliResult {
    int exit_code = -1;
    std::string out, err;
};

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

/// A refused run: exit status `exit_code`, nothing on stdout, one line on stderr holding `what`.
inline void expect_error_line(const CliResult& run, int exit_code, const std::string& what) {
    EXPECT_EQ(run.exit_code, exit_code) << run.err;
    EXPECT_TRUE(run.out.empty()) << run.out;
    EXPECT_EQ(run.err.find('\n'), run.err.size() - 1) << "not one line:\n" << run.err;
    EXPECT_NE(run.err.find(what), std::string::npos) << run.err;
}

/// The standard output of a --json run, parsed: one JSON document on one line. Anything else
/// fails the test (nlohmann::json::parse throws on text that is not exactly one document).
inline nlohmann::json parse_json(const std::string& out) {
    EXPECT_FALSE(out.empty()) << "no JSON on stdout";
    EXPECT_EQ(out.find('\n'), out.size() - 1) << "not one line of JSON:\n" << out;
    return nlohmann::json::parse(out);
}

}  // namespace samplemap::test
