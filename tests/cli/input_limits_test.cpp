// Inputs are read once, within a size budget: pipes work, and a gzip bomb or an endless device
// is one error line instead of an exhausted memory.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>

#include "cli_runner.h"
#include "samplemap/io/file_reader.h"
#include "samplemap/io/gzip.h"
#include "samplemap/io/input_error.h"
#include "test_data.h"

namespace {

namespace fs = std::filesystem;
using samplemap::test::rawlog_reducer;
using samplemap::test::scratch_dir;
using samplemap::test::write_file;

TEST(InputLimits, AGzipBombStopsAtTheBudget) {
    const std::string zeros(8 << 20, '\0');
    const fs::path bomb = write_file("bomb.gz", samplemap::gzip_compress(zeros));
    EXPECT_LT(fs::file_size(bomb), std::uintmax_t{100000});
    try {
        samplemap::read_input_file(bomb.string(), 1 << 20);
        ADD_FAILURE() << "read";
    } catch (const samplemap::InputError& e) {
        EXPECT_EQ(std::string(e.what()),
                  bomb.string() + ": decompresses to larger than the input limit of 1 MiB");
    }
    EXPECT_EQ(samplemap::read_input_file(bomb.string()).size(), zeros.size());
    const auto run = rawlog_reducer("info '" + bomb.string() + "' --max-input-mb 1");
    EXPECT_EQ(run.exit_code, 1) << run.err;
    EXPECT_NE(run.err.find("larger than the input limit of 1 MiB"), std::string::npos) << run.err;
}

TEST(InputLimits, AnEndlessDeviceStopsAtTheBudget) {
    const auto run = rawlog_reducer("info /dev/zero --max-input-mb 2");
    EXPECT_EQ(run.exit_code, 1) << run.err;
    EXPECT_EQ(run.err, "rawlog-reducer: error: /dev/zero: larger than the input limit of 2 MiB\n");
}

TEST(InputLimits, InfoReadsAPipeOnce) {
    const std::string intel = samplemap::test::carmen_log("intel");
    SAMPLEMAP_REQUIRE_FILE(intel);
    const fs::path fifo = scratch_dir() / "fifo";
    fs::remove(fifo);
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    // The writer blocks until info opens the pipe, then feeds it the gzipped log once.
    std::thread writer([&] {
        const std::string bytes = samplemap::test::slurp(intel);
        std::ofstream(fifo, std::ios::binary) << bytes;
    });
    const auto run = rawlog_reducer("info '" + fifo.string() + "' --json");
    writer.join();
    EXPECT_EQ(run.exit_code, 0) << run.err;
    EXPECT_EQ(nlohmann::json::parse(run.out).at("samples"), 155648) << run.out;
}

TEST(InputLimits, ErrorLinesStayShortAndPrintableWhateverTheyEcho) {
    const std::string field = "\x01\xff" + std::string(10 << 20, 'x');
    const fs::path log = write_file("huge-field.log", "FLASER 2 1 2 0 0 0 0 0 0 0 h 0\nFLASER 2 " +
                                                          field + " 1 0 0 0 0 0 0 h 0\n");
    const auto run = rawlog_reducer("info '" + log.string() + "'");
    EXPECT_EQ(run.exit_code, 1);
    EXPECT_LT(run.err.size(), 300u) << run.err.substr(0, 300);
    EXPECT_NE(run.err.find(":2: bad range '\\x01\\xffxxxxxxxx"), std::string::npos) << run.err;
    EXPECT_NE(run.err.find("...'"), std::string::npos) << run.err;
}

}  // namespace
