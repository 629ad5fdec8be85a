// The learning options' three front doors agree: rawlog-reducer's flags, the .ini section
// [MetricMap_CSampleBasedMap_00_learningOpts] loaded through MRPT's generic map factory, and the
// (key, value) strings of a version-2 .samplemap archive. Random option sets, drawn over every
// learning key from values across and beyond its limits, must be accepted by all three or
// refused by all three naming the same key; and what an accepted set makes must read back, by
// `info --json` and by CSampleBasedMap::loadFromFile, as the map learn() gives in-process.
//
// What is compared, and why:
//  - the .ini and the file take options without data; the CLI also learns, so it may refuse an
//    accepted set for the data's sake: a size larger than the log's samples, a grid too
//    fine for how far the data lie from its origin or one beyond the memory budget (learn()
//    throws an OptionError for "size", "resolution", "origin" or "memory_budget_mb"; the CLI
//    exits 2 naming that flag), or a max_range that leaves no
//    sample (exit 1, "no samples"). Those outcomes are predicted by running learn() (and the
//    projection) in-process with the options the .ini gave, and the CLI must match them.
//  - now and then a set holds a key none of them knows (radiuss), which each names first.
//  - threads and memory_budget_mb are not recorded in files, so the file is compared with the
//    .ini loaded without them.
//  - values hold no blanks and none of the characters an .ini treats specially (; # $ @ //),
//    since an .ini cannot carry them as they are; everything else is passed byte for byte.
//  - for sets that run simulated annealing, an sa_iterations the options would accept is
//    replaced by a small count (and sa_seconds never holds a tiny positive budget), so that
//    runs are short and reproducible; refused sa_iterations values are kept as drawn. Accepted
//    sets that would be slow (a large model under fuzzy k-means or annealing, ogs finer than
//    1 cm) are redrawn.
//  - a key's value drawn is one of its first three (ordinary) candidates 60 % of the time, so
//    that about a third of the sets is accepted.
#include <gtest/gtest.h>
#include <mrpt/config/CConfigFileMemory.h>
#include <mrpt/maps/CMultiMetricMap.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "cli_runner.h"
#include "io/gzip.h"
#include "legacy_samplemap_archives.h"
#include "samplemap/geometry/projection.h"
#include "samplemap/io/file_reader.h"
#include "samplemap/io/input_error.h"
#include "samplemap/learning/learn.h"
#include "samplemap/learning/learning_options.h"
#include "samplemap/mrpt/CSampleBasedMap.h"
#include "samplemap/mrpt/log_reader.h"
#include "test_data.h"

namespace {

using samplemap::mrpt_adapter::CSampleBasedMap;
using samplemap::test::flag_of;
using samplemap::test::parse_json;
using samplemap::test::rawlog_reducer;
using samplemap::test::scratch_dir;
using samplemap::test::shell_quoted;
using samplemap::test::slurp;
using samplemap::test::write_file;
namespace fs = std::filesystem;

using OptionSet = std::vector<std::pair<std::string, std::string>>;  // (key, value), as drawn

const std::string kSection = "MetricMap_CSampleBasedMap_00_learningOpts";

/// Candidate values of every learning key: typical ones, the exact limits, just beyond them,
/// and text of the wrong kind. Limits as in libs/samplemap/src/learning/learning_options.cpp.
const std::map<std::string, std::vector<std::string>>& candidates() {
    static const std::map<std::string, std::vector<std::string>> table = {
        // [1e-4, 1e3] m
        {"sigma", {"0.05",         "0.2",         "5e-2",   "+0.1", ".08", "0.0001", "1000", "1e3",
                   "0.0000999999", "1000.000001", "5000",   "0",    "-0",  "-0.05",  "abc",  "",
                   "1e400",        "1e-400",      "0x1p-3", "nan",  "inf", "-inf",   "0.05m"}},
        // [1e-3, 1e4] m; the log's ranges are about 0.5 to 8 m
        {"max_range",
         {"10", "4", "2.5", "10000", "0.001", "0.3", "0.000999", "10000.01", "0", "-1", "x", "",
          "1e309"}},
        {"reducer", {"gbs", "ogs", "ic", "fps", "none", "GBS", "kmeans", "", "gbs,ic", "fps,"}},
        // [1e-4, 1e4] m
        {"resolution",
         {"0.05", "0.1", "0.3", "1", "0.0001", "10000", "0.00009999", "0.00005", "10000.0001", "0",
          "-0.1", "abc", ""}},
        // finite, |x|, |y| <= 1e9 m
        {"origin",
         {"0,0", "1.5,-2", "0.025,0.025", "1e9,-1e9", "-1e9,1e9", "1000000001,0", "0,-1.0000001e9",
          "1", "1,2,3", "a,b", "", "nan,0", "1,", ",1", "0,inf"}},
        // [1e-4, 1e4] m
        {"radius",
         {"0.05", "0.1", "0.5", "0.0001", "10000", "0.00009", "10000.5", "0", "-0.2", "r", ""}},
        // [0, 1]
        {"free_space", {"on", "off", "yes", ""}},
        {"free_space_resolution", {"0.05", "0.2", "0", "-1", "x", ""}},
        {"threshold", {"0.5", "0.1", "0", "1", "-0.0001", "1.0001", "2", "x", ""}},
        // a count in [1, 2^53] or a percentage in (0, 100]; learn() needs it <= the samples
        {"size",
         {"1",
          "3",
          "20",
          "64",
          "2%",
          "5%",
          "0.1%",
          "100%",
          "1e1",
          "",
          "9007199254740992",
          "9007199254740993",
          "50000",
          "0",
          "0%",
          "101%",
          "-1",
          "2.5",
          "abc",
          "1e30",
          "%",
          "auto",
          "AUTO"}},
        // kmeans, fuzzy, sa; at most 64
        {"optimisers",
         {"kmeans", "fuzzy", "sa", "kmeans,fuzzy", "kmeans,sa", "fuzzy,kmeans", "none", "",
          "kmeans,,fuzzy", "em", "none,kmeans", "KMEANS",
          [] {
              std::string chain = "kmeans";
              for (int i = 1; i < 65; ++i)
                  chain += ",kmeans";
              return chain;  // 65 optimisers
          }()}},
        // [1e-9, 1e3] m
        {"epsilon", {"0.01", "0.002", "1e-9", "1000", "9.9e-10", "1000.1", "0", "-1", "x", ""}},
        {"fuzzy_rule", {"global", "alg42", "part", "Global", "", "alg4.2", "parts"}},
        {"fuzzy_acceleration",
         {"none", "squarem", "local-squarem", "quasi-newton", "Squarem", "", "qn", "local"}},
        // [0, 1e6], whole
        {"fuzzy_iterations",
         {"1000", "20", "3", "0", "1000000", "1000001", "-1", "1.5", "1e3", "x", ""}},
        // (0, 1)
        {"sa_cooling", {"0.95", "0.5", "0.999999", "1e-300", "0", "1", "-0.5", "1.5", "x", ""}},
        // [0, 1e9], whole
        {"sa_steps",
         {"0", "10", "007", "1000000000", "1000000001", "-1", "1.5", "1e3", "+5",
          "18446744073709551615", "18446744073709551616", "99999999999999999999999", "x", ""}},
        // (0, 1e6]
        {"sa_final_temperature",
         {"0.05", "1", "1000000", "1e-300", "1000000.1", "0", "-1", "x", ""}},
        // (0, 1)
        {"sa_acceptance",
         {"0.36787944117144233", "0.5", "0.9999", "1e-300", "0", "1", "1.01", "x", ""}},
        {"sa_proposal", {"uniform", "local", "Uniform", "", "far"}},
        // [0, 1e15], whole
        {"sa_iterations",
         {"0", "100", "1000", "1000000000000000", "1000000000000001", "18446744073709551616", "-1",
          "1e3", "x", ""}},
        // [0, 1e6] s
        {"sa_seconds", {"0", "1000000", "1e6", "30", "1000000.5", "-1", "-0.001", "x", ""}},
        // [0, 2^64 - 1], whole
        {"seed",
         {"0", "42", "9007199254740993", "18446744073709551615", "18446744073709551616",
          "99999999999999999999999", "-1", "1e3", "4.0", "x", ""}},
        // [0, 1024], whole
        {"threads", {"0", "1", "2", "1024", "1025", "-1", "18446744073709551616", "two", ""}},
        // [1, 2^20] MiB, whole; 1 MiB is too little for some grids over the log
        {"memory_budget_mb",
         {"4096", "64", "100000", "1", "1048576", "0", "1048577", "-1", "18446744073709551616",
          "1.5", "x", ""}},
    };
    return table;
}

std::string value_of(const OptionSet& set, const std::string& key, const std::string& fallback) {
    for (const auto& [k, v] : set)
        if (k == key) return v;
    return fallback;
}

/// Whether the options' own parser and checks take the set (steers the drawing only).
bool options_accept(const OptionSet& set) {
    samplemap::LearningOptions o;
    if (value_of(set, "radiuss", "") != "") return false;
    try {
        for (const auto& [key, value] : set)
            samplemap::set_learning_option(o, key, value);
        samplemap::validate(o);
    } catch (const samplemap::OptionError&) {
        return false;
    }
    return true;
}

/// Accepted sets whose optimisers would take long on the log's ~2,000 samples.
bool slow(const OptionSet& set) {
    samplemap::LearningOptions o;
    for (const auto& [key, value] : set)
        samplemap::set_learning_option(o, key, value);
    const bool heavy_optimiser =
        std::any_of(o.optimisers.begin(), o.optimisers.end(),
                    [](samplemap::Optimiser x) { return x != samplemap::Optimiser::KMeans; });
    // ogs at a fine resolution keeps a bit per cell of the bounding box: 1e-4 m takes seconds
    // and a gigabyte on this log.
    const double finest = o.size.empty() ? o.resolution : 0.01;
    if (o.reducer == samplemap::ReduceMethod::OccupancyGridSampling && finest < 0.01) return true;
    if (!heavy_optimiser) return false;
    const bool small_model =
        o.reducer &&
        ((!o.size.empty() && o.size != "auto" && o.size.back() != '%' && std::stod(o.size) <= 64) ||
         (o.size.empty() && o.reducer != samplemap::ReduceMethod::FarthestPoint &&
          (o.reducer == samplemap::ReduceMethod::IncrementalClustering ? o.radius : o.resolution) >=
              0.1));
    return !small_model || o.sigma > 1 || o.optimisers.size() > 2;
}

/// CSampleBasedMap's size is auto where its section picks none (its own test:
/// CSampleBasedMapIni.SizeFollowsTheDataUnlessTheSectionPicksIt), rawlog-reducer's and a
/// file's is none: such a set states size=auto, so that every door is asked the same.
void state_the_default_size(OptionSet& set) {
    const auto given = [&](const std::string& key) {
        return std::any_of(set.begin(), set.end(), [&](const auto& o) { return o.first == key; });
    };
    if (given("size")) return;
    samplemap::LearningOptions o;
    try {
        samplemap::set_learning_option(o, "reducer", value_of(set, "reducer", "gbs"));
    } catch (const samplemap::OptionError&) {
        return;  // refused for its reducer, whatever the size
    }
    const char* parameter = samplemap::size_parameter_name(o.reducer);
    if (o.reducer && !(parameter && given(parameter))) set.emplace_back("size", "auto");
}

OptionSet draw_set(std::mt19937_64& rng) {
    const auto& table = candidates();
    std::vector<std::string> keys;
    for (const auto& [key, values] : table)
        keys.push_back(key);
    for (;;) {
        std::shuffle(keys.begin(), keys.end(), rng);
        const std::size_t count = std::uniform_int_distribution<std::size_t>(1, 6)(rng);
        OptionSet set;
        for (std::size_t i = 0; i < count; ++i) {
            const std::vector<std::string>& values = table.at(keys[i]);
            // The first few candidates of each key are its ordinary values: favoured, so that a
            // fair share of the sets is accepted.
            const std::size_t typical = std::min<std::size_t>(3, values.size());
            const bool ordinary = std::bernoulli_distribution(0.6)(rng);
            const std::size_t pick =
                ordinary ? std::uniform_int_distribution<std::size_t>(0, typical - 1)(rng)
                         : std::uniform_int_distribution<std::size_t>(0, values.size() - 1)(rng);
            set.emplace_back(keys[i], values[pick]);
        }
        // Now and then a key no front door knows.
        if (std::bernoulli_distribution(0.03)(rng)) set.emplace_back("radiuss", "0.1");
        const std::string optimisers = value_of(set, "optimisers", "");
        if (optimisers.find("sa") != std::string::npos) {
            // Short annealing: an accepted sa_iterations becomes a small count.
            bool found = false;
            for (auto& [key, value] : set)
                if (key == "sa_iterations") {
                    found = true;
                    OptionSet probe = {{key, value}};
                    if (options_accept(probe) && (value == "0" || value.size() > 4))
                        value = std::to_string(std::uniform_int_distribution<int>(1, 1500)(rng));
                }
            if (!found)
                set.emplace_back("sa_iterations",
                                 std::to_string(std::uniform_int_distribution<int>(1, 1500)(rng)));
            std::shuffle(set.begin(), set.end(), rng);
        }
        state_the_default_size(set);
        if (options_accept(set) && slow(set)) continue;
        return set;
    }
}

/// The .ini text of `set`, the keys in the order drawn.
std::string ini_of(const OptionSet& set) {
    std::string ini = "[MetricMap]\nCSampleBasedMap_count=1\n[" + kSection + "]\n";
    for (const auto& [key, value] : set)
        ini += key + "=" + value + "\n";
    return ini;
}

struct Outcome {
    std::optional<std::string> refused;  ///< the key named, when refused
    std::string message;
    CSampleBasedMap::TLearningOptions options;  ///< when accepted
};

/// "...section S, key KEY: problem" -> KEY.
Outcome load_ini(const OptionSet& set) {
    Outcome outcome;
    try {
        mrpt::config::CConfigFileMemory config(ini_of(set));
        mrpt::maps::TSetOfMetricMapInitializers initializers;
        initializers.loadFromConfigFile(config, "MetricMap");
        mrpt::maps::CMultiMetricMap maps;
        maps.setListOfMaps(initializers);
        const auto map = maps.mapByClass<CSampleBasedMap>();
        if (!map) throw std::runtime_error("the .ini made no CSampleBasedMap");
        outcome.options = map->learningOptions;
    } catch (const std::exception& e) {
        outcome.message = e.what();
        const std::string head = "section " + kSection + ", key ";
        const std::size_t at = outcome.message.find(head);
        if (at == std::string::npos) {
            outcome.refused = "?";
        } else {
            const std::size_t from = at + head.size();
            outcome.refused = outcome.message.substr(from, outcome.message.find(':', from) - from);
        }
    }
    return outcome;
}

/// "FILE: corrupt .samplemap: option KEY: problem" -> KEY.
Outcome load_file(const OptionSet& set) {
    Outcome outcome;
    samplemap::test::Version2Contents contents;
    // Today's writers record every key; a file without fuzzy_rule or free_space predates the
    // key and keeps what it meant then (MapFile tests), which is not the .ini's default.
    for (const auto& [key, today] :
         {std::pair<std::string, std::string>{"fuzzy_rule", "global"}, {"free_space", "on"}}) {
        const bool names_it = std::any_of(set.begin(), set.end(),
                                          [&](const auto& option) { return option.first == key; });
        if (!names_it) contents.options.emplace_back(key, today);
    }
    contents.options.insert(contents.options.end(), set.begin(), set.end());
    const std::string path =
        write_file("options.samplemap",
                   samplemap::gzip_compress(samplemap::test::version_2_archive(contents)))
            .string();
    try {
        CSampleBasedMap map;
        map.loadFromFile(path);
        outcome.options = map.learningOptions;
    } catch (const samplemap::InputError& e) {
        outcome.message = e.what();
        const std::string head = path + ": corrupt .samplemap: option ";
        if (outcome.message.rfind(head, 0) != 0) {
            outcome.refused = "?";
        } else {
            outcome.refused = outcome.message.substr(
                head.size(), outcome.message.find(':', head.size()) - head.size());
        }
    }
    return outcome;
}

/// "rawlog-reducer reduce: --FLAG: problem (see ...)" -> FLAG.
std::string flag_named(const std::string& err) {
    const std::string head = "rawlog-reducer reduce: ";
    if (err.rfind(head, 0) != 0) return "?";
    return err.substr(head.size(), err.find(':', head.size()) - head.size());
}

/// Runs rawlog-reducer once per argument list, two at a time (the processes' start-up, not
/// their work, is most of a run here), each with its own output files.
std::vector<samplemap::test::CliResult> run_all(const std::vector<std::string>& arguments,
                                                const std::string& batch) {
    const fs::path dir = scratch_dir() / batch;
    fs::remove_all(dir);
    fs::create_directories(dir);
    for (std::size_t i = 0; i < arguments.size(); ++i) {
        const std::string job = (dir / std::to_string(i)).string();
        std::ofstream(job + ".sh")
            << shell_quoted(RAWLOG_REDUCER_EXE) << " " << arguments[i] << " >"
            << shell_quoted(job + ".out") << " 2>" << shell_quoted(job + ".err") << "\necho $? >"
            << shell_quoted(job + ".rc") << "\n";
    }
    const std::string command =
        "cd " + shell_quoted(dir.string()) + " && ls | grep '[.]sh$' | xargs -P 2 -n 1 sh";
    EXPECT_EQ(std::system(command.c_str()), 0) << command;
    std::vector<samplemap::test::CliResult> results(arguments.size());
    for (std::size_t i = 0; i < arguments.size(); ++i) {
        const std::string job = (dir / std::to_string(i)).string();
        const std::string rc = slurp(job + ".rc");
        // 128 + N: killed by signal N, which every check below rejects.
        results[i].exit_code = rc.empty() ? -1 : std::stoi(rc);
        if (results[i].exit_code > 128) results[i].exit_code = -1;
        results[i].out = slurp(job + ".out");
        results[i].err = slurp(job + ".err");
    }
    return results;
}

std::string describe(const OptionSet& set) {
    std::string out;
    for (const auto& [key, value] : set)
        out += " " + key + "=" + shell_quoted(value);
    return out;
}

/// One drawn set and what each front door made of it.
struct Case {
    OptionSet set;
    Outcome ini;
    /// The CLI's expected outcome: the key it must name (refused), exit 1 for no samples, or
    /// the map learn() gives (accepted).
    std::optional<std::string> refused_for_data;
    bool no_samples = false;
    std::optional<samplemap::LearnedMap> learned;
    std::string out;  // the CLI's map
};

TEST(OptionAgreement, FlagsIniAndFilesAcceptAndRefuseAlike) {
    const std::string intel = samplemap::test::carmen_log("intel");
    SAMPLEMAP_REQUIRE_FILE(intel);
    const auto start = std::chrono::steady_clock::now();

    // The key table covers every learning key, so a new key must be given candidates here.
    std::vector<std::string> keys, covered;
    for (const samplemap::LearningOptionKey& k : samplemap::learning_option_keys())
        keys.push_back(k.key);
    for (const auto& [key, values] : candidates())
        covered.push_back(key);
    std::sort(keys.begin(), keys.end());
    ASSERT_EQ(covered, keys);

    // A small real input: intel's first 12 scans, about 2,000 samples.
    std::string head;
    {
        std::istringstream lines(samplemap::read_input_file(intel));
        int scans = 0;
        for (std::string line; scans < 12 && std::getline(lines, line);)
            if (line.rfind("FLASER ", 0) == 0) {
                head += line + "\n";
                ++scans;
            }
    }
    const std::string input = write_file("intel-head.log", head).string();
    const samplemap::ScanLog log = samplemap::mrpt_adapter::read_log(input);
    const fs::path maps = scratch_dir() / "maps";
    fs::remove_all(maps);
    fs::create_directories(maps);

    // (b) the .ini through MRPT's factory and (c) a hand-made file, in-process; the learning
    // the CLI must repeat, in-process too.
    std::mt19937_64 rng(20261216);
    const int kSets = 150;
    std::vector<Case> cases(kSets);
    std::vector<std::string> reduce_arguments;
    for (int s = 0; s < kSets; ++s) {
        Case& c = cases[s];
        c.set = draw_set(rng);
        c.out = (maps / (std::to_string(s) + ".samplemap")).string();
        SCOPED_TRACE("set " + std::to_string(s) + ":" + describe(c.set));

        c.ini = load_ini(c.set);
        ASSERT_NE(c.ini.refused, std::optional<std::string>("?")) << c.ini.message;
        OptionSet recorded_set;  // threads and memory_budget_mb are not recorded in files
        for (const auto& pair : c.set)
            if (pair.first != "threads" && pair.first != "memory_budget_mb")
                recorded_set.push_back(pair);
        const Outcome ini_recorded =
            recorded_set.size() == c.set.size() ? c.ini : load_ini(recorded_set);
        const Outcome file = load_file(recorded_set);
        ASSERT_NE(file.refused, std::optional<std::string>("?")) << file.message;
        EXPECT_EQ(file.refused, ini_recorded.refused)
            << "file: " << file.message << "\nini: " << ini_recorded.message;
        if (!file.refused && !ini_recorded.refused) {
            EXPECT_TRUE(samplemap::same_recorded_options(file.options, ini_recorded.options));
        }

        // (a) the command line, flags in the order drawn (the aliases half the time).
        std::string arguments =
            "reduce " + shell_quoted(input) + " -o " + shell_quoted(c.out) + " --json --quiet";
        for (const auto& [key, value] : c.set) {
            std::string flag = flag_of(key);
            if (key == "reducer" && rng() % 2) flag = "--method";
            if (key == "optimisers" && rng() % 2) flag = "--optimise";
            arguments += " " + flag + " " + shell_quoted(value);
        }
        reduce_arguments.push_back(arguments);

        if (c.ini.refused) continue;
        const CSampleBasedMap::TLearningOptions& options = c.ini.options;
        if (samplemap::project(log, {0.0, options.max_range}).empty()) {
            c.no_samples = true;
            continue;
        }
        try {
            c.learned = samplemap::learn(log, options);
        } catch (const samplemap::OptionError& e) {
            c.refused_for_data = e.key();
        } catch (const std::exception& e) {
            ADD_FAILURE() << "learn() refused the options with no key named: " << e.what();
        }
    }

    // The CLI runs, then `info` of every map written.
    const auto reduced = run_all(reduce_arguments, "reduce");
    std::vector<std::string> info_arguments;
    std::vector<int> info_of;
    for (int s = 0; s < kSets; ++s)
        if (cases[s].learned && reduced[s].exit_code == 0) {
            info_arguments.push_back("info " + shell_quoted(cases[s].out) + " --json");
            info_of.push_back(s);
        }
    const auto infos = run_all(info_arguments, "info");
    std::map<int, samplemap::test::CliResult> info_by_set;
    for (std::size_t i = 0; i < info_of.size(); ++i)
        info_by_set[info_of[i]] = infos[i];

    int accepted = 0;
    std::map<std::string, int> refused_by_key, refused_for_data;
    for (int s = 0; s < kSets; ++s) {
        const Case& c = cases[s];
        const samplemap::test::CliResult& run = reduced[s];
        SCOPED_TRACE("set " + std::to_string(s) + ":" + describe(c.set));
        if (c.ini.refused && !candidates().count(*c.ini.refused)) {
            ++refused_by_key["unknown " + *c.ini.refused];
            EXPECT_EQ(run.exit_code, 2) << run.err;
            EXPECT_EQ(run.err.rfind("rawlog-reducer reduce: unknown option or extra argument: " +
                                        flag_of(*c.ini.refused) + " ",
                                    0),
                      0u)
                << run.err;
            EXPECT_FALSE(fs::exists(c.out));
            continue;
        }
        if (c.ini.refused || c.refused_for_data) {
            const std::string key = c.ini.refused ? *c.ini.refused : *c.refused_for_data;
            ++(c.ini.refused ? refused_by_key : refused_for_data)[key];
            EXPECT_EQ(run.exit_code, 2) << run.err;
            const std::string flag = flag_named(run.err);
            EXPECT_TRUE(flag == flag_of(key) || (key == "reducer" && flag == "--method") ||
                        (key == "optimisers" && flag == "--optimise"))
                << "CLI: " << run.err << "expected " << flag_of(key) << "; ini: " << c.ini.message;
            EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
            EXPECT_TRUE(run.out.empty()) << run.out;
            EXPECT_FALSE(fs::exists(c.out));
            continue;
        }
        if (c.no_samples) {
            ++refused_for_data["no samples"];
            EXPECT_EQ(run.exit_code, 1) << run.err;
            EXPECT_NE(run.err.find("no samples"), std::string::npos) << run.err;
            EXPECT_FALSE(fs::exists(c.out));
            continue;
        }
        if (!c.learned) continue;  // reported above
        ++accepted;
        ASSERT_EQ(run.exit_code, 0) << run.err;
        const samplemap::LearnedMap& learned = *c.learned;
        const CSampleBasedMap::TLearningOptions& options = c.ini.options;
        nlohmann::json recorded = nlohmann::json::object();
        for (const auto& [key, text] : samplemap::recorded_learning_options(options))
            recorded[key] = text;
        const auto json = parse_json(run.out);
        EXPECT_EQ(json.at("options"), recorded) << run.out;
        EXPECT_EQ(json.at("samples"), learned.samples.size());
        EXPECT_EQ(json.at("size"), learned.model.size());

        const samplemap::test::CliResult& info = info_by_set.at(s);
        ASSERT_EQ(info.exit_code, 0) << info.err;
        const auto described = parse_json(info.out);
        EXPECT_EQ(described.at("points"), learned.model.size()) << info.out;
        EXPECT_EQ(described.at("options"), recorded) << info.out;

        CSampleBasedMap map;
        map.loadFromFile(c.out);
        EXPECT_EQ(map.points(), learned.points());
        EXPECT_TRUE(samplemap::same_recorded_options(map.learningOptions, options));
        EXPECT_EQ(map.learningReport().parameter, learned.report.parameter);
    }

    const auto listed = [](const std::map<std::string, int>& counts) {
        std::string text;
        int total = 0;
        for (const auto& [key, count] : counts) {
            text += " " + key + "=" + std::to_string(count);
            total += count;
        }
        return std::to_string(total) + (text.empty() ? "" : " (" + text.substr(1) + ")");
    };
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf(
        "[ stats    ] %d sets, %d accepted; refused by key: %s; refused by the CLI for the "
        "data: %s; %.1f s\n",
        kSets, accepted, listed(refused_by_key).c_str(), listed(refused_for_data).c_str(), seconds);
    // The drawing must exercise both sides, and most keys' refusals.
    EXPECT_GE(accepted, kSets / 5);
    EXPECT_GE(static_cast<int>(refused_by_key.size()), 15);
}

/// Of several bad values the same key is named, whatever order each front door lists them in.
TEST(OptionAgreement, OfSeveralBadValuesTheFirstKeyIsNamedInAnyOrder) {
    const std::string input =
        write_file("tiny.log", "FLASER 3 1.0 2.0 3.0 0 0 0 0 0 0 1.0 h 1.0\n").string();
    const std::string out = (scratch_dir() / "never.samplemap").string();
    fs::remove(out);  // from an earlier run: this run must write nothing
    // Values are parsed in the option table's order (sigma before seed before threads), then
    // checked against their limits in that order: a value that is no number is named first.
    const std::vector<std::pair<OptionSet, std::string>> cases = {
        {{{"sigma", "abc"}, {"seed", "x"}, {"threads", "-1"}}, "sigma"},
        {{{"threads", "-1"}, {"seed", "x"}, {"sigma", "abc"}}, "sigma"},
        {{{"sigma", "5000"}, {"seed", "x"}}, "seed"},
        {{{"seed", "x"}, {"sigma", "5000"}}, "seed"},
        {{{"threads", "5000"}, {"sigma", "5000"}}, "threads"},
        {{{"threads", "5"}, {"sa_cooling", "1"}, {"sigma", "5000"}}, "sigma"},
    };
    for (const auto& [set, expected] : cases) {
        SCOPED_TRACE(describe(set));
        EXPECT_EQ(load_ini(set).refused, expected) << load_ini(set).message;
        OptionSet recorded_set;
        for (const auto& pair : set)
            if (pair.first != "threads") recorded_set.push_back(pair);
        // Without threads, the file names what the .ini names without it.
        EXPECT_EQ(load_file(recorded_set).refused, load_ini(recorded_set).refused);
        std::string arguments = "reduce " + shell_quoted(input) + " -o " + shell_quoted(out);
        for (const auto& [key, value] : set)
            arguments += " " + flag_of(key) + " " + shell_quoted(value);
        const auto run = rawlog_reducer(arguments);
        EXPECT_EQ(run.exit_code, 2);
        EXPECT_EQ(flag_named(run.err), flag_of(expected)) << run.err;
    }
}

}  // namespace
