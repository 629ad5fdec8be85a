// Maps and logs built here to break the readers, through every command that reads them: one
// error line naming the file and exit 1, or a correct result, never an internal error, an
// infinite figure or text a file supplies printed raw.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "cli_runner.h"
#include "io/gzip.h"
#include "samplemap/io/file_reader.h"
#include "samplemap/io/map_file.h"

namespace {

using samplemap::test::CliResult;
using samplemap::test::rawlog_reducer;
using samplemap::test::scratch_dir;
using samplemap::test::shell_quoted;
using samplemap::test::write_file;

/// A small CARMEN log of a room: 20 scans of 181 beams at 1 to 4 m, PARAM's maximum at 80 m.
std::string room_log() {
    std::ostringstream log;
    log << "PARAM robot_front_laser_max 80 h 0\n";
    for (int s = 0; s < 20; ++s) {
        log << "FLASER 181";
        for (int b = 0; b < 181; ++b)
            log << ' ' << 1.0 + 3.0 * std::abs(std::sin(0.05 * b + 0.1 * s));
        const double x = 0.1 * s;
        log << ' ' << x << " 0 0 " << x << " 0 0 " << s << " h " << s << '\n';
    }
    return log.str();
}

std::string room_path() {
    return write_file("room.log", room_log()).string();
}

samplemap::StoredMap map_of(std::vector<Eigen::Vector2d> points, const std::string& name) {
    samplemap::StoredMap map;
    map.points = std::move(points);
    map.input = {name, 3620};
    return map;
}

/// Writes `map` as a .samplemap without the readers' checks (the writer trusts its caller).
std::string samplemap_file(const std::string& file, const samplemap::StoredMap& map) {
    return write_file(file, samplemap::map_file_bytes(map)).string();
}

void expect_one_error_line(const CliResult& run, const std::string& command,
                           const std::string& what) {
    EXPECT_EQ(run.exit_code, 1) << command << "\n" << run.err;
    EXPECT_EQ(run.err.find("rawlog-reducer: error: "), 0u) << command << "\n" << run.err;
    EXPECT_EQ(run.err.find('\n'), run.err.size() - 1) << command << "\n" << run.err;
    EXPECT_NE(run.err.find(what), std::string::npos) << command << "\n" << run.err;
    EXPECT_EQ(run.out.find("inf"), std::string::npos) << command << "\n" << run.out;
}

TEST(HostileMaps, PointsBeyondTheCoordinateBoundAreRefusedOnLoadByEveryCommand) {
    const std::string log = shell_quoted(room_path());
    const std::string out = (scratch_dir() / "far_out").string();
    const std::vector<Eigen::Vector2d> far = {{1, 2}, {1.7e308, -1.7e308}};
    const std::vector<std::string> maps = {
        samplemap_file("far.samplemap", map_of(far, "room.log")),
        samplemap_file("huge.samplemap", map_of({{1, 2}, {1e300, 0}}, "room.log")),
        write_file("far.ply",
                   "ply\nformat ascii 1.0\nelement vertex 2\nproperty double x\n"
                   "property double y\nend_header\n1 2\n1e300 1e300\n")
            .string(),
        write_file("far.pcd",
                   "FIELDS x y\nSIZE 8 8\nTYPE F F\nPOINTS 2\nDATA ascii\n1 2\n-1.7e308 0\n")
            .string(),
        write_file("far.txt", "1 2\n1000000.001 0\n").string()};
    for (const std::string& map : maps) {
        std::vector<std::string> commands = {"evaluate " + log + " " + shell_quoted(map)};
        if (map.find(".samplemap") != std::string::npos) {  // what info and memory read
            commands.push_back("info " + shell_quoted(map));
            commands.push_back("memory " + log + " --resolutions 0.5 --maps " + shell_quoted(map) +
                               " --out " + shell_quoted(out));
        }
        for (const std::string& command : commands) {
            const CliResult run = rawlog_reducer(command);
            expect_one_error_line(run, command, "lies more than 1e6 m from the origin");
            EXPECT_NE(run.err.find(std::filesystem::path(map).filename().string()),
                      std::string::npos)
                << run.err;
            EXPECT_FALSE(std::filesystem::exists(out)) << command;
        }
    }
    // At the bound itself a map loads, and every figure is finite.
    const std::string edge =
        samplemap_file("edge.samplemap", map_of({{1, 2}, {1e6, -1e6}}, "room.log"));
    for (const std::string& command :
         {"info " + shell_quoted(edge), "evaluate " + log + " " + shell_quoted(edge)}) {
        const CliResult run = rawlog_reducer(command);
        EXPECT_EQ(run.exit_code, 0) << command << "\n" << run.err;
        EXPECT_EQ(run.out.find("inf"), std::string::npos) << run.out;
        EXPECT_EQ(run.out.find("nan"), std::string::npos) << run.out;
    }
}

TEST(HostileMaps, TextAFileSuppliesIsPrintedEscaped) {
    // A recorded input name that would end the line, colour the terminal and forge an error.
    const std::string forged = "a.log\n\x1b[31mrawlog-reducer: error: forged\x1b[0m\r";
    const std::string map = samplemap_file("forged.samplemap", map_of({{1, 2}, {2, 1}}, forged));
    const std::string escaped = "a.log\\x0a\\x1b[31mrawlog-reducer: error: forged\\x1b[0m\\x0d";
    const CliResult info = rawlog_reducer("info " + shell_quoted(map));
    ASSERT_EQ(info.exit_code, 0) << info.err;
    EXPECT_NE(info.out.find("learned from     " + escaped + " (3620 samples)"), std::string::npos)
        << info.out;
    const CliResult evaluate =
        rawlog_reducer("evaluate " + shell_quoted(room_path()) + " " + shell_quoted(map));
    ASSERT_EQ(evaluate.exit_code, 0) << evaluate.err;
    // The warning that the map was learned from other data: one line, the name escaped.
    EXPECT_NE(evaluate.err.find("was learned from " + escaped), std::string::npos) << evaluate.err;
    EXPECT_EQ(evaluate.err.find('\n'), evaluate.err.size() - 1) << evaluate.err;
    for (const CliResult* run : {&info, &evaluate}) {
        EXPECT_EQ(run->out.find('\x1b'), std::string::npos) << run->out;
        EXPECT_EQ(run->err.find('\x1b'), std::string::npos) << run->err;
        // No line of either stream starts with the forged text.
        EXPECT_EQ(run->err.find("\nrawlog-reducer: error: forged"), std::string::npos) << run->err;
        EXPECT_EQ(run->out.find("\nrawlog-reducer"), std::string::npos) << run->out;
    }
}

TEST(HostileMaps, ADamagedMapIsNamedAsOneByInfoAndEvaluate) {
    const std::string file = samplemap::map_file_bytes(map_of({{1, 2}, {2, 1}}, "room.log"));
    const std::string framed = samplemap::read_input_file(write_file("plain.gz", file).string());
    std::string flipped = framed;
    flipped[5] ^= 0x20;  // a letter of the class name changes case
    const std::string map =
        write_file("flipped.samplemap", samplemap::gzip_compress(flipped)).string();
    for (const std::string& command :
         {"info " + shell_quoted(map),
          "evaluate " + shell_quoted(room_path()) + " " + shell_quoted(map)})
        expect_one_error_line(rawlog_reducer(command), command,
                              "flipped.samplemap: corrupt .samplemap: unknown class");
    // Bytes after the gzip stream: zero padding is not data, anything else is refused.
    const std::string padded =
        write_file("padded.samplemap", file + std::string(100, '\0')).string();
    EXPECT_EQ(rawlog_reducer("info " + shell_quoted(padded)).exit_code, 0);
    const std::string junk = write_file("junk.samplemap", file + "junk").string();
    expect_one_error_line(rawlog_reducer("info " + shell_quoted(junk)), "info junk",
                          "bytes after the end of the gzip data");
}

TEST(HostileMaps, ALogOfNoReturnsIsNamedAndAByteOrderMarkIsRead) {
    const std::string no_returns = write_file("no_returns.log",
                                              "FLASER 3 50 50 50 0 0 0 0 0 0 0 h 0\n"
                                              "FLASER 3 50 50 50 1 0 0 1 0 0 1 h 1\n")
                                       .string();
    expect_one_error_line(rawlog_reducer("info " + shell_quoted(no_returns)), "info",
                          "no_returns.log: no samples: every reading is the no-return value 50 m");
    const std::string marked = write_file("bom.log", "\xEF\xBB\xBF" + room_log()).string();
    const CliResult run = rawlog_reducer("info --json " + shell_quoted(marked));
    ASSERT_EQ(run.exit_code, 0) << run.err;
    EXPECT_EQ(samplemap::test::parse_json(run.out)["scans"], 20);
}

}  // namespace
