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
#include "io/gzip.h"
#include "samplemap/io/file_reader.h"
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
        EXPECT_EQ(
            std::string(e.what()),
            bomb.string() + ": gzip data decompresses to larger than the input limit of 1 MiB");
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

// A stream is inflated as it comes, never held whole: a bomb through a pipe stops at the
// limit too.
TEST(InputLimits, AGzipBombThroughAPipeStopsAtTheBudget) {
    const fs::path bomb =
        write_file("bomb.gz", samplemap::gzip_compress(std::string(8 << 20, 'a')));
    const auto run =
        rawlog_reducer("info /dev/stdin --max-input-mb 1", "cat '" + bomb.string() + "' |");
    EXPECT_EQ(run.exit_code, 1) << run.err;
    EXPECT_EQ(run.err,
              "rawlog-reducer: error: /dev/stdin: gzip data decompresses to larger than the input "
              "limit of 1 MiB\n");
}

// Files are measured and read into a buffer of their size, streams into blocks: every way
// gives the same bytes, across blocks and gzip members.
TEST(InputLimits, FilesAndPipesReadTheSameBytes) {
    std::string bytes(3 * (1 << 20) + 5, '\0');
    for (std::size_t i = 0; i < bytes.size(); ++i)
        bytes[i] = static_cast<char>((i * 2654435761u) >> 13);
    const std::string half = bytes.substr(0, bytes.size() / 2);
    const std::string two_members =
        samplemap::gzip_compress(half) + samplemap::gzip_compress(bytes.substr(half.size()));
    for (const std::string& file : {bytes, two_members}) {
        const fs::path path = write_file("bytes", file);
        EXPECT_EQ(samplemap::read_input_file(path.string()), bytes);
        const fs::path fifo = scratch_dir() / "fifo";
        fs::remove(fifo);
        ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
        std::thread writer([&] { std::ofstream(fifo, std::ios::binary) << file; });
        const std::string piped = samplemap::read_input_file(fifo.string());
        writer.join();
        EXPECT_EQ(piped, bytes);
    }
    const fs::path cut = write_file("cut.gz", two_members.substr(0, two_members.size() - 9));
    EXPECT_THROW(samplemap::read_input_file(cut.string()), samplemap::InputError);
}

// Under an address-space limit, as on a small robot computer or in a container, reading up to
// the default input limit of 2 GiB fits: one error line, exit 1. (AddressSanitizer cannot run
// under such a limit; scripts/test-sanitizers leaves this suite out.)
constexpr char kAddressSpaceLimit[] = "ulimit -v 4000000; exec";

TEST(AddressSpaceLimit, AnEndlessDeviceIsOneErrorLine) {
    const auto run = rawlog_reducer("info /dev/zero", kAddressSpaceLimit);
    EXPECT_EQ(run.exit_code, 1) << run.err;
    EXPECT_EQ(run.err,
              "rawlog-reducer: error: /dev/zero: larger than the input limit of 2048 MiB\n");
}

TEST(AddressSpaceLimit, AGzipBombIsOneErrorLine) {
    // 33 members of 64 MiB of zeros: 2112 MiB once inflated, from a file of about 2 MiB.
    const std::string member = samplemap::gzip_compress(std::string(64 << 20, '\0'));
    std::string bomb;
    for (int i = 0; i < 33; ++i)
        bomb += member;
    const fs::path path = write_file("bomb.gz", bomb);
    const auto run = rawlog_reducer("info '" + path.string() + "'", kAddressSpaceLimit);
    EXPECT_EQ(run.exit_code, 1) << run.err;
    EXPECT_EQ(run.err, "rawlog-reducer: error: " + path.string() +
                           ": gzip data decompresses to larger than the input limit of 2048 MiB\n");
}

// Memory the budget admits but the machine lacks, here MRPT's grid of 4 mm cells over intel
// beside the program's own few hundred MB: one line naming the budget flags, a usage error.
TEST(AddressSpaceLimit, RunningOutLaterIsOneUsageErrorLine) {
    const std::string intel = samplemap::test::carmen_log("intel");
    SAMPLEMAP_REQUIRE_FILE(intel);
    const auto run = rawlog_reducer(
        "memory '" + intel + "' --resolutions 0.004 --memory-budget-mb 100000 --json",
        "ulimit -v 600000; exec");
    EXPECT_EQ(run.exit_code, 2) << run.err;
    EXPECT_EQ(run.err,
              "rawlog-reducer memory: out of memory: this machine has less than "
              "--memory-budget-mb and --max-input-mb allow; lower them (see rawlog-reducer memory "
              "--help)\n");
    EXPECT_EQ(run.out, "");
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
