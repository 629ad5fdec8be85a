// The core's log reader (io/log_reader.h): CARMEN logs as the MRPT side reads them, MRPT files
// refused with the library they need, anything else refused as neither.
#include "samplemap/io/log_reader.h"

#include <gtest/gtest.h>

#include <string>

#include "samplemap/io/input_error.h"
#include "samplemap/mrpt/log_reader.h"
#include "scratch_files.h"
#include "test_data.h"

namespace {

std::string error_of(const std::string& path) {
    try {
        samplemap::read_log(path);
    } catch (const samplemap::InputError& e) {
        return e.what();
    }
    return "(read)";
}

TEST(CoreLogReader, ReadsAGzippedCarmenLogAsTheMrptSideDoes) {
    const std::string path = samplemap::test::carmen_log("aces");
    SAMPLEMAP_REQUIRE_FILE(path);
    const samplemap::ScanLog core = samplemap::read_log(path);
    const samplemap::ScanLog mrpt = samplemap::mrpt_adapter::read_log(path);
    EXPECT_EQ(core.format, "carmen");
    ASSERT_EQ(core.scans.size(), mrpt.scans.size());
    ASSERT_FALSE(core.scans.empty());
    for (std::size_t i = 0; i < core.scans.size(); ++i) {
        EXPECT_EQ(core.scans[i].ranges, mrpt.scans[i].ranges) << "scan " << i;
        EXPECT_EQ(core.scans[i].angles, mrpt.scans[i].angles) << "scan " << i;
    }
}

TEST(CoreLogReader, AnMrptFileNeedsTheMrptLibrary) {
    const std::string path = samplemap::test::mrpt_dataset("malaga-cs-fac-building.simplemap.gz");
    SAMPLEMAP_REQUIRE_FILE(path);
    EXPECT_EQ(error_of(path), path +
                                  ": an MRPT file (its first object is a CSimpleMap); "
                                  "reading MRPT rawlogs and simplemaps needs samplemap's MRPT "
                                  "library (samplemap::samplemap)");
    EXPECT_FALSE(samplemap::mrpt_adapter::read_log(path).scans.empty());
}

TEST(CoreLogReader, OtherFilesAreNeither) {
    const std::string path = samplemap::test::write_file("neither.log", "hello\n").string();
    EXPECT_EQ(error_of(path), path + ": not a CARMEN log, MRPT rawlog or MRPT simplemap");
    EXPECT_THROW(samplemap::mrpt_adapter::read_log(path), samplemap::InputError);
}

}  // namespace
