// rawlog-reducer reduce end to end: the files it writes, and the mistakes it refuses.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "cli_runner.h"
#include "figure_files.h"
#include "io/output_files.h"
#include "samplemap/mrpt/CSampleBasedMap.h"
#include "samplemap/output/map_picture.h"
#include "test_data.h"

namespace {

namespace fs = std::filesystem;
using samplemap::test::parse_json;
using samplemap::test::rawlog_reducer;
using samplemap::test::scratch_dir;
using samplemap::test::slurp;
using samplemap::test::write_file;

// A small CARMEN log: 30 scans of an L-shaped corner from a robot moving along x.
std::string corner_log() {
    std::string log = "PARAM robot_front_laser_max 50.0 nohost 0\n";
    for (int s = 0; s < 30; ++s) {
        log += "FLASER 181";
        const double x = 0.1 * s;
        for (int b = 0; b < 181; ++b) {
            const double a = -1.5707963267948966 + b * 3.141592653589793 / 180;
            // wall y = 2 ahead-left, wall x = 5 ahead; robot faces +x
            const double to_front = a > -1.5 && std::cos(a) > 1e-6 ? (5 - x) / std::cos(a) : 1e9;
            const double to_left = std::sin(a) > 1e-6 ? 2.0 / std::sin(a) : 1e9;
            const double r = std::min({to_front, to_left, 50.0});
            log += " " + std::to_string(r);
        }
        log += " " + std::to_string(x) + " 0 0 " + std::to_string(x) + " 0 0 1.0 h 1.0\n";
    }
    return log;
}

TEST(ReduceCli, WritesTheMapAndItsExports) {
    const auto input = write_file("corner.log", corner_log()).string();
    const auto out = (scratch_dir() / "corner.samplemap").string();
    const auto run = rawlog_reducer("reduce '" + input + "' --method gbs --resolution 0.1 -o '" +
                                    out + "' --export ply,txt,png --json");
    ASSERT_EQ(run.exit_code, 0) << run.err;
    samplemap::mrpt_adapter::CSampleBasedMap map;
    map.loadFromFile(out);
    EXPECT_EQ(map.learningOptions.reducer, samplemap::ReduceMethod::GridSampling);
    EXPECT_EQ(map.learningOptions.resolution, 0.1);
    EXPECT_EQ(map.input().name, "corner.log");
    const std::size_t points = map.points().size();
    EXPECT_GT(points, 10u);
    const auto json = parse_json(run.out);
    EXPECT_EQ(json.at("samples"), map.input().samples) << run.out;
    EXPECT_EQ(json.at("size"), points) << run.out;
    EXPECT_EQ(json.at("reducer"), "gbs");
    EXPECT_EQ(json.at("resolution_m"), 0.1);
    EXPECT_EQ(json.at("options").at("resolution"), "0.1");
    EXPECT_EQ(json.at("outputs"),
              (std::vector<std::string>{out, (scratch_dir() / "corner.ply").string(),
                                        (scratch_dir() / "corner.txt").string(),
                                        (scratch_dir() / "corner.png").string()}));

    const std::string ply = slurp(scratch_dir() / "corner.ply");
    EXPECT_EQ(ply.rfind("ply\nformat binary_little_endian 1.0\n", 0), 0u);
    EXPECT_NE(ply.find("element vertex " + std::to_string(points) + "\n"), std::string::npos);
    const std::size_t header_end = ply.find("end_header\n") + 11;
    EXPECT_EQ(ply.size() - header_end, points * (3 * 8 + 3 * 4));
    EXPECT_EQ(slurp(scratch_dir() / "corner.png").substr(0, 8), "\x89PNG\r\n\x1a\n");
    const std::string txt = slurp(scratch_dir() / "corner.txt");
    EXPECT_EQ(static_cast<std::size_t>(std::count(txt.begin(), txt.end(), '\n')), points);
    for (const auto& entry : fs::directory_iterator(scratch_dir()))
        EXPECT_EQ(entry.path().string().find(".tmp."), std::string::npos) << entry.path();
}

TEST(ReduceCli, ExportsThePictureAsSvgAndPdf) {
    const auto input = write_file("corner.log", corner_log()).string();
    const auto out = (scratch_dir() / "corner.samplemap").string();
    const auto run = rawlog_reducer("reduce '" + input + "' --method ic --radius 0.2 -o '" + out +
                                    "' --export svg,pdf --json");
    ASSERT_EQ(run.exit_code, 0) << run.err;
    const auto json = parse_json(run.out);
    const int size = json.at("size").get<int>();
    EXPECT_GT(size, 10);
    const auto svg = samplemap::test::read_svg(slurp(scratch_dir() / "corner.svg"));
    ASSERT_TRUE(svg.parsed);
    EXPECT_EQ(svg.root, "svg");
    EXPECT_EQ(svg.paths_filled_with(samplemap::kMapPointColour), size);
    EXPECT_EQ(slurp(scratch_dir() / "corner.pdf").substr(0, 5), "%PDF-");
    EXPECT_EQ(json.at("outputs").at(1), (scratch_dir() / "corner.svg").string());

    // An input named as the SVG export would be is refused, untouched.
    const auto svg_input = write_file("m.svg", corner_log()).string();
    const auto refused =
        rawlog_reducer("reduce '" + svg_input + "' --method gbs -o '" +
                       (scratch_dir() / "m.samplemap").string() + "' --export svg");
    EXPECT_EQ(refused.exit_code, 2) << refused.err;
    EXPECT_EQ(slurp(svg_input), corner_log());
}

TEST(ReduceCli, SizeTargetingReportsWhatItFound) {
    const auto input = write_file("corner.log", corner_log()).string();
    const auto out = (scratch_dir() / "m.samplemap").string();
    const auto run =
        rawlog_reducer("reduce '" + input + "' --method ic --size 50 -o '" + out + "' --json");
    ASSERT_EQ(run.exit_code, 0) << run.err;
    const auto json = parse_json(run.out);
    EXPECT_EQ(json.at("target_size"), 50) << run.out;
    EXPECT_EQ(json.at("size"), 50) << run.out;
    EXPECT_GE(json.at("reducer_runs"), 1) << run.out;
    // The radius found is what the map file records, to the bit.
    samplemap::mrpt_adapter::CSampleBasedMap map;
    map.loadFromFile(out);
    ASSERT_TRUE(json.at("radius_m").is_number_float()) << run.out;
    EXPECT_GT(json.at("radius_m").get<double>(), 0.0);
    EXPECT_EQ(json.at("radius_m").get<double>(), map.learningReport().parameter);
    EXPECT_EQ(map.points().size(), 50u);
}

TEST(ReduceCli, OptimisersRaiseTheLikelihoodAndKeepTheSize) {
    const auto input = write_file("corner.log", corner_log()).string();
    const auto out = (scratch_dir() / "m.samplemap").string();
    const auto run = rawlog_reducer("reduce '" + input +
                                    "' --method fps --size 60 --optimise kmeans,fuzzy -o '" + out +
                                    "' --json --threads 1");
    ASSERT_EQ(run.exit_code, 0) << run.err;
    const auto json = parse_json(run.out);
    EXPECT_EQ(json.at("size"), 60) << run.out;
    const auto& stages = json.at("optimisers");
    ASSERT_EQ(stages.size(), 2u) << run.out;
    EXPECT_EQ(stages[0].at("name"), "kmeans");
    EXPECT_EQ(stages[1].at("name"), "fuzzy");
    // k-means from the farthest-point start, then fuzzy k-means from k-means' end; each ends
    // by snapping to samples, so fuzzy may lose a little of what its means gained.
    EXPECT_GT(stages[0].at("log_likelihood_after").get<double>(),
              stages[0].at("log_likelihood_before").get<double>());
    EXPECT_EQ(stages[1].at("log_likelihood_before").get<double>(),
              stages[0].at("log_likelihood_after").get<double>());
    EXPECT_GE(stages[0].at("iterations"), 1);
    EXPECT_GE(stages[1].at("iterations"), 1);
    samplemap::mrpt_adapter::CSampleBasedMap map;
    map.loadFromFile(out);
    EXPECT_EQ(map.learningOptions.optimisers,
              (std::vector<samplemap::Optimiser>{samplemap::Optimiser::KMeans,
                                                 samplemap::Optimiser::Fuzzy}));
    EXPECT_EQ(map.points().size(), 60u);
    EXPECT_EQ(rawlog_reducer("reduce '" + input + "' --method gbs --optimise nope -o '" + out + "'")
                  .exit_code,
              2);
}

// --fuzzy-iterations ends fuzzy k-means before epsilon does, and the file records it.
TEST(ReduceCli, FuzzyIterationsBoundFuzzyKMeans) {
    const auto input = write_file("corner.log", corner_log()).string();
    const auto out = (scratch_dir() / "m.samplemap").string();
    const auto run = rawlog_reducer("reduce '" + input +
                                    "' --method fps --size 60 --optimise fuzzy --epsilon 1e-9 "
                                    "--fuzzy-iterations 3 -o '" +
                                    out + "' --json");
    ASSERT_EQ(run.exit_code, 0) << run.err;
    const auto json = parse_json(run.out);
    ASSERT_EQ(json.at("optimisers").size(), 1u) << json;
    EXPECT_EQ(json.at("optimisers")[0].at("iterations"), 3);
    EXPECT_EQ(json.at("options").at("fuzzy_iterations"), "3");
    samplemap::mrpt_adapter::CSampleBasedMap map;
    map.loadFromFile(out);
    EXPECT_EQ(map.learningOptions.fuzzy_iterations, 3);
    EXPECT_EQ(rawlog_reducer("reduce '" + input +
                             "' --method fps --size 60 --optimise fuzzy --fuzzy-iterations 1000001 "
                             "-o '" +
                             out + "'")
                  .exit_code,
              2);
}

// The three stopping rules on seattle (fps 4,500, then k-means, then fuzzy k-means at the
// default ε = 1 cm and σ = 0.05 m): the map's log-likelihood and fuzzy k-means' iterations as
// an independent NumPy implementation of each rule gives them, and the rule in the file.
TEST(ReduceCli, FuzzyRulesGiveTheIndependentNumbersOnSeattle) {
    const std::string log = samplemap::test::carmen_log("seattle");
    SAMPLEMAP_REQUIRE_FILE(log);
    struct Expected {
        const char* rule;
        double log_likelihood;
        int iterations;
        samplemap::FuzzyRule stored;
    };
    for (const Expected& e : {Expected{"global", -288541.0, 56, samplemap::FuzzyRule::Global},
                              Expected{"alg42", -292712.8, 18, samplemap::FuzzyRule::Alg42},
                              Expected{"part", -289952.9, 25, samplemap::FuzzyRule::PerPart}}) {
        SCOPED_TRACE(e.rule);
        const auto out = (scratch_dir() / "seattle-rule.samplemap").string();
        const auto run = rawlog_reducer("reduce '" + log +
                                        "' --reducer fps --size 4500 --optimisers kmeans,fuzzy "
                                        "--fuzzy-rule " +
                                        e.rule + " -o '" + out + "' --json");
        ASSERT_EQ(run.exit_code, 0) << run.err;
        const auto json = parse_json(run.out);
        EXPECT_NEAR(json.at("log_likelihood").get<double>(), e.log_likelihood, 0.5) << run.out;
        ASSERT_EQ(json.at("optimisers").size(), 2u) << run.out;
        EXPECT_EQ(json.at("optimisers")[1].at("iterations"), e.iterations) << run.out;
        EXPECT_EQ(json.at("options").at("fuzzy_rule"), e.rule) << run.out;
        samplemap::mrpt_adapter::CSampleBasedMap map;
        map.loadFromFile(out);
        EXPECT_EQ(map.learningOptions.fuzzy_rule, e.stored);
    }
}

// An acceleration reaches the global rule's stop in fewer E-steps than plain EM (56 above) and no
// lower, is recorded in the map, and is refused under another rule.
TEST(ReduceCli, FuzzyAccelerationsStopSoonerAndNoLowerOnSeattle) {
    const std::string log = samplemap::test::carmen_log("seattle");
    SAMPLEMAP_REQUIRE_FILE(log);
    const auto out = (scratch_dir() / "seattle-accelerated.samplemap").string();
    const std::string reduce =
        "reduce '" + log + "' --reducer fps --size 4500 --optimisers kmeans,fuzzy -o '" + out + "'";
    for (const auto& [name, stored] :
         {std::pair<std::string, samplemap::FuzzyAcceleration>{
              "squarem", samplemap::FuzzyAcceleration::Squarem},
          {"local-squarem", samplemap::FuzzyAcceleration::LocalSquarem},
          {"quasi-newton", samplemap::FuzzyAcceleration::QuasiNewton}}) {
        SCOPED_TRACE(name);
        const auto run = rawlog_reducer(reduce + " --fuzzy-acceleration " + name + " --json");
        ASSERT_EQ(run.exit_code, 0) << run.err;
        const auto json = parse_json(run.out);
        const auto& fuzzy = json.at("optimisers").at(1);
        EXPECT_LT(fuzzy.at("iterations").get<int>(), 56) << run.out;
        EXPECT_GE(fuzzy.at("log_likelihood_after").get<double>(), -288541.0 - 0.5) << run.out;
        EXPECT_EQ(json.at("options").at("fuzzy_acceleration"), name) << run.out;
        samplemap::mrpt_adapter::CSampleBasedMap map;
        map.loadFromFile(out);
        EXPECT_EQ(map.learningOptions.fuzzy_acceleration, stored);
    }
    const std::string before = slurp(out);
    const auto refused = rawlog_reducer(reduce + " --fuzzy-rule part --fuzzy-acceleration squarem");
    EXPECT_EQ(refused.exit_code, 2) << refused.err;
    EXPECT_NE(refused.err.find("--fuzzy-acceleration"), std::string::npos) << refused.err;
    EXPECT_EQ(slurp(out), before);  // the map of the last accepted run is kept
}

TEST(ReduceCli, AnnealingIsSeededAndRaisesTheLikelihood) {
    const auto input = write_file("corner.log", corner_log()).string();
    const auto a = (scratch_dir() / "a.samplemap").string(),
               b = (scratch_dir() / "b.samplemap").string();
    nlohmann::json json;
    for (const auto& out : {a, b}) {
        const auto run =
            rawlog_reducer("reduce '" + input +
                           "' --method fps --size 40 --optimise sa --sa-iterations 3000 "
                           "--seed 4 --json -o '" +
                           out + "'");
        ASSERT_EQ(run.exit_code, 0) << run.err;
        json = parse_json(run.out);
    }
    EXPECT_EQ(slurp(a), slurp(b));
    ASSERT_EQ(json.at("optimisers").size(), 1u) << json;
    const auto& sa = json.at("optimisers")[0];
    EXPECT_EQ(sa.at("name"), "sa");
    EXPECT_EQ(sa.at("iterations"), 3000);
    // Annealing returns the best map it saw, the start included.
    EXPECT_GE(sa.at("log_likelihood_after").get<double>(),
              sa.at("log_likelihood_before").get<double>());
    EXPECT_EQ(json.at("options").at("seed"), "4");
    EXPECT_EQ(json.at("options").at("sa_iterations"), "3000");
    for (const std::string bad : {" --sa-cooling 1", " --sa-proposal far", " --sa-acceptance 0"})
        EXPECT_EQ(rawlog_reducer("reduce '" + input + "' --method fps --size 40 --optimise sa" +
                                 bad + " -o '" + a + "'")
                      .exit_code,
                  2)
            << bad;
}

TEST(ReduceCli, SameSeedSameMap) {
    const auto input = write_file("corner.log", corner_log()).string();
    const auto a = (scratch_dir() / "a.samplemap").string(),
               b = (scratch_dir() / "b.samplemap").string();
    for (const auto& out : {a, b})
        ASSERT_EQ(rawlog_reducer("reduce '" + input + "' --method fps --size 40 --seed 9 -o '" +
                                 out + "'")
                      .exit_code,
                  0);
    EXPECT_EQ(slurp(a), slurp(b));
}

// -o names a stem, as the help says: OUT.samplemap, and OUT.<format> for each export.
TEST(ReduceCli, OutputIsAStemOfTheMapAndItsExports) {
    const auto input = write_file("corner.log", corner_log()).string();
    const fs::path dir = scratch_dir();
    const auto run = rawlog_reducer("reduce '" + input + "' --method gbs -o '" +
                                    (dir / "demo-icp").string() + "' --export ply,png --json");
    ASSERT_EQ(run.exit_code, 0) << run.err;
    EXPECT_EQ(parse_json(run.out).at("outputs"),
              (std::vector<std::string>{(dir / "demo-icp.samplemap").string(),
                                        (dir / "demo-icp.ply").string(),
                                        (dir / "demo-icp.png").string()}));
    EXPECT_FALSE(fs::exists(dir / "demo-icp"));
    samplemap::mrpt_adapter::CSampleBasedMap map;
    map.loadFromFile((dir / "demo-icp.samplemap").string());
    EXPECT_GT(map.points().size(), 10u);
    EXPECT_TRUE(fs::exists(dir / "demo-icp.ply"));
    EXPECT_TRUE(fs::exists(dir / "demo-icp.png"));

    // A name ending in .samplemap is the map's; any other extension is part of the stem.
    const auto named = rawlog_reducer("reduce '" + input + "' --method gbs -o '" +
                                      (dir / "m.samplemap").string() + "' --export txt --json");
    ASSERT_EQ(named.exit_code, 0) << named.err;
    EXPECT_EQ(parse_json(named.out).at("outputs"),
              (std::vector<std::string>{(dir / "m.samplemap").string(), (dir / "m.txt").string()}));
    const auto dotted =
        rawlog_reducer("reduce '" + input + "' --method gbs -o '" + (dir / "m.v2").string() + "'");
    ASSERT_EQ(dotted.exit_code, 0) << dotted.err;
    EXPECT_TRUE(fs::exists(dir / "m.v2.samplemap"));

    for (const std::string& folder : {dir.string() + "/", (dir / ".samplemap").string()}) {
        const auto refused =
            rawlog_reducer("reduce '" + input + "' --method gbs -o '" + folder + "'");
        EXPECT_EQ(refused.exit_code, 2) << folder;
        EXPECT_EQ(refused.err, "rawlog-reducer reduce: -o: '" + folder +
                                   "' names a folder, not a map file (see rawlog-reducer reduce "
                                   "--help)\n");
    }
}

TEST(ReduceCli, NeverOverwritesTheInput) {
    const std::string log = corner_log();
    const auto input = write_file("corner.samplemap", log).string();
    for (const std::string& out : {input, input.substr(0, input.size() - 10)}) {
        const auto run = rawlog_reducer("reduce '" + input + "' --method gbs -o '" + out + "'");
        EXPECT_EQ(run.exit_code, 2) << out;
        EXPECT_NE(run.err.find("would overwrite the input"), std::string::npos) << run.err;
        EXPECT_EQ(slurp(input), log);
    }
    // …not even through an export's name: corner.samplemap's PLY export would be corner.ply.
    const auto ply_input = write_file("corner.ply", log).string();
    const auto out = (scratch_dir() / "corner.samplemap").string();
    EXPECT_EQ(
        rawlog_reducer("reduce '" + ply_input + "' --method gbs -o '" + out + "' --export ply")
            .exit_code,
        2);
    EXPECT_EQ(slurp(ply_input), log);
}

TEST(ReduceCli, LeavesNoPartialOutputWhenAWriteFails) {
    const auto input = write_file("corner.log", corner_log()).string();
    const auto out = (scratch_dir() / "x.samplemap").string();
    fs::create_directories(scratch_dir() / "x.png");  // the PNG export's path is a directory
    const auto run =
        rawlog_reducer("reduce '" + input + "' --method gbs -o '" + out + "' --export ply,png");
    EXPECT_EQ(run.exit_code, 1) << run.err;
    EXPECT_NE(run.err.find("x.png"), std::string::npos) << run.err;
    EXPECT_FALSE(fs::exists(out));
    EXPECT_FALSE(fs::exists(scratch_dir() / "x.ply"));
    for (const auto& entry : fs::directory_iterator(scratch_dir()))
        EXPECT_EQ(entry.path().string().find(".tmp."), std::string::npos) << entry.path();
}

TEST(ReduceCli, RefusesBadOptions) {
    const auto input = write_file("corner.log", corner_log()).string();
    const auto out = " -o '" + (scratch_dir() / "m.samplemap").string() + "'";
    const std::string base = "reduce '" + input + "'";
    for (const std::string& bad : std::vector<std::string>{
             " --method fps" + out, " --method xyz" + out, " --method gbs",
             " --method gbs --size 0" + out, " --method gbs --size 101%" + out,
             " --method gbs --resolution -1" + out, " --method ogs --threshold 2" + out,
             " --method gbs --export jpg" + out, " --method gbs --export SVG" + out,
             " --method gbs --origin 1" + out, " --method ic --size 999999" + out}) {
        const auto run = rawlog_reducer(base + bad);
        EXPECT_EQ(run.exit_code, 2) << bad << "\n" << run.err;
        EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
    }
    EXPECT_FALSE(fs::exists(scratch_dir() / "m.samplemap"));
}

TEST(ReduceCli, IntelAtTheThesisResolution) {
    const std::string intel = samplemap::test::carmen_log("intel");
    SAMPLEMAP_REQUIRE_FILE(intel);
    const auto out = (scratch_dir() / "intel.samplemap").string();
    const auto run = rawlog_reducer("reduce '" + intel + "' --method ogs -o '" + out + "' --json");
    ASSERT_EQ(run.exit_code, 0) << run.err;
    EXPECT_EQ(parse_json(run.out).at("samples"), 155648) << run.out;
}

TEST(ReduceCli, InfoDescribesTheMapAndRefusesADamagedOne) {
    const auto input = write_file("corner.log", corner_log()).string();
    const auto out = (scratch_dir() / "corner.samplemap").string();
    ASSERT_EQ(
        rawlog_reducer("reduce '" + input + "' --method ic --radius 0.2 --seed 4 -o '" + out + "'")
            .exit_code,
        0);
    samplemap::mrpt_adapter::CSampleBasedMap map;
    map.loadFromFile(out);
    const auto info = rawlog_reducer("info '" + out + "' --json");
    ASSERT_EQ(info.exit_code, 0) << info.err;
    const auto json = parse_json(info.out);
    EXPECT_EQ(json.at("format"), "samplemap");
    EXPECT_EQ(json.at("points"), map.points().size()) << info.out;
    EXPECT_EQ(json.at("pipeline"), "ic radius=0.2 seed=4 max_range=10") << info.out;
    EXPECT_EQ(json.at("learned_from"), "corner.log");
    EXPECT_EQ(json.at("learned_from_samples"), map.input().samples);
    EXPECT_EQ(json.at("radius_m"), 0.2);
    EXPECT_EQ(json.at("options").at("reducer"), "ic");
    EXPECT_EQ(json.at("options").at("radius"), "0.2");
    EXPECT_EQ(json.at("options").at("seed"), "4");

    const std::string bytes = slurp(out);
    const auto cut = write_file("cut.samplemap", bytes.substr(0, bytes.size() / 2)).string();
    const auto damaged = rawlog_reducer("info '" + cut + "'");
    EXPECT_EQ(damaged.exit_code, 1);
    EXPECT_EQ(damaged.err, "rawlog-reducer: error: " + cut + ": truncated gzip file\n");
    EXPECT_TRUE(damaged.out.empty());
}

}  // namespace
