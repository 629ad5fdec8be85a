// A .samplemap written by CSampleBasedMap, read back by the app's info.
#include <gtest/gtest.h>

#include <cstdint>
#include <string>

#include "cli_runner.h"
#include "samplemap/io/map_file.h"
#include "samplemap/learning/learn.h"
#include "samplemap/mrpt/CSampleBasedMap.h"
#include "test_data.h"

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

// info tells whether a map can say where the free space is, and how large and heavy that is: the
// figures of the model the file stores, or "none" for a map learned without it.
TEST(SampleMapFiles, InfoDescribesTheStoredFreeSpace) {
    using samplemap::test::rawlog_reducer;
    using samplemap::test::shell_quoted;
    const std::string log = samplemap::test::carmen_log("intel");
    SAMPLEMAP_REQUIRE_FILE(log);
    const std::string with = (samplemap::test::scratch_dir() / "intel-free.samplemap").string();
    const std::string without =
        (samplemap::test::scratch_dir() / "intel-nofree.samplemap").string();
    ASSERT_EQ(rawlog_reducer("reduce " + shell_quoted(log) + " --reducer ic --size 5% --quiet -o " +
                             shell_quoted(with))
                  .exit_code,
              0);
    ASSERT_EQ(rawlog_reducer("reduce " + shell_quoted(log) +
                             " --reducer ic --size 5% --free-space off --quiet -o " +
                             shell_quoted(without))
                  .exit_code,
              0);

    const samplemap::StoredMap stored = samplemap::read_map_file(with);
    ASSERT_TRUE(stored.report.free_space.has_value());
    const samplemap::FreeSpace& free_space = *stored.report.free_space;
    const auto json = rawlog_reducer("info --json " + shell_quoted(with));
    ASSERT_EQ(json.exit_code, 0) << json.err;
    const auto described = samplemap::test::parse_json(json.out)["free_space"];
    EXPECT_EQ(described["free_cells"].get<std::uint64_t>(), free_space.free_cells());
    EXPECT_GT(free_space.free_cells(), 0u);
    EXPECT_EQ(described["resolution_m"].get<double>(), free_space.frame().resolution);
    EXPECT_DOUBLE_EQ(described["free_area_m2"].get<double>(),
                     static_cast<double>(free_space.free_cells()) * free_space.frame().resolution *
                         free_space.frame().resolution);
    EXPECT_EQ(described["occupied_radius_m"].get<double>(), free_space.occupied_radius());
    EXPECT_EQ(described["bytes"].get<std::size_t>(), free_space.memory_bytes());
    const auto text = rawlog_reducer("info " + shell_quoted(with));
    ASSERT_EQ(text.exit_code, 0) << text.err;
    EXPECT_NE(text.out.find("  free space       " + std::to_string(free_space.free_cells()) +
                            " cells of 0.05 m free"),
              std::string::npos)
        << text.out;

    const auto none_json = rawlog_reducer("info --json " + shell_quoted(without));
    ASSERT_EQ(none_json.exit_code, 0) << none_json.err;
    EXPECT_TRUE(samplemap::test::parse_json(none_json.out)["free_space"].is_null());
    const auto none_text = rawlog_reducer("info " + shell_quoted(without));
    EXPECT_NE(none_text.out.find("  free space       none"), std::string::npos) << none_text.out;
}

}  // namespace
