// gzip compression: what the readers inflate again, the same bytes for the same input.
#include "io/gzip.h"

#include <gtest/gtest.h>

#include <random>

#include "samplemap/io/file_reader.h"
#include "samplemap/io/input_error.h"
#include "scratch_files.h"

namespace {

TEST(Gzip, RoundTripsThroughTheReaderAndIsDeterministic) {
    std::mt19937 rng(5);
    std::string bytes(300000, '\0');
    for (std::size_t i = 0; i < bytes.size(); ++i)
        bytes[i] = static_cast<char>(i % 7 == 0 ? rng() : i % 13);  // partly compressible
    const std::string gz = samplemap::gzip_compress(bytes);
    EXPECT_EQ(static_cast<unsigned char>(gz[0]), 0x1f);
    EXPECT_EQ(static_cast<unsigned char>(gz[1]), 0x8b);
    EXPECT_EQ(gz.substr(4, 4), std::string(4, '\0'));  // no time stamp
    EXPECT_LT(gz.size(), bytes.size());
    EXPECT_EQ(samplemap::gzip_compress(bytes), gz);
    const auto path = samplemap::test::write_file("bytes.gz", gz);
    EXPECT_EQ(samplemap::read_input_file(path.string()), bytes);
    // An empty input compresses to a valid file that the readers refuse as empty.
    const auto empty = samplemap::test::write_file("empty.gz", samplemap::gzip_compress(""));
    EXPECT_THROW(samplemap::read_input_file(empty.string()), samplemap::InputError);
}

}  // namespace
