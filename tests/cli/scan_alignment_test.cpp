// --align icp: odometry logs aligned by MRPT's CMetricMapBuilderICP before learning, on a
// noisy-odometry rawlog of intel (whose true poses are known) and on MRPT's localization_demo.
#include <gtest/gtest.h>

#include <mrpt/io/CFileOutputStream.h>
#include <mrpt/serialization/CArchive.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "cli_runner.h"
#include "mrpt/odometry_rawlog.h"
#include "samplemap/evaluation/dataset_stats.h"
#include "samplemap/geometry/projection.h"
#include "samplemap/io/carmen_reader.h"
#include "samplemap/mrpt/log_reader.h"
#include "samplemap/mrpt/scan_alignment.h"
#include "test_data.h"

namespace {

using samplemap::Pose2;
using samplemap::Scan;
using namespace samplemap::test;

struct PoseError {
    double mean_translation = 0.0, max_translation = 0.0;  // metres
    double mean_heading = 0.0, max_heading = 0.0;          // degrees
};

PoseError pose_error(const std::vector<Pose2>& poses, const std::vector<Pose2>& truth) {
    PoseError e;
    for (std::size_t i = 0; i < poses.size(); ++i) {
        const double t = std::hypot(poses[i].x - truth[i].x, poses[i].y - truth[i].y);
        const double h =
            std::abs(samplemap::wrap_angle(poses[i].theta - truth[i].theta)) * 180.0 / M_PI;
        e.mean_translation += t / static_cast<double>(poses.size());
        e.mean_heading += h / static_cast<double>(poses.size());
        e.max_translation = std::max(e.max_translation, t);
        e.max_heading = std::max(e.max_heading, h);
    }
    return e;
}

// The occupied area of a log's samples on 5 cm cells, as `info` computes it.
double occupied_area(const samplemap::ScanLog& log) {
    return samplemap::dataset_stats(log, samplemap::project(log)).occupied_area();
}

// A rawlog's dead reckoning starts at the origin; the true poses at the first true pose.
samplemap::ScanLog anchored_at(samplemap::ScanLog log, const Pose2& start) {
    for (Scan& scan : log.scans)
        scan.robot_pose = samplemap::compose(start, scan.robot_pose);
    return log;
}

std::vector<Pose2> robot_poses(const samplemap::ScanLog& log) {
    std::vector<Pose2> poses;
    for (const Scan& scan : log.scans)
        poses.push_back(scan.robot_pose);
    return poses;
}

// All of intel (910 scans): a noisy-odometry rawlog made from the corrected poses, aligned by
// the app, its map's area against the corrected log's.
TEST(Align, NoisyIntelRawlogGivesTheCorrectedArea) {
    const std::string intel = carmen_log("intel");
    SAMPLEMAP_REQUIRE_FILE(intel);
    const samplemap::ScanLog corrected = samplemap::read_carmen(intel);
    const fs::path dir = scratch_dir();
    const std::string noisy = (dir / "noisy.rawlog").string();
    std::vector<samplemap::mrpt_adapter::OdometryEntry> entries;
    {
        std::vector<const Scan*> scans;
        for (const Scan& scan : corrected.scans)
            scans.push_back(&scan);
        mrpt::io::CFileOutputStream out(noisy);
        auto archive = mrpt::serialization::archiveFrom(out);
        entries = samplemap::mrpt_adapter::write_odometry_rawlog(archive, scans, {});
    }
    const std::string aligned_path = (dir / "aligned.simplemap").string();
    const CliResult run = rawlog_reducer(
        "reduce " + shell_quoted(noisy) + " --align icp --resolution 0.2 --save-aligned " +
        shell_quoted(aligned_path) + " -o " + shell_quoted((dir / "map.samplemap").string()) +
        " --json --quiet");
    ASSERT_EQ(run.exit_code, 0) << run.err;

    samplemap::mrpt_adapter::ReadOptions accept;
    accept.accept_odometry = true;
    const Pose2 start = corrected.scans.front().robot_pose;
    const samplemap::ScanLog odometry =
        anchored_at(samplemap::mrpt_adapter::read_log(noisy, accept), start);
    const samplemap::ScanLog aligned =
        anchored_at(samplemap::mrpt_adapter::read_log(aligned_path), start);
    ASSERT_EQ(aligned.scans.size(), corrected.scans.size());
    const double truth_area = occupied_area(corrected);
    const double odometry_area = occupied_area(odometry);
    const double aligned_area = occupied_area(aligned);
    const std::vector<Pose2> truth = robot_poses(corrected);
    const PoseError odometry_error = pose_error(robot_poses(odometry), truth);
    const PoseError aligned_error = pose_error(robot_poses(aligned), truth);
    std::printf(
        "intel, %zu scans: occupied area (5 cm cells) corrected %.2f m^2, odometry %.2f m^2, "
        "aligned %.2f m^2 (ratio %.3f)\n",
        truth.size(), truth_area, odometry_area, aligned_area, aligned_area / truth_area);
    for (const auto& [name, e] :
         {std::pair{"odometry", odometry_error}, std::pair{"aligned", aligned_error}})
        std::printf(
            "%s pose error: translation mean %.3f m, max %.3f m; heading mean %.2f deg, max "
            "%.2f deg\n",
            name, e.mean_translation, e.max_translation, e.mean_heading, e.max_heading);

    EXPECT_NEAR(aligned_area / truth_area, 1.0, 0.10);
    // The noise must matter, or the bound above shows nothing.
    EXPECT_GT(odometry_area / truth_area, 1.5);
    EXPECT_LT(aligned_error.mean_translation, 0.1 * odometry_error.mean_translation);
    // The rawlog's entries are the true poses and their dead reckoning, as read back.
    ASSERT_EQ(entries.size(), truth.size());
    EXPECT_NEAR(entries.back().dead_reckoning.x, odometry.scans.back().robot_pose.x, 1e-3);
}

TEST(Align, LocalizationDemoKeepsEveryScan) {
    const std::string path = mrpt_dataset("localization_demo.rawlog");
    SAMPLEMAP_REQUIRE_FILE(path);
    samplemap::mrpt_adapter::ReadOptions odometry;
    odometry.accept_odometry = true;
    const std::size_t scans = samplemap::mrpt_adapter::read_log(path, odometry).scans.size();
    EXPECT_EQ(scans, 37u);  // MRPT's dataset: 37 action/sensory-frame pairs, one scan each

    const fs::path dir = scratch_dir();
    const std::string aligned = (dir / "aligned.simplemap").string();
    const CliResult run = rawlog_reducer(
        "reduce " + shell_quoted(path) + " --align icp --save-aligned " + shell_quoted(aligned) +
        " -o " + shell_quoted((dir / "map.samplemap").string()) + " --json --quiet");
    ASSERT_EQ(run.exit_code, 0) << run.err;
    const auto report = parse_json(run.out);
    EXPECT_EQ(report.at("samples"),
              samplemap::project(samplemap::mrpt_adapter::read_log(path, odometry)).size());
    EXPECT_EQ(report.at("aligned").at("method"), "icp");
    EXPECT_EQ(report.at("aligned").at("scans"), scans);
    EXPECT_EQ(samplemap::mrpt_adapter::read_log(aligned).scans.size(), scans);
}

TEST(Align, SameInputSameAlignedLog) {
    const std::string path = mrpt_dataset("localization_demo.rawlog");
    SAMPLEMAP_REQUIRE_FILE(path);
    const fs::path dir = scratch_dir();
    std::string first;
    for (int run = 0; run < 2; ++run) {
        const std::string aligned =
            (dir / ("aligned" + std::to_string(run) + ".simplemap")).string();
        const CliResult result = rawlog_reducer(
            "reduce " + shell_quoted(path) + " --align icp --save-aligned " +
            shell_quoted(aligned) + " -o " +
            shell_quoted((dir / ("m" + std::to_string(run) + ".samplemap")).string()) + " --quiet");
        ASSERT_EQ(result.exit_code, 0) << result.err;
        if (run == 0)
            first = slurp(aligned);
        else
            EXPECT_TRUE(slurp(aligned) == first) << "two runs aligned the log differently";
    }
    EXPECT_FALSE(first.empty());
}

// A CARMEN scan of one beam is a valid log but no MRPT scan: one error line, no output.
TEST(Align, ScanMrptCannotHoldIsOneErrorLine) {
    const fs::path dir = scratch_dir();
    const fs::path log = write_file("one-beam.log",
                                    "FLASER 2 1.0 1.5 0 0 0 0 0 0 1 h 1\n"
                                    "FLASER 1 1.0 0.5 0 0 0.5 0 0 2 h 2\n");
    const CliResult run =
        rawlog_reducer("reduce " + shell_quoted(log.string()) + " --align icp -o " +
                       shell_quoted((dir / "m.samplemap").string()));
    EXPECT_EQ(run.exit_code, 1) << run.err;
    EXPECT_EQ(run.err, "rawlog-reducer: error: " + log.string() +
                           ": scan 2 cannot be stored as an MRPT scan: needs at least two "
                           "beams, one range each\n");
    EXPECT_FALSE(fs::exists(dir / "m.samplemap"));
}

// Progress goes to stderr when it is a terminal: util-linux's script(1) gives the app one.
TEST(Align, ShowsProgressOnATerminal) {
    const std::string path = mrpt_dataset("localization_demo.rawlog");
    SAMPLEMAP_REQUIRE_FILE(path);
    SAMPLEMAP_REQUIRE(std::system("command -v script >/dev/null 2>&1") == 0,
                      "script (util-linux) not on PATH");
    const fs::path dir = scratch_dir();
    const std::string reduce = shell_quoted(RAWLOG_REDUCER_EXE) + " reduce " + shell_quoted(path) +
                               " --align icp -o " + shell_quoted((dir / "m.samplemap").string());
    const std::string command = "script -qec " + shell_quoted(reduce) + " /dev/null >" +
                                shell_quoted((dir / "terminal").string());
    ASSERT_EQ(std::system(command.c_str()), 0) << command;
    const std::string terminal = slurp(dir / "terminal");
    EXPECT_NE(terminal.find("\ralign icp: scan 37 of 37"), std::string::npos) << terminal;

    const CliResult quiet = rawlog_reducer("reduce " + shell_quoted(path) + " --align icp -o " +
                                           shell_quoted((dir / "q.samplemap").string()));
    ASSERT_EQ(quiet.exit_code, 0) << quiet.err;
    EXPECT_EQ(quiet.err, "");  // stderr is a file here
}

TEST(Align, SaveAlignedNeedsAlign) {
    const std::string path = mrpt_dataset("localization_demo.rawlog");
    SAMPLEMAP_REQUIRE_FILE(path);
    const fs::path dir = scratch_dir();
    const CliResult run =
        rawlog_reducer("reduce " + shell_quoted(path) + " --accept-odometry --save-aligned " +
                       shell_quoted((dir / "a.simplemap").string()) + " -o " +
                       shell_quoted((dir / "m.samplemap").string()));
    EXPECT_EQ(run.exit_code, 2);
    EXPECT_NE(run.err.find("--save-aligned needs --align"), std::string::npos) << run.err;
    EXPECT_FALSE(fs::exists(dir / "m.samplemap"));
}

TEST(Align, SaveAlignedNeverOverwritesTheInput) {
    const std::string path = mrpt_dataset("localization_demo.rawlog");
    SAMPLEMAP_REQUIRE_FILE(path);
    const CliResult run = rawlog_reducer(
        "reduce " + shell_quoted(path) + " --align icp --save-aligned " + shell_quoted(path) +
        " -o " + shell_quoted((scratch_dir() / "m.samplemap").string()));
    EXPECT_EQ(run.exit_code, 2);
    EXPECT_NE(run.err.find("would overwrite the input"), std::string::npos) << run.err;
}

}  // namespace
