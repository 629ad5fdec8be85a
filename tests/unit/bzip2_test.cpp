// bzip2 input: the raw CARMEN logs as published, read as their plain and gzipped copies are;
// bombs, truncated and corrupt files refused in one line naming bzip2.
#include "io/bzip2.h"

#include <gtest/gtest.h>

#include "io/gzip.h"
#include "raw_logs.h"
#include "samplemap/io/file_reader.h"
#include "samplemap/io/input_error.h"
#include "samplemap/io/log_reader.h"
#include "scratch_files.h"
#include "test_data.h"

namespace {

using samplemap::test::write_file;

// The message of the InputError reading `path` within `max_bytes` throws, or "" when it reads.
std::string read_error(const std::string& path, std::size_t max_bytes) {
    try {
        samplemap::read_input_file(path, max_bytes);
    } catch (const samplemap::InputError& e) {
        return e.what();
    }
    return "";
}

TEST(Bzip2, EveryRawLogReadsAsItsPlainAndGzippedCopies) {
    for (const samplemap::test::RawLogPair& pair : samplemap::test::raw_log_pairs()) {
        const std::string path = samplemap::test::raw_log(pair.raw);
        SAMPLEMAP_REQUIRE_FILE(path);
        const std::string text = samplemap::read_input_file(path);
        ASSERT_TRUE(samplemap::is_bzip2(samplemap::test::slurp(path).substr(0, 4))) << path;
        const auto plain = write_file(pair.raw + ".clf", text);
        const auto gzipped = write_file(pair.raw + ".clf.gz", samplemap::gzip_compress(text));
        EXPECT_EQ(samplemap::read_input_file(plain.string()), text) << pair.raw;
        EXPECT_EQ(samplemap::read_input_file(gzipped.string()), text) << pair.raw;
        samplemap::LogReadOptions options;
        options.accept_odometry = true;
        EXPECT_EQ(samplemap::parse_log(text, path, options).scans.size(), pair.raw_scans)
            << pair.raw;
    }
}

TEST(Bzip2, ConcatenatedStreamsReadOneAfterAnother) {
    const std::string a(300000, 'a'), b = "FLASER 1 1.0 0 0 0 0 0 0\n";
    const auto path = write_file(
        "two.bz2", samplemap::test::bzip2_compress(a) + samplemap::test::bzip2_compress(b));
    EXPECT_EQ(samplemap::read_input_file(path.string()), a + b);
}

TEST(Bzip2, ABombStopsAtTheBudget) {
    const std::string zeros(8 << 20, '\0');
    const auto bomb = write_file("bomb.bz2", samplemap::test::bzip2_compress(zeros));
    EXPECT_LT(std::filesystem::file_size(bomb), std::uintmax_t{1000});
    EXPECT_EQ(read_error(bomb.string(), 1 << 20),
              bomb.string() + ": bzip2 data decompresses to larger than the input limit of 1 MiB");
    EXPECT_EQ(samplemap::read_input_file(bomb.string()).size(), zeros.size());
}

TEST(Bzip2, TruncatedAndCorruptFilesAreOneLineErrorsNamingBzip2) {
    const std::string path = samplemap::test::raw_log("aces");
    SAMPLEMAP_REQUIRE_FILE(path);
    const std::string bytes = samplemap::test::slurp(path);
    const auto cut = write_file("cut.clf.bz2", bytes.substr(0, bytes.size() / 2));
    EXPECT_EQ(read_error(cut.string(), samplemap::kDefaultMaxInputBytes),
              cut.string() + ": truncated bzip2 file");
    std::string flipped = bytes;
    for (std::size_t i = bytes.size() / 3; i < bytes.size() / 3 + 64; ++i)
        flipped[i] = static_cast<char>(~flipped[i]);
    const auto corrupt = write_file("corrupt.clf.bz2", flipped);
    EXPECT_EQ(read_error(corrupt.string(), samplemap::kDefaultMaxInputBytes),
              corrupt.string() + ": corrupt bzip2 data");
    const auto empty = write_file("empty.bz2", samplemap::test::bzip2_compress(""));
    EXPECT_EQ(read_error(empty.string(), samplemap::kDefaultMaxInputBytes),
              empty.string() + ": empty file (after bunzip2)");
}

}  // namespace
