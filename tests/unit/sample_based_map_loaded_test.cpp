// A learned map loaded into MRPT stays the map: created from .ini text with file=, filled and
// cleared as pf-localization fills its maps, it keeps the file's points (or, with
// on_insert=append, adds the points it learns that it does not hold yet). Also the points-map
// accessors and the .samplemap that saveMetricMapRepresentationToFile() writes.
#include <gtest/gtest.h>
#include <mrpt/maps/CMultiMetricMap.h>
#include <mrpt/maps/CSimpleMap.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/obs/CSensoryFrame.h>

#include <algorithm>
#include <filesystem>

#include "io/output_files.h"
#include "metric_maps_from_ini.h"
#include "samplemap/mrpt/CSampleBasedMap.h"
#include "samplemap/mrpt/log_reader.h"
#include "scratch_files.h"
#include "test_data.h"

namespace {

using samplemap::mrpt_adapter::CSampleBasedMap;
namespace fs = std::filesystem;

const std::string kMalaga = samplemap::test::mrpt_dataset("malaga-cs-fac-building.simplemap.gz");
const char* const kInsertionNotice = "inserted scans are ignored";

using samplemap::test::error_of;
using samplemap::test::maps_from_ini;

std::string ini_with_file(const std::string& path, const std::string& creation_extra = "") {
    return "[MetricMap]\nCSampleBasedMap_count=1\n"
           "[MetricMap_CSampleBasedMap_00_creationOpts]\nfile=" +
           path + "\n" + creation_extra;
}

std::size_t occurrences(const std::string& text, const std::string& what) {
    std::size_t n = 0;
    for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1))
        ++n;
    return n;
}

/// A map learned from Malaga by grid sampling, saved to a scratch file.
struct CSampleBasedMapLoaded : ::testing::Test {
    fs::path dir = samplemap::test::scratch_dir();
    std::string path = (dir / "malaga.samplemap").string();
    mrpt::maps::CSimpleMap simplemap;
    CSampleBasedMap learned;

    void SetUp() override {
        SAMPLEMAP_REQUIRE_FILE(kMalaga);
        simplemap.loadFromFile(kMalaga);
        learned.learningOptions.reducer = samplemap::ReduceMethod::GridSampling;
        learned.learningOptions.resolution = 0.2;
        learned.loadFromProbabilisticPosesAndObservations(simplemap);
        learned.learn();
        ASSERT_GT(learned.size(), 500u);
        learned.saveToFile(path);
    }
};

TEST_F(CSampleBasedMapLoaded, SurviveFillingAndClearingAsPfLocalizationDoesIt) {
    auto maps = maps_from_ini(ini_with_file(path));
    const auto map = maps.mapByClass<CSampleBasedMap>();
    ASSERT_TRUE(map);
    EXPECT_TRUE(map->isLoaded());
    ASSERT_EQ(map->points(), learned.points());

    // pf-localization with map_file=*.simplemap: clear(), then every observation inserted.
    testing::internal::CaptureStderr();
    maps.loadFromProbabilisticPosesAndObservations(simplemap);
    const std::string said = testing::internal::GetCapturedStderr();
    EXPECT_EQ(occurrences(said, kInsertionNotice), 1u) << said;
    EXPECT_NE(said.find(path), std::string::npos) << said;
    EXPECT_FALSE(map->hasPendingScans());
    EXPECT_EQ(map->points(), learned.points());
    EXPECT_EQ(map->input(), learned.input());
    EXPECT_EQ(map->learningOptions, learned.learningOptions);

    maps.clear();
    EXPECT_EQ(map->points(), learned.points());
    EXPECT_FALSE(map->isEmpty());

    // A map that takes no insertions at all (enableObservationInsertion=false) keeps them too.
    auto closed = maps_from_ini(ini_with_file(path, "enableObservationInsertion=false\n"));
    closed.loadFromProbabilisticPosesAndObservations(simplemap);
    EXPECT_EQ(closed.mapByClass<CSampleBasedMap>()->points(), learned.points());
}

TEST_F(CSampleBasedMapLoaded, AppendingTheMapsOwnScansAddsNoPoint) {
    // As pf-localization fills its maps from map_file=: clear(), then every frame inserted.
    auto maps = maps_from_ini(ini_with_file(path, "on_insert=append\n"));
    const auto map = maps.mapByClass<CSampleBasedMap>();
    ASSERT_TRUE(map);
    ASSERT_EQ(map->loadedMapInsertion, CSampleBasedMap::TLoadedMapInsertion::Append);
    maps.loadFromProbabilisticPosesAndObservations(simplemap);
    EXPECT_TRUE(map->hasPendingScans());
    // The same scans learn the same points, each already in the map.
    EXPECT_EQ(map->size(), learned.size());
    EXPECT_EQ(map->points(), learned.points());
    EXPECT_EQ(map->input().samples, 2 * learned.input().samples);  // it saw the data twice

    maps.clear();  // the inserted scans go, the loaded points stay
    EXPECT_FALSE(map->hasPendingScans());
    EXPECT_EQ(map->points(), learned.points());
}

TEST_F(CSampleBasedMapLoaded, AppendAddsThePointsNewScansLearnAndOnlyThose) {
    // A map learned from the first half of the frames, then appended all of them.
    mrpt::maps::CSimpleMap first_half;
    for (std::size_t i = 0; i < simplemap.size() / 2; ++i) {
        const auto& [pose, frame] = simplemap.get(i);
        first_half.insert(pose, frame);
    }
    CSampleBasedMap half;
    half.learningOptions = learned.learningOptions;
    half.loadFromProbabilisticPosesAndObservations(first_half);
    const std::string half_path = (dir / "half.samplemap").string();
    half.saveToFile(half_path);

    auto maps = maps_from_ini(ini_with_file(half_path, "on_insert=append\n"));
    const auto map = maps.mapByClass<CSampleBasedMap>();
    ASSERT_TRUE(map);
    maps.loadFromProbabilisticPosesAndObservations(simplemap);

    // The loaded points, then those the whole log learns (learned) that equal none of them.
    std::vector<Eigen::Vector2d> expected = half.points();
    std::size_t already_held = 0;
    for (const Eigen::Vector2d& p : learned.points()) {
        const bool held =
            std::find(half.points().begin(), half.points().end(), p) != half.points().end();
        already_held += held;
        if (!held) expected.push_back(p);
    }
    EXPECT_GT(already_held, 0u);                       // the shared half adds nothing
    EXPECT_GT(expected.size(), half.points().size());  // the other half adds points
    EXPECT_EQ(map->points(), expected);
    EXPECT_EQ(map->input().samples, half.input().samples + learned.input().samples);
}

TEST_F(CSampleBasedMapLoaded, LoadFromFileMakesALoadedMapAndSetPointsOneThatIsNot) {
    CSampleBasedMap map;
    map.loadFromFile(path);
    EXPECT_TRUE(map.isLoaded());
    const auto& [pose, frame] = simplemap.get(3);
    const auto scan = frame->getObservationByClass<mrpt::obs::CObservation2DRangeScan>();
    ASSERT_TRUE(scan);
    testing::internal::CaptureStderr();
    EXPECT_FALSE(map.insertObservation(*scan, pose->getMeanVal()));
    EXPECT_FALSE(map.insertObservation(*scan, pose->getMeanVal()));
    EXPECT_EQ(occurrences(testing::internal::GetCapturedStderr(), kInsertionNotice), 1u);
    map.clear();
    EXPECT_EQ(map.points(), learned.points());

    map.setPoints({{1, 2}}, {"one", 1});
    EXPECT_FALSE(map.isLoaded());
    EXPECT_TRUE(map.insertObservation(*scan, pose->getMeanVal()));
    map.clear();
    EXPECT_TRUE(map.isEmpty());
}

TEST(CSampleBasedMapIni, OnInsertNeedsAFileAndAKnownValue) {
    const std::string without_file = error_of([] {
        maps_from_ini(
            "[MetricMap]\nCSampleBasedMap_count=1\n"
            "[MetricMap_CSampleBasedMap_00_creationOpts]\non_insert=append\n");
    });
    EXPECT_NE(without_file.find("key on_insert: applies to a map loaded from file="),
              std::string::npos)
        << without_file;
    const std::string bad_value =
        error_of([] { maps_from_ini(ini_with_file("any.samplemap", "on_insert=keep\n")); });
    EXPECT_NE(bad_value.find("key on_insert: expected ignore or append, got 'keep'"),
              std::string::npos)
        << bad_value;
}

// --- as a points map ------------------------------------------------------------------------

TEST(CSampleBasedMapPointsAccess, SizeAndGetPointReadThePointsAsCSimplePointsMapDoes) {
    CSampleBasedMap map;
    map.setPoints({{0.5, -1.25}, {1.0 / 3, 2e5}, {-7, 0}}, {"three", 3});
    const mrpt::maps::CSimplePointsMap& floats = *map.getAsSimplePointsMap();
    ASSERT_EQ(map.size(), 3u);
    ASSERT_EQ(floats.size(), map.size());
    for (std::size_t i = 0; i < map.size(); ++i) {
        double x = 0, y = 0, z = 1;
        map.getPoint(i, x, y, z);
        EXPECT_EQ(x, map.points()[i].x());
        EXPECT_EQ(y, map.points()[i].y());
        EXPECT_EQ(z, 0.0);
        float fx = 0, fy = 0, fz = 1, px = 0, py = 0;
        map.getPoint(i, fx, fy, fz);
        floats.getPoint(i, px, py);
        EXPECT_EQ(fx, px);
        EXPECT_EQ(fy, py);
        EXPECT_EQ(fz, 0.0f);
        mrpt::math::TPoint2D p2;
        mrpt::math::TPoint3D p3;
        map.getPoint(i, p2);
        map.getPoint(i, p3);
        EXPECT_EQ(p2.x, x);
        EXPECT_EQ(p3.y, y);
    }
    double x = 0, y = 0;
    EXPECT_THROW(map.getPoint(3, x, y), std::out_of_range);
    EXPECT_EQ(CSampleBasedMap().size(), 0u);
}

// --- the .samplemap among MRPT's representation files ------------------------------------------

TEST(CSampleBasedMapRepresentation, WritesASampleMapThatLoadsBackAllOrNothing) {
    const fs::path dir = samplemap::test::scratch_dir();
    CSampleBasedMap map;
    map.learningOptions.sigma = 0.07;
    map.likelihoodOptions.decimation = 3;
    map.setPoints({{0, 0}, {1, 0.5}, {2, 1}}, {"three", 3});
    const std::string prefix = (dir / "map").string();
    map.saveMetricMapRepresentationToFile(prefix);
    CSampleBasedMap loaded;
    loaded.loadFromFile(prefix + ".samplemap");
    EXPECT_EQ(loaded.points(), map.points());
    EXPECT_EQ(loaded.learningOptions, map.learningOptions);
    EXPECT_EQ(loaded.likelihoodOptions, map.likelihoodOptions);
    EXPECT_EQ(loaded.input(), map.input());

    // A .samplemap that cannot be written (a folder is in the way): no file of the set appears.
    const std::string blocked = (dir / "blocked").string();
    fs::create_directory(blocked + ".samplemap");
    EXPECT_THROW(map.saveRepresentationFiles(blocked), samplemap::OutputError);
    EXPECT_FALSE(fs::exists(blocked + "_points.txt"));
    EXPECT_FALSE(fs::exists(blocked + ".png"));
}

}  // namespace
