// Scans with a wrong aperture: MRPT's carmen2simplemap writes intel's 180-beam 180° FLASER
// scans as 90° scans. Such files are read with a warning naming the cause, and --fix-aperture
// 180 reads them as the CARMEN log itself reads.
#include <gtest/gtest.h>

#include <mrpt/io/CMemoryStream.h>
#include <mrpt/maps/CSimpleMap.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/obs/CSensoryFrame.h>
#include <mrpt/poses/CPose3DPDFGaussian.h>
#include <mrpt/serialization/CArchive.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "samplemap/mrpt/log_reader.h"

namespace {

// A simplemap of one scan of `beams` beams over `aperture` radians.
std::string one_scan_simplemap(std::size_t beams, double aperture) {
    mrpt::obs::CObservation2DRangeScan scan;
    scan.aperture = static_cast<float>(aperture);
    scan.resizeScan(beams);
    for (std::size_t i = 0; i < beams; ++i) {
        scan.setScanRange(i, 2.0f);
        scan.setScanRangeValidity(i, true);
    }
    auto frame = mrpt::obs::CSensoryFrame::Create();
    frame->insert(mrpt::obs::CObservation2DRangeScan::Create(scan));
    mrpt::maps::CSimpleMap simplemap;
    simplemap.insert(mrpt::poses::CPose3DPDFGaussian::Create(mrpt::poses::CPose3D()), frame);
    mrpt::io::CMemoryStream memory;
    mrpt::serialization::archiveFrom(memory) << simplemap;
    return std::string(static_cast<const char*>(memory.getRawBufferData()),
                       static_cast<std::size_t>(memory.getTotalBytesCount()));
}

TEST(Aperture, OnlyCarmenImportsAreWarnedAbout) {
    const auto warnings = [](std::size_t beams, double degrees) {
        return samplemap::mrpt_adapter::parse_log(one_scan_simplemap(beams, degrees * M_PI / 180),
                                                  "one.simplemap")
            .warnings;
    };
    const std::vector<std::string> carmen_import = warnings(180, 90);
    ASSERT_EQ(carmen_import.size(), 1u);
    EXPECT_NE(carmen_import[0].find("carmen2simplemap"), std::string::npos) << carmen_import[0];
    EXPECT_NE(carmen_import[0].find("1 of 1 scans"), std::string::npos) << carmen_import[0];
    EXPECT_TRUE(warnings(180, 180).empty());
    EXPECT_TRUE(warnings(181, 90).empty());
    EXPECT_TRUE(warnings(361, 180).empty());
}

TEST(Aperture, FixLaysBeamsOutAsCarmen) {
    samplemap::mrpt_adapter::ReadOptions options;
    options.aperture = M_PI;
    const samplemap::ScanLog log = samplemap::mrpt_adapter::parse_log(
        one_scan_simplemap(180, M_PI / 2), "one.simplemap", options);
    EXPECT_TRUE(log.warnings.empty());
    ASSERT_EQ(log.scans.size(), 1u);
    const std::vector<double>& angles = log.scans[0].angles;
    ASSERT_EQ(angles.size(), 180u);
    for (std::size_t i = 0; i < angles.size(); ++i)  // 1° steps from −90°, as FLASER's
        EXPECT_NEAR(angles[i], (-90.0 + static_cast<double>(i)) * M_PI / 180, 1e-12) << i;

    options.aperture = 0.0;
    EXPECT_THROW(samplemap::mrpt_adapter::parse_log(one_scan_simplemap(180, M_PI / 2),
                                                    "one.simplemap", options),
                 std::invalid_argument);
}

}  // namespace
