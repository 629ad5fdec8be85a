// A .samplemap written by CSampleBasedMap, read back by the app's info.
#include <gtest/gtest.h>

#include <cstdint>
#include <string>

#include "cli_runner.h"
#include "samplemap/learning/learn.h"
#include "samplemap/mrpt/CSampleBasedMap.h"

namespace {

using samplemap::mrpt_adapter::CSampleBasedMap;

// Simulated annealing may run up to 10^15 moves: the count survives the file, info and JSON.
TEST(SampleMapFiles, IterationCountsBeyond32BitsSurviveTheFileAndInfo) {
    samplemap::LearnedMap learned;
    learned.samples.points = {{0.5, 1.0}, {2.0, -1.0}};
    learned.model = {0, 1};
    const std::uint64_t moves = 5'000'000'000'123;
    learned.report.stages.push_back({samplemap::Optimiser::Annealing, moves, -10.0, -5.0, 0.0});
    CSampleBasedMap map;
    map.setLearnedMap(learned, {}, "long.log");
    const std::string path = (samplemap::test::scratch_dir() / "long.samplemap").string();
    map.saveToFile(path);
    CSampleBasedMap loaded;
    loaded.loadFromFile(path);
    ASSERT_EQ(loaded.learningReport().stages.size(), 1u);
    EXPECT_EQ(loaded.learningReport().stages[0].iterations, moves);

    const samplemap::test::CliResult text =
        samplemap::test::rawlog_reducer("info " + samplemap::test::shell_quoted(path));
    ASSERT_EQ(text.exit_code, 0) << text.err;
    EXPECT_NE(text.out.find("5000000000123 iterations"), std::string::npos) << text.out;
    const samplemap::test::CliResult json =
        samplemap::test::rawlog_reducer("info --json " + samplemap::test::shell_quoted(path));
    ASSERT_EQ(json.exit_code, 0) << json.err;
    EXPECT_EQ(
        samplemap::test::parse_json(json.out)["optimisers"][0]["iterations"].get<std::uint64_t>(),
        moves);
}

}  // namespace
