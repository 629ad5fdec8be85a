// CSampleBasedMap under bad data: refused where it is inserted, a learning that cannot work
// never throws out of a first use (which MRPT may make in any thread), and an empty map asked
// for likelihoods says once that it is empty, and why.
#include <gtest/gtest.h>

#include <mrpt/maps/CSimplePointsMap.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/poses/CPose2D.h>
#include <mrpt/poses/CPose3D.h>

#include <filesystem>
#include <limits>
#include <stdexcept>
#include <string>

#include "samplemap/mrpt/CSampleBasedMap.h"
#include "scratch_files.h"

namespace {

using samplemap::mrpt_adapter::CSampleBasedMap;

mrpt::obs::CObservation2DRangeScan three_beams() {
    mrpt::obs::CObservation2DRangeScan scan;
    scan.aperture = 3.14159f;
    scan.resizeScan(3);
    for (std::size_t i = 0; i < 3; ++i) {
        scan.setScanRange(i, 2.0f + static_cast<float>(i));
        scan.setScanRangeValidity(i, true);
    }
    return scan;
}

TEST(CSampleBasedMapRobustness, AScanAtANonFinitePoseIsRefusedWhereItIsInserted) {
    CSampleBasedMap map;
    map.learningOptions.size.clear();  // gbs at its 5 cm, not the data's size
    const mrpt::poses::CPose3D nan_pose(std::numeric_limits<double>::quiet_NaN(), 0, 0, 0, 0, 0);
    try {
        map.insertObservation(three_beams(), nan_pose);
        ADD_FAILURE() << "inserted";
    } catch (const std::invalid_argument& e) {
        EXPECT_STREQ(e.what(), "CSampleBasedMap: cannot insert scan 1: robot pose is not finite");
    }
    EXPECT_TRUE(map.isEmpty());
    EXPECT_TRUE(map.insertObservation(three_beams(), mrpt::poses::CPose3D()));
    EXPECT_EQ(map.points().size(), 3u);  // gbs at 5 cm keeps three far-apart end-points
}

TEST(CSampleBasedMapRobustness, ALearningThatCannotWorkLeavesTheMapEmptyInsteadOfThrowing) {
    CSampleBasedMap map;
    map.learningOptions.reducer = samplemap::ReduceMethod::FarthestPoint;
    map.learningOptions.size = "50";  // the data has 3 samples
    map.insertObservation(three_beams(), mrpt::poses::CPose3D());
    EXPECT_THROW(map.learn(), samplemap::OptionError);

    CSampleBasedMap lazy;
    lazy.learningOptions = map.learningOptions;
    lazy.insertObservation(three_beams(), mrpt::poses::CPose3D());
    EXPECT_NO_THROW(EXPECT_TRUE(lazy.points().empty()));
    EXPECT_EQ(lazy.learningError(), "size: asks for 50 samples but the data has only 3");
    mrpt::obs::CObservation2DRangeScan scan = three_beams();
    EXPECT_NO_THROW(lazy.computeObservationLikelihood(scan, mrpt::poses::CPose3D()));
    EXPECT_FALSE(lazy.hasPendingScans());  // no relearning on every use
}

const char* const kEmptyNotice = "CSampleBasedMap: the map is empty, ";

std::size_t occurrences(const std::string& text, const std::string& what) {
    std::size_t n = 0;
    for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1))
        ++n;
    return n;
}

/// What `map` writes on stderr while asked for three likelihoods, as a particle filter asks
/// for one per particle. An empty map must give 0 for each: it tells no pose from another.
std::string stderr_of_three_likelihoods(const CSampleBasedMap& map, bool empty = true) {
    const mrpt::obs::CObservation2DRangeScan scan = three_beams();
    testing::internal::CaptureStderr();
    for (const double x : {0.0, 1.0, -4.5}) {
        const double ll =
            map.computeObservationLikelihood(scan, mrpt::poses::CPose3D(x, 2, 0, 0, 0, 0));
        if (empty) {
            EXPECT_EQ(ll, 0.0);
        }
    }
    return testing::internal::GetCapturedStderr();
}

TEST(CSampleBasedMapRobustness, AnEmptyMapSaysOnceThatItIsEmptyAndWhy) {
    const CSampleBasedMap never_learned;
    std::string said = stderr_of_three_likelihoods(never_learned);
    EXPECT_EQ(occurrences(said, kEmptyNotice), 1u) << said;
    EXPECT_NE(said.find("nothing was learned or loaded into it"), std::string::npos) << said;
    EXPECT_EQ(occurrences(said, "\n"), 1u) << said;

    CSampleBasedMap failed;
    failed.learningOptions.reducer = samplemap::ReduceMethod::FarthestPoint;
    failed.learningOptions.size = "50";  // the data has 3 samples
    failed.insertObservation(three_beams(), mrpt::poses::CPose3D());
    said = stderr_of_three_likelihoods(failed);
    EXPECT_EQ(occurrences(said, kEmptyNotice), 1u) << said;
    EXPECT_NE(said.find("its learning failed: size: asks for 50 samples but the data has only 3"),
              std::string::npos)
        << said;

    const std::string path = (samplemap::test::scratch_dir() / "empty.samplemap").string();
    CSampleBasedMap no_points;
    no_points.setPoints({}, {"nothing", 0});
    no_points.saveToFile(path);
    CSampleBasedMap loaded;
    loaded.loadFromFile(path);
    said = stderr_of_three_likelihoods(loaded);
    EXPECT_EQ(occurrences(said, kEmptyNotice), 1u) << said;
    EXPECT_NE(said.find("'" + path + "' holds no points"), std::string::npos) << said;

    // A map with points says nothing.
    CSampleBasedMap learned;
    learned.insertObservation(three_beams(), mrpt::poses::CPose3D());
    EXPECT_EQ(stderr_of_three_likelihoods(learned, false), "");
}

// What MRPT calls from its threads never throws: each failure is one line, once per kind.
TEST(CSampleBasedMapRobustness, AFailedSaveIsOneLineAndNoFileInsteadOfAThrow) {
    const std::filesystem::path dir = samplemap::test::scratch_dir();
    CSampleBasedMap map;
    map.setPoints({{0, 0}, {1, 0.5}}, {"two", 2});
    const std::string blocked = (dir / "blocked").string();
    std::filesystem::create_directory(blocked + ".samplemap");  // in the way of the map file
    testing::internal::CaptureStderr();
    EXPECT_NO_THROW(map.saveMetricMapRepresentationToFile(blocked));
    EXPECT_NO_THROW(map.saveMetricMapRepresentationToFile(blocked));
    const std::string said = testing::internal::GetCapturedStderr();
    EXPECT_EQ(said, "CSampleBasedMap: saving the map failed: " + blocked +
                        ".samplemap: is a directory\n");
    EXPECT_FALSE(std::filesystem::exists(blocked + "_points.txt"));
    EXPECT_FALSE(std::filesystem::exists(blocked + ".png"));
}

TEST(CSampleBasedMapRobustness, AMapThatCannotBeIndexedFailsEachUseInOneLineNotAThrow) {
    // Points 2e308 m apart (setPoints asks for finite ones only): no grid spans them and no
    // picture holds them, so the likelihood, matching and saving each fail inside the map.
    CSampleBasedMap map;
    map.setPoints({{-1e308, 0}, {1e308, 0}}, {"far apart", 2});
    const mrpt::obs::CObservation2DRangeScan scan = three_beams();
    mrpt::maps::CSimplePointsMap other;
    other.insertPoint(0.5f, 0.0f, 0.0f);
    const std::string prefix = (samplemap::test::scratch_dir() / "far").string();
    testing::internal::CaptureStderr();
    for (const double x : {0.0, 1.0}) {
        double ll = -1;
        EXPECT_NO_THROW(
            ll = map.computeObservationLikelihood(scan, mrpt::poses::CPose3D(x, 2, 0, 0, 0, 0)));
        EXPECT_EQ(ll, 0.0);
        mrpt::tfest::TMatchingPairList pairs;
        mrpt::maps::TMatchingExtraResults extra;
        pairs.emplace_back();
        EXPECT_NO_THROW(map.determineMatching2D(&other, mrpt::poses::CPose2D(), pairs, {}, extra));
        EXPECT_TRUE(pairs.empty());
        EXPECT_NO_THROW(map.saveMetricMapRepresentationToFile(prefix));
    }
    const std::string said = testing::internal::GetCapturedStderr();
    for (const char* kind : {"the likelihood", "matching", "saving the map"})
        EXPECT_EQ(occurrences(said, std::string("CSampleBasedMap: ") + kind + " failed: "), 1u)
            << said;
    EXPECT_EQ(occurrences(said, "\n"), 3u) << said;
    EXPECT_FALSE(std::filesystem::exists(prefix + ".samplemap"));
}

}  // namespace
