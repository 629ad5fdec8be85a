// The core's .samplemap codec (io/map_file.h) against MRPT's archive of CSampleBasedMap: the
// same bytes both ways, today's layout written field by field with MRPT's own operators, and
// the older layouts read without MRPT.
#include "samplemap/io/map_file.h"

#include <gtest/gtest.h>
#include <mrpt/io/CMemoryStream.h>
#include <mrpt/serialization/CArchive.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "io/gzip.h"
#include "legacy_samplemap_archives.h"
#include "samplemap/io/file_reader.h"
#include "samplemap/io/input_error.h"
#include "samplemap/mrpt/CSampleBasedMap.h"
#include "samplemap/optimisers/optimise.h"
#include "scratch_files.h"

namespace {

using samplemap::StoredMap;
using samplemap::mrpt_adapter::CSampleBasedMap;

/// A small free space: a 20 x 11 cell grid with a free disc, tiles of every kind.
samplemap::FreeSpace example_free_space() {
    const Eigen::Vector2i cells(20, 11);
    std::vector<bool> free(static_cast<std::size_t>(cells.x() * cells.y()));
    for (int y = 0; y < cells.y(); ++y)
        for (int x = 0; x < cells.x(); ++x)
            free[static_cast<std::size_t>(x + cells.x() * y)] = std::hypot(x - 9, y - 5) < 7;
    samplemap::GridFrame frame;
    frame.resolution = 0.05;
    return samplemap::FreeSpace::from_cells(frame, {-4, 30}, cells, free, 0.125);
}

StoredMap example_map() {
    StoredMap map;
    map.points = {{1.5, -2.25}, {0.1, 0.2}, {1e-17, 3e5}};
    map.learning.sigma = 0.07;
    map.learning.reducer = samplemap::ReduceMethod::IncrementalClustering;
    map.learning.size = "5%";
    map.learning.optimisers = {samplemap::Optimiser::KMeans, samplemap::Optimiser::Annealing};
    map.learning.seed = 42;
    map.input = {"example.log", 1234};
    map.likelihood.mixture.sigma = 0.25;
    map.likelihood.decimation = 4;
    map.likelihood.mixture.lattice_step = 0.125;
    map.report.samples = 1234;
    map.report.parameter = 0.08;
    map.report.reducer_runs = 5;
    map.report.stages = {
        {samplemap::Optimiser::KMeans, 17, -200.5, -150.25, 0.0},
        {samplemap::Optimiser::Annealing, 5'000'000'000'123, -150.25, -149.0, 0.0}};
    map.report.log_likelihood = -149.0;
    map.report.squared_error = 0.003;
    map.report.free_space = example_free_space();
    return map;
}

void expect_same(const StoredMap& a, const StoredMap& b) {
    EXPECT_EQ(a.points, b.points);  // bit for bit
    EXPECT_TRUE(samplemap::same_recorded_options(a.learning, b.learning));
    EXPECT_EQ(a.input, b.input);
    EXPECT_EQ(a.likelihood, b.likelihood);
    EXPECT_EQ(a.report.samples, b.report.samples);
    EXPECT_EQ(a.report.parameter, b.report.parameter);
    EXPECT_EQ(a.report.reducer_runs, b.report.reducer_runs);
    ASSERT_EQ(a.report.stages.size(), b.report.stages.size());
    for (std::size_t i = 0; i < a.report.stages.size(); ++i) {
        EXPECT_EQ(a.report.stages[i].optimiser, b.report.stages[i].optimiser);
        EXPECT_EQ(a.report.stages[i].iterations, b.report.stages[i].iterations);
        EXPECT_EQ(a.report.stages[i].log_likelihood_before,
                  b.report.stages[i].log_likelihood_before);
        EXPECT_EQ(a.report.stages[i].log_likelihood_after, b.report.stages[i].log_likelihood_after);
    }
    EXPECT_EQ(a.report.log_likelihood, b.report.log_likelihood);
    EXPECT_EQ(a.report.squared_error, b.report.squared_error);
    EXPECT_EQ(a.report.free_space, b.report.free_space);
}

std::string gunzipped(const std::string& gzip) {
    const auto path = samplemap::test::write_file("gunzip.gz", gzip);
    return samplemap::read_input_file(path.string());
}

/// Version 3, or version 4 (version 3 and the free space), as the layout describes it, written
/// with MRPT's archive operators: the reference the core's encoder is held to. The options as
/// (key, value) text, by default those recorded.
std::string version_3_archive(const StoredMap& map,
                              const std::vector<std::pair<std::string, std::string>>& options,
                              std::uint8_t version = 3) {
    mrpt::io::CMemoryStream buffer;
    auto out = mrpt::serialization::archiveFrom(buffer);
    samplemap::test::begin_sample_map_object(out, version);
    out << static_cast<std::uint64_t>(map.points.size());
    for (const auto& p : map.points)
        out << p.x() << p.y();
    out << static_cast<std::uint32_t>(options.size());
    for (const auto& [key, value] : options)
        out << key << value;
    out << map.input.name << map.input.samples;
    samplemap::test::write_likelihood_options(out, map.likelihood);
    out << map.report.parameter << static_cast<std::int32_t>(map.report.reducer_runs)
        << static_cast<std::uint32_t>(map.report.stages.size());
    for (const auto& stage : map.report.stages)
        out << std::string(samplemap::optimiser_name(stage.optimiser)) << stage.iterations
            << stage.log_likelihood_before << stage.log_likelihood_after;
    out << map.report.log_likelihood << map.report.squared_error;
    if (version >= 4) {
        const auto& f = map.report.free_space;
        out << static_cast<std::uint8_t>(f.has_value());
        if (f) {
            out << f->frame().resolution << f->frame().origin.x() << f->frame().origin.y()
                << static_cast<std::int32_t>(f->first_cell().x())
                << static_cast<std::int32_t>(f->first_cell().y())
                << static_cast<std::int32_t>(f->cells().x())
                << static_cast<std::int32_t>(f->cells().y()) << f->occupied_radius();
            for (const auto* words : {&f->tiles().all_free, &f->tiles().mixed, &f->tiles().masks})
                for (const std::uint64_t w : *words)
                    out << w;
        }
    }
    return samplemap::test::end_sample_map_object(out, buffer);
}

std::string version_4_archive(const StoredMap& map) {
    return version_3_archive(map, samplemap::recorded_learning_options(map.learning), 4);
}

std::string mrpt_archive_of(const CSampleBasedMap& map) {
    mrpt::io::CMemoryStream buffer;
    mrpt::serialization::archiveFrom(buffer) << map;
    const auto* data = static_cast<const char*>(buffer.getRawBufferData());
    return std::string(data, data + buffer.getTotalBytesCount());
}

TEST(MapFile, TheCoreWritesTheVersion4LayoutByteForByte) {
    StoredMap map = example_map();
    const std::string file = samplemap::map_file_bytes(map);
    EXPECT_EQ(static_cast<unsigned char>(file[0]), 0x1f);  // gzip
    EXPECT_EQ(gunzipped(file), version_4_archive(map));
    const StoredMap read = samplemap::parse_map_file(version_4_archive(map), "v4");
    ASSERT_TRUE(read.report.free_space.has_value());
    EXPECT_EQ(*read.report.free_space, *map.report.free_space);
    map.report.free_space.reset();  // learned with free_space=off
    EXPECT_EQ(gunzipped(samplemap::map_file_bytes(map)), version_4_archive(map));
}

TEST(MapFile, MrptsArchiveOfTheMapIsTheCoresFile) {
    CSampleBasedMap mrpt_map;
    mrpt_map.setPoints({}, {});
    const StoredMap map = example_map();
    mrpt_map.loadFromData(gunzipped(samplemap::map_file_bytes(map)), "example.samplemap");
    expect_same(mrpt_map.toStoredMap(), map);
    // MRPT writes what the core writes, and the core reads what MRPT writes.
    const std::string archive = mrpt_archive_of(mrpt_map);
    EXPECT_EQ(archive, gunzipped(samplemap::map_file_bytes(map)));
    expect_same(samplemap::parse_map_file(archive, "mrpt.samplemap"), map);

    // MRPT's archive reads the core's bytes into a CSampleBasedMap.
    const std::string core = gunzipped(samplemap::map_file_bytes(map));
    mrpt::io::CMemoryStream stream;
    stream.assignMemoryNotOwn(core.data(), core.size());
    CSampleBasedMap read;
    mrpt::serialization::archiveFrom(stream) >> read;
    expect_same(read.toStoredMap(), map);
}

TEST(MapFile, TheCoreReadsTheOlderLayouts) {
    const std::vector<Eigen::Vector2d> points = {{1.5, -2.25}, {0.1, 0.2}};
    const StoredMap v0 =
        samplemap::parse_map_file(samplemap::test::binary_options_archive(points), "v0");
    EXPECT_EQ(v0.points, points);
    EXPECT_EQ(v0.learning.resolution, 0.1);
    EXPECT_EQ(v0.input, (samplemap::InputFingerprint{"old.log", 1234}));
    EXPECT_EQ(v0.likelihood, samplemap::MapLikelihoodOptions());
    // Written before the key fuzzy_rule: fuzzy k-means stopped each part on its own then.
    EXPECT_EQ(v0.learning.fuzzy_rule, samplemap::FuzzyRule::PerPart);

    CSampleBasedMap::TLikelihoodOptions likelihood;
    likelihood.decimation = 7;
    const StoredMap v1 = samplemap::parse_map_file(
        samplemap::test::binary_options_archive(points, likelihood), "v1");
    EXPECT_EQ(v1.likelihood, likelihood);
    EXPECT_TRUE(v1.report.stages.empty());
    EXPECT_EQ(v1.learning.fuzzy_rule, samplemap::FuzzyRule::PerPart);

    samplemap::test::Version2Contents contents;
    contents.options = {{"sigma", "0.07"}, {"optimisers", "sa"}};
    contents.stages = {{"sa", 2'000'000'000, -100.5, -90.25}};
    const StoredMap v2 =
        samplemap::parse_map_file(samplemap::test::version_2_archive(contents), "v2");
    EXPECT_EQ(v2.learning.sigma, 0.07);
    ASSERT_EQ(v2.report.stages.size(), 1u);
    EXPECT_EQ(v2.report.stages[0].iterations, 2'000'000'000u);
    EXPECT_EQ(v2.report.samples, contents.input_scans);
    EXPECT_EQ(v2.learning.fuzzy_rule, samplemap::FuzzyRule::PerPart);

    // Version 3 without the key, as written before it existed: the same. With it, as written.
    StoredMap v3 = example_map();
    v3.learning.optimisers = {samplemap::Optimiser::Fuzzy};
    auto options = samplemap::recorded_learning_options(v3.learning);
    // Version 3 files predate the free space's keys.
    options.erase(
        std::remove_if(options.begin(), options.end(),
                       [](const auto& option) { return option.first.rfind("free_space", 0) == 0; }),
        options.end());
    const auto rule = std::find_if(options.begin(), options.end(),
                                   [](const auto& option) { return option.first == "fuzzy_rule"; });
    ASSERT_NE(rule, options.end());
    EXPECT_EQ(rule->second, "global");
    EXPECT_EQ(samplemap::parse_map_file(version_3_archive(v3, options), "v3").learning.fuzzy_rule,
              samplemap::FuzzyRule::Global);
    rule->second = "alg42";
    EXPECT_EQ(samplemap::parse_map_file(version_3_archive(v3, options), "v3").learning.fuzzy_rule,
              samplemap::FuzzyRule::Alg42);
    options.erase(rule);
    EXPECT_EQ(samplemap::parse_map_file(version_3_archive(v3, options), "v3").learning.fuzzy_rule,
              samplemap::FuzzyRule::PerPart);

    // Files before version 4 have no free space, and say free_space=off whatever their keys.
    for (const StoredMap& old :
         {v0, v1, v2, samplemap::parse_map_file(version_3_archive(v3, options), "v3")}) {
        EXPECT_FALSE(old.report.free_space.has_value());
        EXPECT_FALSE(old.learning.free_space);
    }
}

TEST(MapFile, WritesAndReadsFilesAtomically) {
    const StoredMap map = example_map();
    const auto path = samplemap::test::scratch_dir() / "example.samplemap";
    samplemap::write_map_file(path.string(), map);
    // rawlog-reducer reading the same codec's files: SampleMapFiles.* (tests/cli) and
    // InstalledPackage.CoreConsumerWithoutMrpt.
    expect_same(samplemap::read_map_file(path.string()), map);
}

std::string error_of(const std::string& bytes) {
    try {
        samplemap::parse_map_file(bytes, "bad.samplemap");
    } catch (const samplemap::InputError& e) {
        return e.what();
    }
    return "(loaded)";
}

TEST(MapFile, RefusesAMissingEndFlagTrailingBytesAndOtherFiles) {
    const std::string raw = gunzipped(samplemap::map_file_bytes(example_map()));
    EXPECT_EQ(error_of(raw.substr(0, raw.size() - 1)),
              "bad.samplemap: corrupt .samplemap: truncated");
    std::string no_flag = raw;
    no_flag.back() = 'x';
    EXPECT_EQ(error_of(no_flag),
              "bad.samplemap: corrupt .samplemap: no end-of-object flag after "
              "the map, at byte " +
                  std::to_string(raw.size() - 1));
    EXPECT_EQ(error_of(raw + "more"),
              "bad.samplemap: corrupt .samplemap: 4 bytes follow the map "
              "that ends at byte " +
                  std::to_string(raw.size()));
    EXPECT_EQ(error_of(raw.substr(0, 1 + samplemap::kMapFileClass.size())),
              "bad.samplemap: corrupt .samplemap: truncated");
    EXPECT_EQ(error_of("FLASER 0\n"),
              "bad.samplemap: not a .samplemap file (no CSampleBasedMap archive)");
    EXPECT_FALSE(samplemap::is_map_file_data("FLASER 0\n"));
    EXPECT_TRUE(samplemap::is_map_file_data(raw));
}

TEST(MapFile, PointsBeyondTheLogsCoordinateBoundAreRefused) {
    StoredMap map = example_map();
    map.points = {{1e6, -1e6}, {-1e6, 1e6}};  // the bound itself is inside
    EXPECT_EQ(samplemap::parse_map_file(version_4_archive(map), "edge.samplemap").points,
              map.points);
    const double inf = std::numeric_limits<double>::infinity();
    const struct {
        double x, y;
        const char* problem;
    } cases[] = {{std::nextafter(1e6, inf), 0, "lies more than 1e6 m from the origin"},
                 {0, -std::nextafter(1e6, inf), "lies more than 1e6 m from the origin"},
                 {1e300, 1e300, "lies more than 1e6 m from the origin"},
                 {-1.7e308, 1.7e308, "lies more than 1e6 m from the origin"},
                 {inf, 0, "is not finite"},
                 {0, std::nan(""), "is not finite"}};
    for (const auto& c : cases) {
        map.points = {{1, 2}, {c.x, c.y}};
        EXPECT_EQ(error_of(version_4_archive(map)),
                  std::string("bad.samplemap: corrupt .samplemap: point 2 ") + c.problem)
            << c.x << " " << c.y;
    }
}

TEST(MapFile, AnOptionGivenTwiceIsRefusedNotTheLastTaken) {
    const StoredMap map = example_map();
    auto options = samplemap::recorded_learning_options(map.learning);
    options.emplace_back("sigma", "0.5");
    EXPECT_EQ(error_of(version_3_archive(map, options)),
              "bad.samplemap: corrupt .samplemap: option sigma: given twice");
}

TEST(MapFile, ADamagedClassNameIsNamedAsADamagedMap) {
    const std::string raw = gunzipped(samplemap::map_file_bytes(example_map()));
    std::string flipped = raw;
    flipped[1 + samplemap::kMapFileClass.size() - 1] ^= 0x01;  // CSampleBasedMap -> ...Maq
    EXPECT_FALSE(samplemap::is_map_file_data(flipped));
    EXPECT_TRUE(samplemap::is_map_file(flipped, "m.samplemap"));
    EXPECT_FALSE(samplemap::is_map_file(flipped, "m.ply"));
    EXPECT_EQ(error_of(flipped),
              "bad.samplemap: corrupt .samplemap: unknown class "
              "'samplemap::mrpt_adapter::CSampleBasedMaq' (expected "
              "samplemap::mrpt_adapter::CSampleBasedMap)");
}

TEST(MapFile, EveryDamagedByteSaysWhatIsWrongWithoutMrptsReport) {
    // Each byte of the framed map flipped in turn: loaded (a number changed within its
    // limits) or one line saying what is wrong, never MRPT's exception banner.
    const std::string raw = gunzipped(samplemap::map_file_bytes(example_map()));
    std::size_t refused = 0;
    for (std::size_t i = 0; i < raw.size(); ++i) {
        std::string damaged = raw;
        damaged[i] = static_cast<char>(~damaged[i]);
        const std::string message = error_of(damaged);
        if (message == "(loaded)") continue;
        ++refused;
        EXPECT_EQ(message.rfind("bad.samplemap: ", 0), 0u) << i << ": " << message;
        EXPECT_EQ(message.find("MRPT exception"), std::string::npos) << i << ": " << message;
        EXPECT_EQ(message.find('\n'), std::string::npos) << i << ": " << message;
    }
    EXPECT_GT(refused, raw.size() / 4);
}

TEST(MapFile, ASecondGzipMemberIsPartOfTheFileAndTrailingBytesAreNot) {
    const StoredMap map = example_map();
    const std::string file = samplemap::map_file_bytes(map);
    const auto read = [](const std::string& bytes) {
        try {
            samplemap::read_map_file(samplemap::test::write_file("m.samplemap", bytes).string());
        } catch (const samplemap::InputError& e) {
            return std::string(e.what());
        }
        return std::string("(loaded)");
    };
    // Concatenated gzip is one gzip file (RFC 1952): a member after the map is bytes after
    // the archive, refused as such; zero padding after the stream is not data.
    EXPECT_NE(read(file + samplemap::gzip_compress("more")).find("4 bytes follow the map"),
              std::string::npos);
    EXPECT_EQ(read(file + std::string(512, '\0')), "(loaded)");
    EXPECT_NE(read(file + "junk")
                  .find("bytes after the end of the gzip data at byte " +
                        std::to_string(file.size()) + " are neither"),
              std::string::npos);
}

}  // namespace
