// rawlog-reducer's flags as a contract: values that must round-trip exactly, maps that the
// recorded options re-make byte for byte, the help and version texts, and values that must be
// refused before anything is written.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "cli_runner.h"
#include "samplemap/io/file_reader.h"
#include "samplemap/learning/learning_options.h"
#include "samplemap/mrpt/CSampleBasedMap.h"
#include "samplemap/version.h"
#include "test_data.h"

namespace {

namespace fs = std::filesystem;
using samplemap::mrpt_adapter::CSampleBasedMap;
using samplemap::test::flag_of;
using samplemap::test::parse_json;
using samplemap::test::rawlog_reducer;
using samplemap::test::scratch_dir;
using samplemap::test::shell_quoted;
using samplemap::test::slurp;
using samplemap::test::write_file;

/// Intel's first `scans` scans as a scratch CARMEN log, or "" when intel is absent.
std::string intel_head(int scans) {
    const std::string intel = samplemap::test::carmen_log("intel");
    if (!fs::exists(intel)) return "";
    std::istringstream lines(samplemap::read_input_file(intel));
    std::string head;
    int n = 0;
    for (std::string line; n < scans && std::getline(lines, line);)
        if (line.rfind("FLASER ", 0) == 0) {
            head += line + "\n";
            ++n;
        }
    return write_file("intel-head.log", head).string();
}

#define REQUIRE_INTEL(input)                                                                     \
    SAMPLEMAP_REQUIRE(!(input).empty(), "data not found: " << samplemap::test::carmen_log("inte" \
                                                                                          "l"))

TEST(CliOptions, SeedBeyondADoubleRoundTripsExactly) {
    const std::string input = intel_head(12);
    REQUIRE_INTEL(input);
    const std::string out = (scratch_dir() / "seed.samplemap").string();
    // 2^53 + 1: a double would make it 9007199254740992.
    const auto run = rawlog_reducer("reduce " + shell_quoted(input) +
                                    " --method fps --size 20 --seed 9007199254740993 -o " +
                                    shell_quoted(out) + " --json --quiet");
    ASSERT_EQ(run.exit_code, 0) << run.err;
    EXPECT_EQ(parse_json(run.out).at("options").at("seed"), "9007199254740993") << run.out;
    const auto info = rawlog_reducer("info " + shell_quoted(out) + " --json");
    ASSERT_EQ(info.exit_code, 0) << info.err;
    const auto described = parse_json(info.out);
    EXPECT_EQ(described.at("options").at("seed"), "9007199254740993") << info.out;
    EXPECT_NE(described.at("pipeline").get<std::string>().find("seed=9007199254740993"),
              std::string::npos)
        << info.out;
    CSampleBasedMap map;
    map.loadFromFile(out);
    EXPECT_EQ(map.learningOptions.seed, 9007199254740993ULL);

    // The neighbouring seed is another seed: it is not rounded onto this one.
    const std::string other = (scratch_dir() / "other.samplemap").string();
    ASSERT_EQ(rawlog_reducer("reduce " + shell_quoted(input) +
                             " --method fps --size 20 --seed 9007199254740992 -o " +
                             shell_quoted(other) + " --quiet")
                  .exit_code,
              0);
    CSampleBasedMap neighbour;
    neighbour.loadFromFile(other);
    EXPECT_EQ(neighbour.learningOptions.seed, 9007199254740992ULL);
    EXPECT_NE(slurp(out), slurp(other));
}

TEST(CliOptions, TheRecordedOptionsRemakeTheSameFile) {
    const std::string input = intel_head(12);
    REQUIRE_INTEL(input);
    for (const std::string method : {"gbs", "ogs", "ic"}) {
        SCOPED_TRACE(method);
        const std::string a = (scratch_dir() / (method + "-a.samplemap")).string();
        const std::string b = (scratch_dir() / (method + "-b.samplemap")).string();
        const auto made = rawlog_reducer("reduce " + shell_quoted(input) + " --method " + method +
                                         " --size 60 --optimise kmeans --seed 7 -o " +
                                         shell_quoted(a) + " --json --quiet");
        ASSERT_EQ(made.exit_code, 0) << made.err;
        const auto reduced = parse_json(made.out);
        const std::string parameter = method == "ic" ? "radius_m" : "resolution_m";
        ASSERT_TRUE(reduced.at(parameter).is_number()) << made.out;
        EXPECT_EQ(reduced.at("target_size"), 60);
        EXPECT_GT(reduced.at("reducer_runs"), 1) << "no size search: " << made.out;

        const auto info = rawlog_reducer("info " + shell_quoted(a) + " --json");
        ASSERT_EQ(info.exit_code, 0) << info.err;
        const auto described = parse_json(info.out);
        // What the size search found is recorded, to the bit.
        EXPECT_EQ(described.at(parameter).get<double>(), reduced.at(parameter).get<double>())
            << info.out;
        EXPECT_EQ(described.at("reducer_runs"), reduced.at("reducer_runs"));
        EXPECT_EQ(described.at("options"), reduced.at("options"));

        // The recorded options as flags make the same file again.
        std::string flags;
        for (const auto& [key, value] : described.at("options").items())
            flags += " " + flag_of(key) + " " + shell_quoted(value.get<std::string>());
        const auto again = rawlog_reducer("reduce " + shell_quoted(input) + flags + " -o " +
                                          shell_quoted(b) + " --quiet");
        ASSERT_EQ(again.exit_code, 0) << flags << "\n" << again.err;
        EXPECT_EQ(slurp(a), slurp(b)) << flags;
    }
}

/// A --json report without its timings (members whose names end in "seconds", at any depth),
/// the one part that may differ between runs.
nlohmann::json without_timings(nlohmann::json json) {
    if (json.is_object()) {
        nlohmann::json kept = nlohmann::json::object();
        for (auto it = json.begin(); it != json.end(); ++it) {
            const std::string& key = it.key();
            if (key.size() < 7 || key.compare(key.size() - 7, 7, "seconds") != 0)
                kept[key] = without_timings(it.value());
        }
        return kept;
    }
    if (json.is_array())
        for (auto& element : json)
            element = without_timings(element);
    return json;
}

TEST(CliOptions, SameInputOptionsAndSeedGiveTheSameFilesForAnyThreadCount) {
    const std::string input = intel_head(12);
    REQUIRE_INTEL(input);
    for (const std::string pipeline :
         {" --method gbs --optimise kmeans", " --method ogs --size 5% --optimise fuzzy",
          " --method ic --radius 0.1 --optimise kmeans,fuzzy",
          " --method fps --size 40 --optimise kmeans,fuzzy,sa --sa-iterations 2000 --seed 5"}) {
        SCOPED_TRACE(pipeline);
        std::vector<std::vector<std::string>> files;  // per run: samplemap, ply, txt
        std::vector<nlohmann::json> reports;
        for (const std::string threads : {"1", "2", "2"}) {
            const fs::path dir = scratch_dir() / ("run" + std::to_string(files.size()));
            fs::create_directories(dir);
            const auto run = rawlog_reducer(
                "reduce " + shell_quoted(input) + pipeline + " --threads " + threads + " -o " +
                shell_quoted((dir / "m.samplemap").string()) + " --export ply,txt --json --quiet");
            ASSERT_EQ(run.exit_code, 0) << run.err;
            files.push_back(
                {slurp(dir / "m.samplemap"), slurp(dir / "m.ply"), slurp(dir / "m.txt")});
            auto report = without_timings(parse_json(run.out));
            report.erase("outputs");  // the paths differ by folder
            reports.push_back(report);
        }
        EXPECT_FALSE(files[0][0].empty());
        for (std::size_t r = 1; r < files.size(); ++r) {
            EXPECT_EQ(files[0], files[r]) << "run " << r;
            EXPECT_EQ(reports[0], reports[r]) << "run " << r;
        }
    }
}

/// Whether a help text names `flag` as a whole word ("--seed N", "--reducer,--method M").
bool lists(const std::string& help, const std::string& flag) {
    for (std::size_t at = help.find(flag); at != std::string::npos; at = help.find(flag, at + 1)) {
        const char before = at == 0 ? ' ' : help[at - 1];
        const char after = at + flag.size() < help.size() ? help[at + flag.size()] : '\n';
        if ((before == ' ' || before == ',') && (after == ' ' || after == ',' || after == '\n'))
            return true;
    }
    return false;
}

TEST(CliOptions, VersionAndHelp) {
    const auto version = rawlog_reducer("--version");
    EXPECT_EQ(version.exit_code, 0) << version.err;
    EXPECT_EQ(version.out, std::string("rawlog-reducer ") + SAMPLEMAP_VERSION_STRING + "\n");

    const auto help = rawlog_reducer("--help");
    EXPECT_EQ(help.exit_code, 0) << help.err;
    for (const std::string word : {"info", "reduce", "size", "--help", "--version"})
        EXPECT_NE(help.out.find(word), std::string::npos) << word << "\n" << help.out;

    std::vector<std::string> reduce_flags = {
        "INPUT",   "--output",          "--export",       "--json",
        "--quiet", "--accept-odometry", "--method",       "--optimise",
        "--align", "--save-aligned",    "--fix-aperture", "--scene-likelihood",
        "--help"};
    for (const samplemap::LearningOptionKey& k : samplemap::learning_option_keys())
        reduce_flags.push_back(flag_of(k.key));
    const std::vector<std::pair<std::string, std::vector<std::string>>> commands = {
        {"reduce", reduce_flags},
        {"info",
         {"INPUT", "--max-range", "--cell-size", "--accept-odometry", "--align", "--fix-aperture",
          "--json", "--quiet", "--help"}},
        {"size",
         {"INPUT", "--max-range", "--seed", "--alpha", "--max-size", "--csv", "--png", "--json",
          "--accept-odometry", "--quiet", "--help"}},
        {"memory", {"INPUT", "--out", "--quiet"}},
        {"evaluate", {"INPUT", "MAP", "--quiet"}},
        {"experiment", {"INPUT", "--out", "--quiet"}},
    };
    for (const auto& [command, flags] : commands) {
        const auto run = rawlog_reducer(command + " --help");
        EXPECT_EQ(run.exit_code, 0) << command << "\n" << run.err;
        for (const std::string& flag : flags)
            EXPECT_TRUE(lists(run.out, flag)) << command << " --help lacks " << flag << "\n"
                                              << run.out;
    }
}

// Every command can show progress (aligning with --align icp, at least), on a terminal only;
// --quiet silences it and nothing else. util-linux's script(1) gives the app a terminal.
TEST(CliOptions, QuietSilencesProgressAndNothingElse) {
    const std::string rawlog = samplemap::test::mrpt_dataset("localization_demo.rawlog");
    SAMPLEMAP_REQUIRE_FILE(rawlog);
    if (std::system("command -v script >/dev/null 2>&1") != 0)
        GTEST_SKIP() << "script (util-linux) not on PATH";
    const fs::path dir = scratch_dir();
    const std::string input = shell_quoted(rawlog) + " --align icp";
    const std::string map = write_file("map.txt", "0 0\n1 1\n2 0.5\n").string();
    const std::vector<std::string> commands = {
        "info " + input + " --json",
        "size " + input + " --max-size 50 --json",
        "evaluate " + input + " " + shell_quoted(map) + " --json",
        "memory " + input + " --resolutions 0.1,0.2 --json",
        "reduce " + input + " --reducer gbs -o " + shell_quoted((dir / "m").string()) + " --json",
    };
    const auto on_terminal = [&](const std::string& arguments) {
        const std::string command =
            "script -qec " + shell_quoted(shell_quoted(RAWLOG_REDUCER_EXE) + " " + arguments) +
            " /dev/null >" + shell_quoted((dir / "terminal").string());
        EXPECT_EQ(std::system(command.c_str()), 0) << command;
        std::string terminal = slurp(dir / "terminal");
        std::string lines;  // the terminal ends lines in \r\n
        for (std::size_t i = 0; i < terminal.size(); ++i)
            if (!(terminal[i] == '\r' && i + 1 < terminal.size() && terminal[i + 1] == '\n'))
                lines += terminal[i];
        return lines;
    };
    for (const std::string& command : commands) {
        const std::string shown = on_terminal(command);
        EXPECT_NE(shown.find("\ralign icp: scan 37 of 37"), std::string::npos) << command << shown;
        const auto plain = rawlog_reducer(command);
        ASSERT_EQ(plain.exit_code, 0) << command << "\n" << plain.err;
        EXPECT_EQ(plain.err, "") << command;  // not a terminal: no progress
        // Quiet on a terminal: the same one line of JSON as without one, timings aside.
        const std::string quiet = on_terminal(command + " --quiet");
        EXPECT_EQ(quiet.find('\r'), std::string::npos) << command << quiet;
        EXPECT_EQ(without_timings(parse_json(quiet)), without_timings(parse_json(plain.out)))
            << command;
    }
}

TEST(CliOptions, EveryCommandPrintsJson) {
    const std::string input = intel_head(12);
    REQUIRE_INTEL(input);
    const std::string out = (scratch_dir() / "m.samplemap").string();
    const auto reduce = rawlog_reducer("reduce " + shell_quoted(input) + " -o " +
                                       shell_quoted(out) + " --json --quiet");
    ASSERT_EQ(reduce.exit_code, 0) << reduce.err;
    const auto reduced = parse_json(reduce.out);
    EXPECT_EQ(reduced.at("input"), input);

    const auto log_info = rawlog_reducer("info " + shell_quoted(input) + " --json");
    ASSERT_EQ(log_info.exit_code, 0) << log_info.err;
    const auto described = parse_json(log_info.out);
    EXPECT_EQ(described.at("scans"), 12);
    EXPECT_EQ(described.at("samples"), reduced.at("samples"));
    EXPECT_EQ(described.at("max_range_m"), 10.0);

    const auto map_info = rawlog_reducer("info " + shell_quoted(out) + " --json");
    ASSERT_EQ(map_info.exit_code, 0) << map_info.err;
    EXPECT_EQ(parse_json(map_info.out).at("points"), reduced.at("size"));

    const auto size = rawlog_reducer("size " + shell_quoted(input) + " --max-size 100 --json");
    ASSERT_EQ(size.exit_code, 0) << size.err;
    const auto sized = parse_json(size.out);
    EXPECT_EQ(sized.at("samples"), reduced.at("samples"));
    EXPECT_EQ(sized.at("max_size"), 100);
    EXPECT_EQ(sized.at("optimal_sizes").size(), 3u);  // the default alphas 50, 100, 200
}

TEST(CliOptions, RefusesValuesBeyondTheLimitsAndWritesNothing) {
    const std::string input = intel_head(12);
    REQUIRE_INTEL(input);
    const std::string out = (scratch_dir() / "never.samplemap").string();
    fs::remove(out);  // from an earlier run: this run must write nothing
    const std::vector<std::pair<std::string, std::string>> cases = {
        {" --sigma 5000", "--sigma: must lie from 0.0001 to 1000 m"},
        {" --resolution 0.00005", "--resolution: must lie from 0.0001 to 10000 m"},
        {" --epsilon 5000 --optimise fuzzy", "--epsilon: must lie from 1e-09 to 1000 m"},
        {" --sigma 5000 --json", "--sigma: must lie from 0.0001 to 1000 m"},
    };
    for (const auto& [flags, what] : cases) {
        const auto run = rawlog_reducer("reduce " + shell_quoted(input) + flags + " -o " +
                                        shell_quoted(out) + " --export ply --quiet");
        EXPECT_EQ(run.exit_code, 2) << flags << "\n" << run.err;
        EXPECT_EQ(run.err,
                  "rawlog-reducer reduce: " + what + " (see rawlog-reducer reduce --help)\n")
            << flags;
        EXPECT_TRUE(run.out.empty()) << run.out;
        EXPECT_FALSE(fs::exists(out)) << flags;
        EXPECT_FALSE(fs::exists(scratch_dir() / "never.ply")) << flags;
    }
}

// The option table takes an origin within 1e9 m, but gbs and ogs count cells from it in 32-bit
// integers: 1e9 m from the data at 5 cm is 2e10 cells. That is the options' fault for this
// data, refused naming the flag (exit 2), not an internal error (exit 3).
TEST(CliOptions, AGridTooFineForTheDataNamesItsFlag) {
    const std::string input = intel_head(12);
    REQUIRE_INTEL(input);
    const std::string out = (scratch_dir() / "never.samplemap").string();
    fs::remove(out);  // from an earlier run: this run must write nothing
    const std::vector<std::pair<std::string, std::string>> cases = {
        {" --origin 1e9,-1e9", "--origin"},
        {" --method ogs --origin=-1e9,0", "--origin"},
        {" --method gbs --origin 1e9,0 --size 50", "--origin"},
    };
    for (const auto& [flags, flag] : cases) {
        const auto run = rawlog_reducer("reduce " + shell_quoted(input) + flags + " -o " +
                                        shell_quoted(out) + " --quiet");
        EXPECT_EQ(run.exit_code, 2) << flags << "\n" << run.err;
        EXPECT_EQ(run.err.rfind("rawlog-reducer reduce: " + flag + ": ", 0), 0u) << run.err;
        EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
        EXPECT_FALSE(fs::exists(out)) << flags;
    }
    // The same origin at a coarse enough resolution is a map.
    const std::string coarse = (scratch_dir() / "coarse.samplemap").string();
    EXPECT_EQ(
        rawlog_reducer("reduce " + shell_quoted(input) + " --origin 1e9,-1e9 --resolution 10 -o " +
                       shell_quoted(coarse) + " --quiet")
            .exit_code,
        0);
}

}  // namespace
