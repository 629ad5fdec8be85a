// Bad input through the real command line: one error line naming the file, a non-zero exit,
// nothing on standard output, and never a crash.
#include <gtest/gtest.h>
#include <zlib.h>

#include <mrpt/io/CFileGZOutputStream.h>
#include <mrpt/obs/CObservationOdometry.h>
#include <mrpt/serialization/CArchive.h>

#include "cli_runner.h"
#include "hostile_mrpt.h"
#include "samplemap/io/file_reader.h"
#include "test_data.h"

namespace {

namespace fs = std::filesystem;
using samplemap::test::CliResult;
using samplemap::test::rawlog_reducer;
using samplemap::test::scratch_dir;
using samplemap::test::slurp;
using samplemap::test::write_file;

std::string gzip(const std::string& text) {
    const fs::path path = scratch_dir() / "gzip.tmp";
    gzFile f = gzopen(path.c_str(), "wb");
    gzwrite(f, text.data(), static_cast<unsigned>(text.size()));
    gzclose(f);
    return slurp(path);
}

// One line on stderr that names the file and says `what`; exit 1; nothing on stdout.
void expect_one_error_line(const CliResult& run, const std::string& file, const std::string& what) {
    EXPECT_EQ(run.exit_code, 1) << run.err;
    EXPECT_TRUE(run.out.empty()) << run.out;
    ASSERT_FALSE(run.err.empty());
    EXPECT_EQ(run.err.find('\n'), run.err.size() - 1) << "more than one line:\n" << run.err;
    EXPECT_NE(run.err.find(file), std::string::npos) << run.err;
    EXPECT_NE(run.err.find(what), std::string::npos) << run.err;
}

const std::string kGoodLine = "FLASER 3 1.0 2.0 3.0 0 0 0 0 0 0 1.0 host 1.0\n";

TEST(BadInput, MissingPath) {
    const std::string path = (scratch_dir() / "does-not-exist.log").string();
    expect_one_error_line(rawlog_reducer("info '" + path + "'"), path, "no such file");
}

TEST(BadInput, Directory) {
    const std::string path = scratch_dir().string();
    expect_one_error_line(rawlog_reducer("info '" + path + "'"), path, "is a directory");
}

TEST(BadInput, EmptyFile) {
    const auto path = write_file("empty.log", "").string();
    expect_one_error_line(rawlog_reducer("info '" + path + "'"), path, "empty file");
}

TEST(BadInput, BinaryGarbage) {
    std::string garbage;
    for (int i = 0; i < 4096; ++i)
        garbage += static_cast<char>((i * 7919 + 13) % 256);
    const auto path = write_file("garbage.rawlog", garbage).string();
    expect_one_error_line(rawlog_reducer("info '" + path + "'"), path,
                          "not a CARMEN log, MRPT rawlog or MRPT simplemap");
}

TEST(BadInput, TruncatedGzip) {
    std::string log;
    for (int i = 0; i < 2000; ++i)
        log += kGoodLine;
    const std::string gz = gzip(log);
    const auto path = write_file("truncated.log.gz", gz.substr(0, gz.size() / 2)).string();
    expect_one_error_line(rawlog_reducer("info '" + path + "'"), path, "truncated gzip");
}

TEST(BadInput, CorruptGzip) {
    std::string gz = gzip(kGoodLine + kGoodLine);
    for (std::size_t i = 12; i < gz.size() - 8; ++i)
        gz[i] = static_cast<char>(gz[i] ^ 0x5a);
    const auto path = write_file("corrupt.log.gz", gz).string();
    expect_one_error_line(rawlog_reducer("info '" + path + "'"), path, "gzip");
}

TEST(BadInput, FlaserWithTooFewNumbers) {
    const auto path =
        write_file("short.log", "# log\n" + kGoodLine + "FLASER 3 1.0 2.0\n").string();
    expect_one_error_line(rawlog_reducer("info '" + path + "'"), path + ":3:", "too few numbers");
}

TEST(BadInput, NonFiniteAndNegativeRanges) {
    for (const std::string bad : {"nan", "inf", "-inf", "-1.5"}) {
        const auto path = write_file("range.log", kGoodLine + "FLASER 3 1.0 " + bad +
                                                      " 3.0 0 0 0 0 0 0 1.0 host 1.0\n")
                              .string();
        const std::string what = bad == "-1.5" ? "negative range" : "non-finite range";
        expect_one_error_line(rawlog_reducer("info '" + path + "'"), path + ":2:", what);
    }
}

TEST(BadInput, CarmenLogWithoutScans) {
    const auto path = write_file("odom-only.log", "# x\nODOM 0 0 0 0 0 0 1 h 1\n").string();
    expect_one_error_line(rawlog_reducer("info '" + path + "'"), path, "no laser scans");
}

TEST(BadInput, RawlogWithoutLaserScans) {
    const auto path = (scratch_dir() / "odometry-only.rawlog").string();
    {
        mrpt::io::CFileGZOutputStream out(path);
        auto archive = mrpt::serialization::archiveFrom(out);
        mrpt::obs::CObservationOdometry odometry;
        archive << odometry << odometry;
    }
    expect_one_error_line(rawlog_reducer("info '" + path + "' --accept-odometry"), path,
                          "no 2-D laser scans");
}

TEST(BadInput, UnalignedRawlogPointsToAlignIcp) {
    const std::string path = samplemap::test::mrpt_dataset("localization_demo.rawlog");
    SAMPLEMAP_REQUIRE_FILE(path);
    expect_one_error_line(rawlog_reducer("info '" + path + "'"), path, "--align icp");
    EXPECT_EQ(rawlog_reducer("info '" + path + "' --accept-odometry").exit_code, 0);
}

TEST(BadInput, TruncatedSimplemap) {
    const std::string path = samplemap::test::mrpt_dataset("malaga-cs-fac-building.simplemap.gz");
    SAMPLEMAP_REQUIRE_FILE(path);
    const std::string bytes = samplemap::read_input_file(path);
    for (double fraction : {0.001, 0.3, 0.9}) {
        const auto cut =
            write_file("cut.simplemap",
                       bytes.substr(0, static_cast<std::size_t>(bytes.size() * fraction)))
                .string();
        expect_one_error_line(rawlog_reducer("info '" + cut + "'"), cut, "MRPT archive");
    }
}

// MRPT's stream reader would stop at the cut with its exception dump on stderr, exit 0.
TEST(BadInput, TruncatedUncompressedRawlog) {
    const std::string path = samplemap::test::mrpt_dataset("localization_demo.rawlog");
    SAMPLEMAP_REQUIRE_FILE(path);
    const std::string bytes = samplemap::read_input_file(path);
    for (double fraction : {0.2, 0.5, 0.99}) {
        const auto cut =
            write_file("cut.rawlog",
                       bytes.substr(0, static_cast<std::size_t>(bytes.size() * fraction)))
                .string();
        expect_one_error_line(rawlog_reducer("info '" + cut + "' --accept-odometry"), cut,
                              "truncated MRPT archive: object ");
    }
}

TEST(BadInput, CorruptedSimplemap) {
    const std::string path = samplemap::test::mrpt_dataset("malaga-cs-fac-building.simplemap.gz");
    SAMPLEMAP_REQUIRE_FILE(path);
    std::string bytes = samplemap::read_input_file(path);
    for (std::size_t i = 200; i < bytes.size(); i += 97)
        bytes[i] = static_cast<char>(0xff);
    const auto bad = write_file("corrupt.simplemap", bytes).string();
    expect_one_error_line(rawlog_reducer("info '" + bad + "'"), bad, "MRPT archive");
}

// MRPT 2.5's deserialisers dereference a null pointer on one corrupt field and allocate what a
// corrupt size asks for; they run in a child process, so every command that reads a log
// (through the one reader) gives one line naming the object, exit 1 and no output file, and
// MRPT's exception dumps stay out of sight.
void expect_every_command_refuses(const std::string& name, const std::string& bytes,
                                  const std::string& what) {
    const std::string path = write_file(name, bytes).string();
    const fs::path out = scratch_dir() / "out";
    const std::string p = "'" + path + "' ";
    for (const std::string& arguments :
         {"info " + p + "--accept-odometry", "info " + p + "--accept-odometry --json",
          "reduce " + p + "--accept-odometry -o '" + (out / "map.samplemap").string() + "'",
          "reduce " + p + "--align icp -o '" + (out / "icp.samplemap").string() + "'",
          "size " + p + "--accept-odometry --csv '" + (out / "size.csv").string() + "'",
          "memory " + p + "--accept-odometry --out '" + out.string() + "'",
          "evaluate " + p + "--accept-odometry '" + (out / "none.samplemap").string() + "'",
          "experiment " + p + "--accept-odometry --out '" + out.string() + "'"}) {
        SCOPED_TRACE(arguments);
        expect_one_error_line(rawlog_reducer(arguments), path, what);
        EXPECT_FALSE(fs::exists(out)) << "an output was written";
    }
}

TEST(BadInput, RawlogThatCrashesMrpt) {
    expect_every_command_refuses(
        "crash.rawlog", samplemap::test::with_null_pose_change(samplemap::test::small_rawlog()),
        "corrupt MRPT archive: MRPT's deserialiser crashed (SIGSEGV) in object 1 (class ");
}

TEST(BadInput, RawlogThatAsksMrptForGigabytes) {
    // 0xf0000000 beams: 15 GiB of ranges and 3.75 GiB of validity flags.
    expect_every_command_refuses(
        "huge-scan.rawlog",
        samplemap::test::with_scan_size(samplemap::test::small_rawlog(), 0xf0000000u),
        "MRPT's deserialiser would need more memory than the budget of 4096 MiB in object 2 "
        "(class ");
}

// A memory budget too small for the data is a usage error of --memory-budget-mb wherever it
// is met: info's occupied-area grid, a reducer's grid, the decoding of an MRPT file (an input
// error there, since a corrupt size looks the same).
TEST(BadUsage, MemoryBudgetTooSmall) {
    const std::string intel = samplemap::test::carmen_log("intel");
    SAMPLEMAP_REQUIRE_FILE(intel);
    const std::string out = (scratch_dir() / "map.samplemap").string();
    for (const std::string& arguments :
         {"info '" + intel + "' --memory-budget-mb 1",
          "reduce '" + intel + "' --reducer gbs --resolution 0.01 -o '" + out +
              "' --memory-budget-mb 1"}) {
        SCOPED_TRACE(arguments);
        const CliResult run = rawlog_reducer(arguments);
        EXPECT_EQ(run.exit_code, 2) << run.err;
        EXPECT_TRUE(run.out.empty()) << run.out;
        EXPECT_EQ(run.err.find('\n'), run.err.size() - 1) << run.err;
        EXPECT_NE(run.err.find(": --memory-budget-mb: "), std::string::npos) << run.err;
        EXPECT_NE(run.err.find("more than the memory budget of 1 MiB; raise it"), std::string::npos)
            << run.err;
    }
    EXPECT_FALSE(fs::exists(out));
    // The MRPT decoding takes the same budget (beyond what the file's own size needs): 10^8
    // beams (500 MB) fit 4096 MiB, and the file is then refused for what it is, a scan that runs
    // past the end, but not 64 MiB.
    const auto rawlog =
        write_file("big-scan.rawlog",
                   samplemap::test::with_scan_size(samplemap::test::small_rawlog(), 100'000'000))
            .string();
    expect_one_error_line(
        rawlog_reducer("info '" + rawlog + "' --accept-odometry --memory-budget-mb 64"), rawlog,
        "MRPT's deserialiser would need more memory than the budget of 64 MiB in object 2");
    expect_one_error_line(rawlog_reducer("info '" + rawlog + "' --accept-odometry"), rawlog,
                          "truncated MRPT archive: object 2");
}

TEST(BadUsage, UnknownOptionAndMissingInput) {
    const CliResult unknown = rawlog_reducer("info --frobnicate x.log");
    EXPECT_EQ(unknown.exit_code, 2);
    EXPECT_EQ(unknown.err,
              "rawlog-reducer info: unknown option or extra argument: --frobnicate (see "
              "rawlog-reducer info --help)\n");
    EXPECT_TRUE(unknown.out.empty()) << unknown.out;
    // Extras are named in the order given (CLI11 2.1's own message reverses them).
    const CliResult misspelt = rawlog_reducer("reduce a.log -o b.samplemap --radiuss 0.1 --qq");
    EXPECT_EQ(misspelt.exit_code, 2);
    EXPECT_EQ(misspelt.err,
              "rawlog-reducer reduce: unknown option or extra argument: --radiuss 0.1 --qq (see "
              "rawlog-reducer reduce --help)\n");
    EXPECT_EQ(rawlog_reducer("info").exit_code, 2);
    EXPECT_EQ(rawlog_reducer("info a.log --max-range abc").exit_code, 2);
    EXPECT_EQ(rawlog_reducer("info a.log --max-range -1").exit_code, 2);
    EXPECT_EQ(rawlog_reducer("nosuchcommand").exit_code, 2);
}

TEST(Help, ListsCommandsAndOptions) {
    const CliResult help = rawlog_reducer("--help");
    EXPECT_EQ(help.exit_code, 0);
    EXPECT_NE(help.out.find("info"), std::string::npos);
    const CliResult info_help = rawlog_reducer("info --help");
    EXPECT_EQ(info_help.exit_code, 0);
    EXPECT_NE(info_help.out.find("--max-range"), std::string::npos);
}

}  // namespace
