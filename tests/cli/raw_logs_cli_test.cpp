// Raw CARMEN logs through the command line: bzip2, gzip and plain read alike, raw odometry
// refused unless accepted, the consistency figure and its warning, --save-poses.
#include <gtest/gtest.h>

#include <cmath>

#include "cli_runner.h"
#include "evaluation/scan_consistency.h"
#include "io/gzip.h"
#include "raw_logs.h"
#include "samplemap/io/file_reader.h"
#include "samplemap/io/log_reader.h"
#include "samplemap/mrpt/log_reader.h"
#include "test_data.h"

namespace {

namespace fs = std::filesystem;
using samplemap::test::CliResult;
using samplemap::test::parse_json;
using samplemap::test::rawlog_reducer;
using samplemap::test::scratch_dir;
using samplemap::test::slurp;
using samplemap::test::write_file;

constexpr double kPi = 3.14159265358979323846;

std::string quoted(const fs::path& path) {
    return samplemap::test::shell_quoted(path.string());
}

void expect_one_error_line(const CliResult& run, const std::string& what) {
    samplemap::test::expect_error_line(run, 1, what);
}

TEST(RawLogsCli, InfoReadsEveryRawLogPlainGzippedAndBzip2) {
    for (const samplemap::test::RawLogPair& pair : samplemap::test::raw_log_pairs()) {
        const fs::path bz2 = samplemap::test::raw_log(pair.raw);
        SAMPLEMAP_REQUIRE_FILE(bz2);
        const std::string text = samplemap::read_input_file(bz2.string());
        const fs::path plain = write_file(pair.raw + ".clf", text);
        const fs::path gz = write_file(pair.raw + ".clf.gz", samplemap::gzip_compress(text));
        for (const fs::path& path : {bz2, plain, gz}) {
            const CliResult run =
                rawlog_reducer("info " + quoted(path) + " --accept-odometry --json");
            ASSERT_EQ(run.exit_code, 0) << path << run.err;
            const auto json = parse_json(run.out);
            EXPECT_EQ(json["scans"], pair.raw_scans) << path;
            EXPECT_EQ(json["scans_with_odometry"], pair.raw_scans) << path;
            EXPECT_EQ(json["poses"], "raw odometry (accepted)") << path;
            EXPECT_EQ(json["consistency"]["looks_unaligned"], true) << path;
            EXPECT_NE(run.err.find("looks like raw odometry: try --align slam"), std::string::npos)
                << run.err;
        }
    }
}

TEST(RawLogsCli, RawOdometryIsRefusedUnlessAcceptedOrAligned) {
    const fs::path csail = samplemap::test::raw_log("mit-csail");
    SAMPLEMAP_REQUIRE_FILE(csail);
    expect_one_error_line(rawlog_reducer("info " + quoted(csail)), "--align icp");
    const fs::path out = scratch_dir() / "csail";
    const CliResult reduce = rawlog_reducer("reduce " + quoted(csail) + " -o " + quoted(out));
    expect_one_error_line(reduce, "--accept-odometry");
    EXPECT_FALSE(fs::exists(out.string() + ".samplemap"));
}

TEST(RawLogsCli, CorrectedLogsStayAlignedWithoutAWarning) {
    for (const std::string& name : samplemap::test::corrected_logs()) {
        const std::string path = samplemap::test::carmen_log(name);
        SAMPLEMAP_REQUIRE_FILE(path);
        const CliResult run = rawlog_reducer("info " + samplemap::test::shell_quoted(path));
        ASSERT_EQ(run.exit_code, 0) << run.err;
        EXPECT_TRUE(run.err.empty()) << run.err;
        EXPECT_NE(run.out.find("poses            as given (aligned)"), std::string::npos)
            << run.out;
        EXPECT_NE(run.out.find("odometry         0 of "), std::string::npos) << run.out;
    }
    // ACES's first 300 corrected scans: few places revisited yet, so the share is low; the log
    // states aligned poses, so it is described, not called raw odometry.
    const std::string aces = samplemap::test::carmen_log("aces");
    SAMPLEMAP_REQUIRE_FILE(aces);
    const CliResult cut = rawlog_reducer("info /dev/stdin --json --quiet",
                                         "zcat " + samplemap::test::shell_quoted(aces) +
                                             " | grep -E '^(FLASER|PARAM)' | head -300 |");
    ASSERT_EQ(cut.exit_code, 0) << cut.err;
    const auto json = parse_json(cut.out);
    EXPECT_LT(json["consistency"]["share"].get<double>(), samplemap::kUnalignedShare) << cut.out;
    EXPECT_EQ(json["consistency"]["looks_unaligned"], false) << cut.out;
    EXPECT_TRUE(cut.err.empty()) << cut.err;
}

TEST(RawLogsCli, Bzip2BombsAndTruncatedFilesAreOneLineErrors) {
    const fs::path bomb =
        write_file("bomb.clf.bz2", samplemap::test::bzip2_compress(std::string(8 << 20, 'a')));
    expect_one_error_line(rawlog_reducer("info " + quoted(bomb) + " --max-input-mb 1"),
                          "bzip2 data decompresses to larger than the input limit of 1 MiB");
    const CliResult piped =
        rawlog_reducer("info /dev/stdin --max-input-mb 1", "cat " + quoted(bomb) + " |");
    expect_one_error_line(piped, "bzip2 data decompresses to larger than the input limit");
    const fs::path aces = samplemap::test::raw_log("aces");
    SAMPLEMAP_REQUIRE_FILE(aces);
    const std::string bytes = slurp(aces);
    const fs::path cut = write_file("cut.clf.bz2", bytes.substr(0, bytes.size() - 1000));
    expect_one_error_line(rawlog_reducer("info " + quoted(cut) + " --accept-odometry"),
                          cut.string() + ": truncated bzip2 file");
}

void expect_poses_of(const fs::path& tum, const samplemap::ScanLog& log) {
    const auto lines = samplemap::test::tum_lines(slurp(tum));
    ASSERT_EQ(lines.size(), log.scans.size());
    for (std::size_t k = 0; k < lines.size(); ++k) {
        const samplemap::Scan& scan = log.scans[k];
        ASSERT_EQ(lines[k].size(), 8u);
        EXPECT_EQ(lines[k][0], *scan.time);
        EXPECT_EQ(lines[k][1], scan.robot_pose.x);
        EXPECT_EQ(lines[k][2], scan.robot_pose.y);
        EXPECT_EQ(lines[k][3], 0.0);
        const double theta = 2 * std::atan2(lines[k][6], lines[k][7]);
        EXPECT_NEAR(std::remainder(theta - scan.robot_pose.theta, 2 * kPi), 0.0, 1e-12);
    }
}

TEST(RawLogsCli, SavePosesWritesTheLogsPosesAsATumTrajectory) {
    const std::string aces = samplemap::test::carmen_log("aces");
    const fs::path csail = samplemap::test::raw_log("mit-csail");
    SAMPLEMAP_REQUIRE_FILE(aces);
    SAMPLEMAP_REQUIRE_FILE(csail);
    const fs::path poses = scratch_dir() / "aces-poses.txt";
    const CliResult run = rawlog_reducer("reduce " + samplemap::test::shell_quoted(aces) +
                                         " --reducer gbs --resolution 0.2 --save-poses " +
                                         quoted(poses) + " -o " + quoted(scratch_dir() / "aces"));
    ASSERT_EQ(run.exit_code, 0) << run.err;
    EXPECT_NE(run.out.find("wrote " + poses.string()), std::string::npos) << run.out;
    expect_poses_of(poses, samplemap::read_log(aces));

    const fs::path raw_poses = scratch_dir() / "csail-poses.txt";
    const CliResult raw =
        rawlog_reducer("reduce " + quoted(csail) +
                       " --accept-odometry --reducer gbs --resolution 0.2 "
                       "--save-poses " +
                       quoted(raw_poses) + " -o " + quoted(scratch_dir() / "csail"));
    ASSERT_EQ(raw.exit_code, 0) << raw.err;
    samplemap::LogReadOptions accept;
    accept.accept_odometry = true;
    expect_poses_of(raw_poses, samplemap::read_log(csail.string(), accept));
    EXPECT_NE(raw.err.find("looks like raw odometry"), std::string::npos) << raw.err;
}

// With --align icp the poses written are the aligned ones, those --save-aligned stores; a rawlog
// states no times, so each line is stamped by the scan's position.
TEST(RawLogsCli, SavePosesWritesTheAlignedPoses) {
    const std::string rawlog = samplemap::test::mrpt_dataset("localization_demo.rawlog");
    SAMPLEMAP_REQUIRE_FILE(rawlog);
    const fs::path poses = scratch_dir() / "demo-poses.txt";
    const fs::path aligned = scratch_dir() / "demo.simplemap";
    const CliResult run =
        rawlog_reducer("reduce " + samplemap::test::shell_quoted(rawlog) +
                       " --align icp --save-aligned " + quoted(aligned) + " --save-poses " +
                       quoted(poses) + " -o " + quoted(scratch_dir() / "demo"));
    ASSERT_EQ(run.exit_code, 0) << run.err;
    const samplemap::ScanLog log = samplemap::mrpt_adapter::read_log(aligned.string());
    const auto lines = samplemap::test::tum_lines(slurp(poses));
    ASSERT_EQ(lines.size(), log.scans.size());
    ASSERT_GT(lines.size(), 1u);
    for (std::size_t k = 0; k < lines.size(); ++k) {
        ASSERT_EQ(lines[k].size(), 8u);
        EXPECT_EQ(lines[k][0], static_cast<double>(k));
        EXPECT_NEAR(lines[k][1], log.scans[k].robot_pose.x, 1e-9);
        EXPECT_NEAR(lines[k][2], log.scans[k].robot_pose.y, 1e-9);
        const double theta = 2 * std::atan2(lines[k][6], lines[k][7]);
        EXPECT_NEAR(std::remainder(theta - log.scans[k].robot_pose.theta, 2 * kPi), 0.0, 1e-9);
    }
}

TEST(RawLogsCli, SavePosesGoesWithTheOtherOutputsOrNotAtAll) {
    const std::string aces = samplemap::test::carmen_log("aces");
    SAMPLEMAP_REQUIRE_FILE(aces);
    const fs::path map = scratch_dir() / "map";
    const CliResult onto_input =
        rawlog_reducer("reduce " + samplemap::test::shell_quoted(aces) + " --save-poses " +
                       samplemap::test::shell_quoted(aces) + " -o " + quoted(map));
    EXPECT_EQ(onto_input.exit_code, 2) << onto_input.err;
    EXPECT_FALSE(fs::exists(map.string() + ".samplemap"));
    // A destination that cannot be written (a folder) leaves no map either.
    const fs::path folder = scratch_dir() / "folder";
    fs::create_directories(folder);
    const CliResult refused = rawlog_reducer("reduce " + samplemap::test::shell_quoted(aces) +
                                             " --reducer gbs --resolution 0.2 --save-poses " +
                                             quoted(folder) + " -o " + quoted(map));
    EXPECT_NE(refused.exit_code, 0);
    EXPECT_FALSE(fs::exists(map.string() + ".samplemap"));
}

}  // namespace
