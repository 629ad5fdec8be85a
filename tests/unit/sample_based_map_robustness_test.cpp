// CSampleBasedMap under bad data: refused where it is inserted, and a learning that cannot
// work never throws out of a first use (which MRPT may make in any thread).
#include <gtest/gtest.h>

#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/poses/CPose3D.h>

#include <limits>
#include <stdexcept>

#include "samplemap/mrpt/CSampleBasedMap.h"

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

}  // namespace
