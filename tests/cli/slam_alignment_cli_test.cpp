// --align slam and score-poses through the command line: ACES's raw log aligned within the
// benchmark's bounds, its map's area as the corrected poses', its consistency apart from the
// odometry's; MIT CSAIL's area as its corrected poses'; a short prefix; hostile relation and
// trajectory files.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "cli_runner.h"
#include "samplemap/io/file_reader.h"
#include "test_data.h"

namespace {

namespace fs = std::filesystem;
using samplemap::test::CliResult;
using samplemap::test::expect_error_line;
using samplemap::test::parse_json;
using samplemap::test::rawlog_reducer;
using samplemap::test::scratch_dir;
using samplemap::test::shell_quoted;
using samplemap::test::write_file;

std::string quoted(const fs::path& path) {
    return shell_quoted(path.string());
}

std::string aces_relations() {
    return samplemap::test::data_dir() + "/radish-raw/aces.relations";
}

/// score-poses' JSON for `poses` on relations from the corrected log's poses.
nlohmann::json scored_on_corrected(const fs::path& poses, const std::string& corrected,
                                   const std::string& raw) {
    const CliResult against =
        rawlog_reducer("score-poses " + quoted(poses) + " --corrected " + shell_quoted(corrected) +
                       " --raw " + shell_quoted(raw) + " --json");
    EXPECT_EQ(against.exit_code, 0) << against.err;
    return against.exit_code == 0 ? parse_json(against.out) : nlohmann::json{};
}

/// Both occupied areas in score-poses' JSON (`score`) within 5 % of the corrected poses': the
/// end-point cells' and the counting model's at p >= 0.5.
void expect_areas_within_five_percent(const nlohmann::json& score) {
    const auto end_points = score["occupied_area_m2"];
    EXPECT_NEAR(end_points["poses"].get<double>() / end_points["corrected"].get<double>(), 1.0,
                0.05);
    const auto counted = score["counting_model_area_m2"][0];
    ASSERT_EQ(counted["threshold"].get<double>(), 0.5);
    EXPECT_NEAR(counted["poses"].get<double>() / counted["corrected"].get<double>(), 1.0, 0.05);
}

/// The counting model's areas in score-poses' JSON (`score`): thresholds 0.5, 0.25 and 0.75, each
/// area within the end-point area and smaller at a higher threshold, with either set of poses;
/// the text output prints the same figures.
void expect_counting_model_areas(const nlohmann::json& score, const fs::path& poses,
                                 const std::string& corrected, const std::string& raw) {
    const auto end_points = score["occupied_area_m2"];
    const auto counted = score["counting_model_area_m2"];
    ASSERT_EQ(counted.size(), 3u);
    const CliResult text = rawlog_reducer("score-poses " + quoted(poses) + " --corrected " +
                                          shell_quoted(corrected) + " --raw " + shell_quoted(raw));
    ASSERT_EQ(text.exit_code, 0) << text.err;
    const auto printed = [&](const std::string& name, double with_poses, double with_corrected) {
        char line[160];
        std::snprintf(line, sizeof line, "    %-18s %.2f m^2 with these poses, %.2f m^2",
                      name.c_str(), with_poses, with_corrected);
        EXPECT_NE(text.out.find(line), std::string::npos) << line << "\n" << text.out;
    };
    printed("end-point cells", end_points["poses"].get<double>(),
            end_points["corrected"].get<double>());
    for (const char* which : {"poses", "corrected"}) {
        const double t50 = counted[0][which].get<double>(), t25 = counted[1][which].get<double>(),
                     t75 = counted[2][which].get<double>();
        EXPECT_GT(t75, 0.0) << which;
        EXPECT_LT(t75, t50) << which;
        EXPECT_LT(t50, t25) << which;
        EXPECT_LT(t25, end_points[which].get<double>()) << which;
    }
    const double thresholds[] = {0.5, 0.25, 0.75};
    for (std::size_t t = 0; t < 3; ++t) {
        EXPECT_EQ(counted[t]["threshold"].get<double>(), thresholds[t]);
        char name[32];
        std::snprintf(name, sizeof name, "counting p >= %.2f", thresholds[t]);
        printed(name, counted[t]["poses"].get<double>(), counted[t]["corrected"].get<double>());
    }
}

/// The aligned log's consistency share (`reduce --json`'s) apart from the raw odometry's.
void expect_consistency_apart_from_odometry(const std::string& raw, const nlohmann::json& aligned) {
    const CliResult odometry =
        rawlog_reducer("info " + shell_quoted(raw) + " --accept-odometry --json");
    ASSERT_EQ(odometry.exit_code, 0) << odometry.err;
    const double raw_share = parse_json(odometry.out)["consistency"]["share"].get<double>();
    const double slam_share = aligned["consistency"]["share"].get<double>();
    EXPECT_GT(slam_share, raw_share + 0.3) << slam_share << " vs " << raw_share;
}

// The targets on the whole of ACES: the benchmark's relations (mean translational error
// at most 0.06 m, rotational at most 1.5°), the occupied area of the scans the corrected log
// keeps within 5 % of the corrected poses' (end-point cells and the counting model's occupied
// cells), and a consistency figure apart from raw odometry's.
TEST(SlamAlignmentCli, AcesMeetsTheBenchmarkBoundsAndTheCorrectedArea) {
    const std::string raw = samplemap::test::raw_log("aces");
    const std::string corrected = samplemap::test::carmen_log("aces");
    SAMPLEMAP_REQUIRE_FILE(raw);
    SAMPLEMAP_REQUIRE_FILE(corrected);
    SAMPLEMAP_REQUIRE_FILE(aces_relations());
    const fs::path poses = scratch_dir() / "aces-slam.txt";
    const CliResult reduce =
        rawlog_reducer("reduce " + shell_quoted(raw) +
                       " --align slam --reducer gbs --resolution 0.2 "
                       "--save-poses " +
                       quoted(poses) + " -o " + quoted(scratch_dir() / "aces-slam") + " --json");
    ASSERT_EQ(reduce.exit_code, 0) << reduce.err;
    const auto aligned = parse_json(reduce.out);
    EXPECT_EQ(aligned["aligned"]["method"], "slam");
    EXPECT_EQ(aligned["aligned"]["scans"], 7374);
    EXPECT_GT(aligned["aligned"]["loops_accepted"].get<int>(), 50);
    EXPECT_EQ(aligned["poses"], "aligned by scan matching and loop closing");

    const CliResult benchmark = rawlog_reducer("score-poses " + quoted(poses) + " --relations " +
                                               shell_quoted(aces_relations()) + " --json");
    ASSERT_EQ(benchmark.exit_code, 0) << benchmark.err;
    const auto score = parse_json(benchmark.out);
    EXPECT_EQ(score["relation_count"], 1279);
    EXPECT_EQ(score["scored"], 1279);
    EXPECT_LE(score["translation_m"]["mean"].get<double>(), 0.06);
    EXPECT_LE(score["rotation_deg"]["mean"].get<double>(), 1.5);

    const auto score_on_corrected = scored_on_corrected(poses, corrected, raw);
    ASSERT_FALSE(score_on_corrected.is_null());
    expect_areas_within_five_percent(score_on_corrected);

    expect_consistency_apart_from_odometry(raw, aligned);
}

// MIT CSAIL's raw log, few scans per metre and an odometry that stalls and catches up: over the
// scans the corrected log keeps, the occupied area within 5 % of the corrected poses' by both
// measures (end-point cells; the counting model's occupied cells, p >= 0.5), no turn left wrong
// (a 70° relation error broke its middle), and a consistency apart from the raw odometry's.
// score-poses' text gives the same areas as its JSON.
TEST(SlamAlignmentCli, CsailMatchesTheCorrectedArea) {
    const std::string raw = samplemap::test::raw_log("mit-csail");
    const std::string corrected = samplemap::test::carmen_log("csail");
    SAMPLEMAP_REQUIRE_FILE(raw);
    SAMPLEMAP_REQUIRE_FILE(corrected);
    const fs::path poses = scratch_dir() / "csail-slam.txt";
    const CliResult reduce =
        rawlog_reducer("reduce " + shell_quoted(raw) +
                       " --align slam --reducer gbs --resolution 0.2 --save-poses " +
                       quoted(poses) + " -o " + quoted(scratch_dir() / "csail-slam") + " --json");
    ASSERT_EQ(reduce.exit_code, 0) << reduce.err;
    const auto aligned = parse_json(reduce.out);
    EXPECT_EQ(aligned["aligned"]["scans"], 1988);

    const auto score = scored_on_corrected(poses, corrected, raw);
    ASSERT_FALSE(score.is_null());
    EXPECT_EQ(score["relations"]["scans"], 406);
    EXPECT_LT(score["rotation_deg"]["max"].get<double>(), 45.0);
    expect_areas_within_five_percent(score);
    expect_counting_model_areas(score, poses, corrected, raw);

    expect_consistency_apart_from_odometry(raw, aligned);
}

/// The lines of ACES's raw log up to its `scans`-th FLASER line.
fs::path aces_prefix(std::size_t scans) {
    const std::string text = samplemap::read_input_file(samplemap::test::raw_log("aces"));
    std::size_t at = 0, seen = 0;
    while (at < text.size()) {
        if (text.compare(at, 7, "FLASER ") == 0 && ++seen > scans) break;
        const std::size_t end = text.find('\n', at);
        at = end == std::string::npos ? text.size() : end + 1;
    }
    return write_file("aces-" + std::to_string(scans) + ".clf", text.substr(0, at));
}

TEST(SlamAlignmentCli, AShortRawPrefixIsAlignedWithOnePosePerScan) {
    SAMPLEMAP_REQUIRE_FILE(samplemap::test::raw_log("aces"));
    SAMPLEMAP_REQUIRE_FILE(aces_relations());
    const fs::path log = aces_prefix(1200);
    const fs::path poses = scratch_dir() / "prefix-poses.txt";
    const CliResult run =
        rawlog_reducer("reduce " + quoted(log) + " --align slam --save-poses " + quoted(poses) +
                       " --reducer gbs --resolution 0.2 -o " + quoted(scratch_dir() / "prefix"));
    ASSERT_EQ(run.exit_code, 0) << run.err;
    EXPECT_NE(run.out.find("aligned 1200 scans by scan matching"), std::string::npos) << run.out;
    const CliResult score = rawlog_reducer("score-poses " + quoted(poses) + " --relations " +
                                           shell_quoted(aces_relations()));
    ASSERT_EQ(score.exit_code, 0) << score.err;
    EXPECT_NE(score.out.find("relations        1279, "), std::string::npos) << score.out;
    EXPECT_NE(score.out.find("  translation      mean "), std::string::npos) << score.out;
    const CliResult help = rawlog_reducer("reduce --help");
    EXPECT_NE(help.out.find("slam (scan matching, loop closing"), std::string::npos) << help.out;
}

TEST(ScorePosesCli, HostileRelationsAndTrajectoriesAreOneLineErrors) {
    const fs::path poses = write_file("poses.txt", "1 0 0 0 0 0 0 1\n2 1 0 0 0 0 0 1\n");
    const auto score = [&](const std::string& relations_text) {
        const fs::path relations = write_file("hostile.relations", relations_text);
        return rawlog_reducer("score-poses " + quoted(poses) + " --relations " + quoted(relations));
    };
    expect_error_line(score("garbage\n"), 1, "hostile.relations:1: expected 8 numbers");
    expect_error_line(score("1 2 nan 0 0 0 0 0\n"), 1, "hostile.relations:1: not a finite");
    expect_error_line(score("1 2 1 0 0 0 0 0\n1 2 1 0"), 1,
                      "hostile.relations:2: expected 8 numbers");  // truncated
    expect_error_line(score("1 2 1e300 0 0 0 0 0\n"), 1, "position beyond");
    expect_error_line(score(""), 1, "hostile.relations: empty file");
    expect_error_line(score("# no relation\n"), 1, "hostile.relations: no relations");
    expect_error_line(score("50 60 1 0 0 0 0 0\n"), 1, "no pose within 0.1 s");
    // Huge: beyond --max-input-mb, refused before it is parsed.
    const fs::path huge = write_file("huge.relations", std::string(3 << 20, '1'));
    expect_error_line(rawlog_reducer("score-poses " + quoted(poses) + " --relations " +
                                     quoted(huge) + " --max-input-mb 1"),
                      1, "huge.relations");
    const fs::path bad_poses = write_file("bad-poses.txt", "1 0 0 0 0 0 0.6 0.6\n");
    const fs::path relations = write_file("one.relations", "1 2 1 0 0 0 0 0\n");
    expect_error_line(
        rawlog_reducer("score-poses " + quoted(bad_poses) + " --relations " + quoted(relations)), 1,
        "bad-poses.txt:1: the quaternion is not of unit length");
    expect_error_line(rawlog_reducer("score-poses " + quoted(poses)), 2,
                      "give either --relations, or --corrected and --raw");
    expect_error_line(
        rawlog_reducer("score-poses " + quoted(poses) + " --corrected " + quoted(relations)), 2,
        "--corrected and --raw go together");
}

TEST(ScorePosesCli, ATrajectoryOfAnotherLogIsRefused) {
    const std::string raw = samplemap::test::raw_log("aces");
    const std::string corrected = samplemap::test::carmen_log("aces");
    SAMPLEMAP_REQUIRE_FILE(raw);
    SAMPLEMAP_REQUIRE_FILE(corrected);
    const fs::path poses = write_file("two-poses.txt", "1 0 0 0 0 0 0 1\n2 1 0 0 0 0 0 1\n");
    expect_error_line(rawlog_reducer("score-poses " + quoted(poses) + " --corrected " +
                                     shell_quoted(corrected) + " --raw " + shell_quoted(raw)),
                      1, "two-poses.txt: holds 2 poses, but ");
}

}  // namespace
