// Every command refuses non-finite scans and logs without samples with one line, exit status 1.
#include <gtest/gtest.h>

#include <mrpt/maps/CSimpleMap.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/obs/CSensoryFrame.h>
#include <mrpt/poses/CPose3DPDFGaussian.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <string>

#include "cli_runner.h"
#include "samplemap/io/input_error.h"
#include "samplemap/mrpt/log_reader.h"

namespace {

using samplemap::test::rawlog_reducer;
using samplemap::test::write_file;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// A simplemap of one real-looking scan at `pose`, written to the test's folder.
std::string simplemap_at(const mrpt::poses::CPose3D& pose) {
    mrpt::obs::CObservation2DRangeScan scan;
    scan.aperture = static_cast<float>(M_PI);
    scan.resizeScan(3);
    for (std::size_t i = 0; i < 3; ++i) {
        scan.setScanRange(i, 2.0f);
        scan.setScanRangeValidity(i, true);
    }
    auto frame = mrpt::obs::CSensoryFrame::Create();
    frame->insert(mrpt::obs::CObservation2DRangeScan::Create(scan));
    mrpt::maps::CSimpleMap simplemap;
    simplemap.insert(mrpt::poses::CPose3DPDFGaussian::Create(pose), frame);
    const std::string path = (samplemap::test::scratch_dir() / "one.simplemap").string();
    simplemap.saveToFile(path);
    return path;
}

TEST(ScanChecks, SimplemapPosesThatAreNotFiniteAreRefusedByEveryCommand) {
    const mrpt::poses::CPose3D nan_pose(kNaN, 0, 0, 0, 0, 0);
    const std::string path = simplemap_at(nan_pose);
    EXPECT_THROW(samplemap::mrpt_adapter::read_log(path), samplemap::InputError);
    const std::string out = (samplemap::test::scratch_dir() / "x.samplemap").string();
    for (const std::string& command :
         {"info '" + path + "'", "reduce '" + path + "' --reducer fps --size 2 -o '" + out + "'",
          "reduce '" + path + "' --reducer gbs -o '" + out + "'", "size '" + path + "'"}) {
        const auto run = rawlog_reducer(command);
        EXPECT_EQ(run.exit_code, 1) << command << "\n" << run.err;
        EXPECT_NE(run.err.find("scan 1: robot pose is not finite"), std::string::npos) << run.err;
        EXPECT_EQ(run.err.find('\n'), run.err.size() - 1) << run.err;
        EXPECT_FALSE(std::filesystem::exists(out)) << command;
    }
}

TEST(ScanChecks, ALogWithoutSamplesIsAnInputError) {
    const auto path = write_file("far.log", "FLASER 2 50 50 0 0 0 0 0 0 0 h 0\n");
    for (const std::string command : {"info", "size", "reduce"}) {
        const auto run =
            rawlog_reducer(command + " '" + path.string() + "'" +
                           (command == "reduce" ? " -o '" + path.string() + ".samplemap'" : ""));
        EXPECT_EQ(run.exit_code, 1) << command << "\n" << run.err;
        EXPECT_NE(run.err.find("no samples"), std::string::npos) << run.err;
    }
}

}  // namespace
