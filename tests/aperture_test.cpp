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
#include <cstdlib>
#include <sstream>

#include "cli_runner.h"
#include "io/output_files.h"
#include "samplemap/io/file_reader.h"
#include "samplemap/mrpt/log_reader.h"
#include "test_data.h"

namespace {

using namespace samplemap::test;

// The path of `program` on $PATH, or empty.
std::string on_path(const std::string& program) {
    const char* path = std::getenv("PATH");
    std::istringstream dirs(path ? path : "");
    for (std::string dir; std::getline(dirs, dir, ':');) {
        const fs::path candidate = fs::path(dir) / program;
        if (!dir.empty() && fs::exists(candidate)) return candidate.string();
    }
    return "";
}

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

TEST(Aperture, FixApertureFlagIsChecked) {
    const std::string path = mrpt_dataset("malaga-cs-fac-building.simplemap.gz");
    SAMPLEMAP_REQUIRE_FILE(path);
    for (const std::string bad : {"0", "361", "nan", "x"}) {
        const CliResult run =
            rawlog_reducer("info " + shell_quoted(path) + " --fix-aperture " + bad);
        EXPECT_EQ(run.exit_code, 2) << bad;
        EXPECT_NE(run.err.find("--fix-aperture"), std::string::npos) << run.err;
    }
}

// Stock carmen2simplemap (Debian's mrpt-apps) on intel, read as it is and with --fix-aperture.
TEST(Aperture, Carmen2SimplemapIntelWarnsAndIsFixed) {
    const std::string intel = carmen_log("intel");
    SAMPLEMAP_REQUIRE_FILE(intel);
    const std::string carmen2simplemap = on_path("carmen2simplemap");
    if (carmen2simplemap.empty()) GTEST_SKIP() << "carmen2simplemap (mrpt-apps) not on PATH";
    const fs::path dir = scratch_dir();
    const std::string text_log = (dir / "intel.log").string();  // it does not read gzip
    samplemap::write_files_atomically({{text_log, samplemap::read_input_file(intel)}});
    const std::string converted = (dir / "intel.simplemap").string();
    const std::string command = shell_quoted(carmen2simplemap) + " -q -w -i " +
                                shell_quoted(text_log) + " -o " + shell_quoted(converted) +
                                " >/dev/null 2>&1";
    ASSERT_EQ(std::system(command.c_str()), 0) << command;

    const CliResult carmen = rawlog_reducer("info " + shell_quoted(intel) + " --json");
    ASSERT_EQ(carmen.exit_code, 0) << carmen.err;
    const CliResult as_is = rawlog_reducer("info " + shell_quoted(converted) + " --json");
    ASSERT_EQ(as_is.exit_code, 0) << as_is.err;
    EXPECT_NE(as_is.err.find("warning: " + converted +
                             ": 910 of 910 scans have 180 beams over "
                             "a 90 degree aperture, as MRPT's "
                             "carmen2simplemap"),
              std::string::npos)
        << as_is.err;
    EXPECT_NE(as_is.err.find("--fix-aperture 180"), std::string::npos) << as_is.err;
    const CliResult fixed =
        rawlog_reducer("info " + shell_quoted(converted) + " --fix-aperture 180 --json");
    ASSERT_EQ(fixed.exit_code, 0) << fixed.err;
    EXPECT_EQ(fixed.err, "");

    const CliResult carmen_fixed =
        rawlog_reducer("info " + shell_quoted(intel) + " --fix-aperture 180 --json");
    ASSERT_EQ(carmen_fixed.exit_code, 0) << carmen_fixed.err;
    EXPECT_EQ(carmen_fixed.out, carmen.out);  // CARMEN logs keep their own layout
    EXPECT_NE(carmen_fixed.err.find("applies to MRPT files only"), std::string::npos)
        << carmen_fixed.err;

    const auto expected = parse_json(carmen.out), folded = parse_json(as_is.out),
               got = parse_json(fixed.out);
    EXPECT_EQ(got.at("scans"), expected.at("scans"));
    EXPECT_EQ(got.at("samples"), expected.at("samples"));
    const double area = expected.at("occupied_area_m2").get<double>();
    EXPECT_NEAR(got.at("occupied_area_m2").get<double>(), area, 1e-3 * area);
    // The folded map is much larger (the warning's reason), and the fix is not a no-op.
    EXPECT_GT(folded.at("occupied_area_m2").get<double>(), 2.0 * area);
}

}  // namespace
