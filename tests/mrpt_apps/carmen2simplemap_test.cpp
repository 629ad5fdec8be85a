// MRPT's stock carmen2simplemap writes intel's 180-beam 180 degree FLASER scans as 90 degree
// scans: the app reads its file with a warning naming the cause, and --fix-aperture 180 reads
// it as the CARMEN log itself reads.
#include <gtest/gtest.h>

#include <cstdlib>
#include <sstream>
#include <string>

#include "cli_runner.h"
#include "io/output_files.h"
#include "samplemap/io/file_reader.h"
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

// Stock carmen2simplemap (Debian's mrpt-apps) on intel, read as it is and with --fix-aperture.
TEST(Aperture, Carmen2SimplemapIntelWarnsAndIsFixed) {
    const std::string intel = carmen_log("intel");
    SAMPLEMAP_REQUIRE_FILE(intel);
    const std::string carmen2simplemap = on_path("carmen2simplemap");
    SAMPLEMAP_REQUIRE(!carmen2simplemap.empty(), "carmen2simplemap (mrpt-apps) not on PATH");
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
