// Scan -> CObservation2DRangeScan -> Scan: the beams' end-points and no-returns survive.
#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

#include "samplemap/geometry/projection.h"
#include "samplemap/mrpt/scan_conversion.h"

namespace {

using samplemap::Scan;
using samplemap::mrpt_adapter::to_observation;
using samplemap::mrpt_adapter::to_scan;

constexpr double kPi = 3.14159265358979323846;

// A CARMEN FLASER fan (180 beams from -90°, 1° apart: not symmetric about the x axis) on a
// sensor mounted off the robot's centre, with one no-return.
Scan fan(double first = -kPi / 2, double step = kPi / 180) {
    Scan scan;
    scan.robot_pose = {1.5, -2.0, 0.7};
    scan.sensor_pose = {0.2, 0.05, 0.1};
    for (int i = 0; i < 180; ++i) {
        scan.angles.push_back(first + step * i);
        scan.ranges.push_back(1.0 + 0.03 * i);
    }
    scan.ranges[17] = Scan::kNoReturn;
    return scan;
}

void expect_same_beams(const Scan& a, const Scan& b) {
    ASSERT_EQ(a.ranges.size(), b.ranges.size());
    for (std::size_t i = 0; i < a.ranges.size(); ++i) {
        ASSERT_EQ(samplemap::is_no_return(a.ranges[i]), samplemap::is_no_return(b.ranges[i]))
            << "beam " << i;
        if (samplemap::is_no_return(a.ranges[i])) continue;
        const auto pa = samplemap::beam_end(a.sensor_in_world(), a.angles[i], a.ranges[i]);
        const auto pb = samplemap::beam_end(b.sensor_in_world(), b.angles[i], b.ranges[i]);
        EXPECT_NEAR((pa - pb).norm(), 0.0, 1e-5) << "beam " << i;
    }
}

TEST(ScanConversion, RoundTripKeepsEndPointsAndNoReturns) {
    const Scan scan = fan();
    const auto observation = to_observation(scan);
    EXPECT_TRUE(observation.rightToLeft);
    EXPECT_FALSE(observation.getScanRangeValidity(17));
    EXPECT_TRUE(observation.getScanRangeValidity(18));
    expect_same_beams(scan, to_scan(observation, scan.robot_pose));
}

TEST(ScanConversion, ClockwiseBearingsScanLeftToRight) {
    const Scan scan = fan(kPi / 2, -kPi / 180);
    const auto observation = to_observation(scan);
    EXPECT_FALSE(observation.rightToLeft);
    expect_same_beams(scan, to_scan(observation, scan.robot_pose));
}

TEST(ScanConversion, RefusesWhatMrptCannotStore) {
    Scan uneven = fan();
    uneven.angles[50] += 1e-3;
    EXPECT_THROW(to_observation(uneven), std::invalid_argument);

    Scan one = fan();
    one.angles.resize(1);
    one.ranges.resize(1);
    EXPECT_THROW(to_observation(one), std::invalid_argument);

    Scan negative = fan();
    negative.ranges[3] = -1.0;
    EXPECT_THROW(to_observation(negative), std::invalid_argument);
}

}  // namespace
