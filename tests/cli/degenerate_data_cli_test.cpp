// Data at the edges of what the commands measure, made here: samples with a box of no width or
// height, one-beam scans, a log far from the origin, resolutions no grid can have, and more
// threads than the machine can start. Each gives a result or one line and exit 1 or 2.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "cli_runner.h"
#include "synthetic_carmen.h"

namespace {

using samplemap::test::flaser;
using samplemap::test::rawlog_reducer;
using samplemap::test::scratch_dir;
using samplemap::test::shell_quoted;
using samplemap::test::write_file;

/// Two beams (at -90 and +90 degrees), the second beyond the 10 m max range: one sample per
/// scan, 1 m to the robot's right.
std::string one_sample_scan(double x, double y) {
    return flaser({1.0, 50.0}, x, y);
}

/// stderr holds exactly one line.
void expect_one_line(const std::string& err) {
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
}

std::string logs_of(const std::string& name, const std::vector<std::pair<double, double>>& at) {
    std::string log;
    for (const auto& [x, y] : at)
        log += one_sample_scan(x, y);
    return write_file(name, log).string();
}

struct DegenerateLog {
    const char* what;
    std::string path;
};

/// The commands take these logs' poses as given: a robot that never moves repeats its pose exactly,
/// which is how a raw odometry log shows itself.
constexpr const char* kPosesAsGiven = " --accept-odometry";

std::vector<DegenerateLog> degenerate_logs() {
    std::vector<std::pair<double, double>> point(12, {0.0, 0.0}), line, narrow;
    for (int i = 0; i < 40; ++i)
        line.emplace_back(0.1 * i, 0.0);  // every sample on y = -1
    for (int i = 0; i < 12; ++i)
        narrow.emplace_back(1000.0 + 1e-5 * (i % 2), 5.0);  // 1e-5 m wide: zero in float
    return {{"all samples at one point", logs_of("point.log", point)},
            {"all samples on a line", logs_of("line.log", line)},
            {"1e-5 m wide at x = 1000", logs_of("narrow.log", narrow)}};
}

TEST(DegenerateDataCli, MemoryMeasuresSamplesWithoutWidthOrHeight) {
    for (const DegenerateLog& log : degenerate_logs()) {
        SCOPED_TRACE(log.what);
        const auto run = rawlog_reducer("memory " + shell_quoted(log.path) +
                                        " --resolutions 0.05,0.1 --json --quiet" + kPosesAsGiven);
        ASSERT_EQ(run.exit_code, 0) << run.err;
        const nlohmann::json report = nlohmann::json::parse(run.out);
        for (const nlohmann::json& grid : report["grids"]) {
            EXPECT_GE(grid["mrpt"]["cells_x"].get<int>(), 1);
            EXPECT_GE(grid["mrpt"]["cells_y"].get<int>(), 1);
            EXPECT_GT(grid["octomap"]["nodes"].get<int>(), 0);
        }
    }
}

TEST(DegenerateDataCli, ExperimentOnSamplesWithoutWidthOrHeightEndsOrRefusesInOneLine) {
    for (const DegenerateLog& log : degenerate_logs()) {
        SCOPED_TRACE(log.what);
        const auto run = rawlog_reducer(
            "experiment " + shell_quoted(log.path) + " --out " +
            shell_quoted((scratch_dir() / "experiment").string()) +
            " --resolutions 0.2,0.1 --sa-size 2 --seeds 1 --sa-iterations 20 --quiet" +
            kPosesAsGiven);
        EXPECT_TRUE(run.exit_code == 0 || run.exit_code == 2) << run.exit_code << run.err;
        EXPECT_EQ(run.err.find("internal error"), std::string::npos) << run.err;
        if (run.exit_code == 2) expect_one_line(run.err);
    }
}

// MRPT stores a scan as a fan of at least two beams: commands that hand scans to MRPT's grids
// refuse one-beam scans before any work, as --align does; reduce needs no MRPT scan.
TEST(DegenerateDataCli, OneBeamScansAreRefusedBeforeAnyWorkWhereMrptMustStoreThem) {
    std::string text;
    for (int i = 0; i < 8; ++i)
        text += flaser({2.0 + 0.1 * i}, 0.3 * i, 0.0);
    const std::string log = write_file("one-beam.log", text).string();
    const std::string why = log +
                            ": scan 1 cannot be stored as an MRPT scan: needs at least two "
                            "beams, one range each\n";
    const auto memory = rawlog_reducer("memory " + shell_quoted(log) + " --quiet");
    EXPECT_EQ(memory.exit_code, 1);
    EXPECT_EQ(memory.err, "rawlog-reducer: error: " + why);
    const auto experiment =
        rawlog_reducer("experiment " + shell_quoted(log) + " --out " +
                       shell_quoted((scratch_dir() / "experiment").string()) + " --quiet");
    EXPECT_EQ(experiment.exit_code, 1);
    EXPECT_EQ(experiment.err, memory.err);
    const auto reduce = rawlog_reducer("reduce " + shell_quoted(log) + " -o " +
                                       shell_quoted((scratch_dir() / "m").string()) + " --quiet");
    EXPECT_EQ(reduce.exit_code, 0) << reduce.err;
}

std::string room_log(const std::string& name, double dx) {
    return write_file(name, samplemap::test::room_log_text(dx)).string();
}

// OctoMap's keys reach ±327.68 m at 1 cm from its origin; the scans are centred first, so the
// same room 400 m away needs the same tree.
TEST(DegenerateDataCli, OctoMapsMemoryDoesNotDependOnWhereTheLogLies) {
    const auto memory_of = [](const std::string& log) {
        const auto run =
            rawlog_reducer("memory " + shell_quoted(log) + " --resolutions 0.01 --json --quiet");
        EXPECT_EQ(run.exit_code, 0) << run.err;
        EXPECT_EQ(run.err, "");
        return nlohmann::json::parse(run.out)["grids"][0]["octomap"];
    };
    const nlohmann::json here = memory_of(room_log("room.log", 0.0));
    const nlohmann::json far = memory_of(room_log("room-400m.log", 400.0));
    ASSERT_GT(here["nodes"].get<double>(), 1000.0);
    EXPECT_NEAR(far["nodes"].get<double>(), here["nodes"].get<double>(),
                0.01 * here["nodes"].get<double>());
    EXPECT_NEAR(far["bytes"].get<double>(), here["bytes"].get<double>(),
                0.01 * here["bytes"].get<double>());
}

// experiment refuses what memory refuses, in memory's words, before any stage runs.
TEST(DegenerateDataCli, ExperimentRefusesImpossibleResolutionsAsMemoryDoes) {
    const std::string log = room_log("room.log", 0.0);
    const auto after_flag = [](const std::string& err) {
        return err.substr(err.find("--resolutions:"));
    };
    for (const char* resolutions : {"0.001,0.002", "0.002,0.001"}) {
        SCOPED_TRACE(resolutions);
        const auto memory = rawlog_reducer("memory " + shell_quoted(log) + " --resolutions " +
                                           resolutions + " --quiet");
        ASSERT_EQ(memory.exit_code, 2) << memory.err;
        const auto experiment =
            rawlog_reducer("experiment " + shell_quoted(log) + " --out " +
                           shell_quoted((scratch_dir() / "experiment").string()) +
                           " --resolutions " + resolutions + " --sa-size 2 --quiet");
        EXPECT_EQ(experiment.exit_code, 2) << experiment.err;
        expect_one_line(experiment.err);
        EXPECT_EQ(after_flag(experiment.err).substr(0, 60), after_flag(memory.err).substr(0, 60));
    }
    EXPECT_EQ(rawlog_reducer("memory " + shell_quoted(log) + " --quiet").exit_code, 0);
}

// Resolutions giving one gbs size are refused right after gbs, before the other stages: within
// a CPU-time limit far below what the whole experiment on these 10,860 samples needs.
TEST(DegenerateDataCli, ExperimentRefusesEqualReferenceSizesBeforeTheOtherStages) {
    const std::string log =
        write_file("room.log", samplemap::test::room_log_text(0.0, 60)).string();
    const auto run = rawlog_reducer("experiment " + shell_quoted(log) + " --out " +
                                        shell_quoted((scratch_dir() / "experiment").string()) +
                                        " --resolutions 100,50 --sa-size 100 --quiet",
                                    "ulimit -t 5;");
    EXPECT_EQ(run.exit_code, 2);
    EXPECT_EQ(run.err,
              "rawlog-reducer experiment: --resolutions: two resolutions give the same gbs size "
              "(see rawlog-reducer experiment --help)\n");
}

// At 2 cm, OctoMap's keys span 1310 m: a log that reaches farther is refused, not measured as
// an empty tree.
TEST(DegenerateDataCli, AReachWiderThanOctoMapsKeysIsRefused) {
    std::string text = one_sample_scan(0, 0) + one_sample_scan(1500, 0);
    const std::string log = write_file("wide.log", text).string();
    const auto run = rawlog_reducer("memory " + shell_quoted(log) + " --resolutions 0.02 --quiet");
    EXPECT_EQ(run.exit_code, 2);
    EXPECT_NE(run.err.find("--resolutions: 0.02 m cells: OctoMap's keys span 1310.56 m, less than "
                           "the 1520.0 m x 20.0 m the scans reach"),
              std::string::npos)
        << run.err;
    expect_one_line(run.err);
}

// The documented range of --threads goes to 1024; a loop starts at most 4 per processor. Under
// an address-space limit of 1 GB plus twice the stacks (8 MiB each) of 4 threads per processor,
// 1024 threads' stacks would not fit on up to 64 processors: libgomp ended the program
// ("Thread creation failed"). (AddressSpaceLimit: scripts/test-sanitizers leaves it out.)
TEST(AddressSpaceLimit, AThousandThreadsStartAtMostFourPerProcessorAndChangeNoMap) {
    const std::string log = room_log("room.log", 0.0);
    const std::string one = (scratch_dir() / "one").string(),
                      many = (scratch_dir() / "many").string();
    const std::string learn = " --reducer fps --size 40 --optimisers kmeans,fuzzy --quiet";
    const auto run_one =
        rawlog_reducer("reduce " + shell_quoted(log) + learn + " --threads 1 -o " + one);
    const auto run_many = rawlog_reducer(
        "reduce " + shell_quoted(log) + learn + " --threads 1024 -o " + many,
        "ulimit -v " + std::to_string(1000000 + ::sysconf(_SC_NPROCESSORS_ONLN) * 4 * 16384) + ";");
    ASSERT_EQ(run_one.exit_code, 0) << run_one.err;
    ASSERT_EQ(run_many.exit_code, 0) << run_many.err;
    EXPECT_EQ(samplemap::test::slurp(one + ".samplemap"),
              samplemap::test::slurp(many + ".samplemap"));
}

}  // namespace
