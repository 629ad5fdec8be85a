// A command's outputs through the command line: names too long for the file system, links
// that point nowhere yet, and two runs writing the same outputs at once.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

#include "cli_runner.h"
#include "synthetic_carmen.h"

namespace {

using samplemap::test::rawlog_reducer;
using samplemap::test::scratch_dir;
using samplemap::test::shell_quoted;
using samplemap::test::slurp;
using samplemap::test::write_file;
namespace fs = std::filesystem;

// Before any work, as an output error (exit 1) naming the output; never "the same file" (two
// names that cannot be resolved are not one file), never an internal error.
TEST(OutputsCli, ANameTooLongForTheFileSystemIsRefusedNamingTheOutput) {
    const std::string log = write_file("room.log", samplemap::test::room_log_text(0)).string();
    for (const std::size_t length : {250, 256}) {
        SCOPED_TRACE(length);
        const std::string stem = (scratch_dir() / std::string(length, 'n')).string();
        const auto run = rawlog_reducer("reduce " + shell_quoted(log) + " -o " +
                                        shell_quoted(stem) + " --export txt --quiet");
        EXPECT_EQ(run.exit_code, 1);
        EXPECT_EQ(run.err, "rawlog-reducer: error: " + stem +
                               ".samplemap: the name is longer than the file system allows (255 "
                               "bytes)\n");
    }
}

TEST(OutputsCli, ADanglingLinkAsOutputIsWrittenThrough) {
    const std::string log = write_file("room.log", samplemap::test::room_log_text(0)).string();
    const fs::path dir = scratch_dir();
    fs::create_directories(dir / "maps");
    const fs::path link = dir / "m.samplemap";
    fs::create_symlink(fs::path("maps") / "room.samplemap", link);
    const auto run = rawlog_reducer("reduce " + shell_quoted(log) + " -o " +
                                    shell_quoted(link.string()) + " --quiet");
    ASSERT_EQ(run.exit_code, 0) << run.err;
    EXPECT_TRUE(fs::is_symlink(fs::symlink_status(link)));
    EXPECT_TRUE(fs::is_regular_file(dir / "maps" / "room.samplemap"));
    EXPECT_EQ(rawlog_reducer("info " + shell_quoted(link.string())).exit_code, 0);
}

// Two runs of different seeds onto one -o: the map and its TXT always come from the same run.
TEST(OutputsCli, TwoRunsOntoTheSameOutputsNeverMixThem) {
    const std::string log = write_file("room.log", samplemap::test::room_log_text(0)).string();
    const fs::path dir = scratch_dir();
    const auto command = [&](int seed, const fs::path& stem) {
        return "'" + std::string(RAWLOG_REDUCER_EXE) + "' reduce " + shell_quoted(log) +
               " --reducer fps --size 300 --seed " + std::to_string(seed) + " -o " +
               shell_quoted(stem.string()) + " --export txt,ply --quiet >/dev/null 2>&1";
    };
    std::vector<std::pair<std::string, std::string>> alone;
    for (const int seed : {0, 1}) {
        const fs::path stem = dir / ("seed" + std::to_string(seed));
        ASSERT_EQ(std::system(command(seed, stem).c_str()), 0);
        alone.emplace_back(slurp(stem.string() + ".samplemap"), slurp(stem.string() + ".txt"));
    }
    ASSERT_NE(alone[0].second, alone[1].second);
    const fs::path shared = dir / "shared";
    for (int trial = 0; trial < 10; ++trial) {
        const std::string both = command(0, shared) + " & " + command(1, shared) + " & wait";
        ASSERT_EQ(std::system(both.c_str()), 0);
        const std::pair<std::string, std::string> now(slurp(shared.string() + ".samplemap"),
                                                      slurp(shared.string() + ".txt"));
        EXPECT_TRUE(now == alone[0] || now == alone[1]) << "trial " << trial;
    }
}

}  // namespace
