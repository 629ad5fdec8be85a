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

// A regular file is inflated into the size its trailer states; a trailer that states too little
// (members before the last) falls back to counting first, one that lies is a corrupt file.
TEST(Gzip, TheTrailersSizeIsAHintThatNeverDecidesTheBytes) {
    const std::string first(200000, 'a'), last(1000, 'b');
    const std::string two_members =
        samplemap::gzip_compress(first) + samplemap::gzip_compress(last);
    EXPECT_EQ(
        samplemap::read_input_file(samplemap::test::write_file("two.gz", two_members).string()),
        first + last);
    for (const std::string& lie :
         {std::string("\x00\x00\x00\x00", 4), std::string("\xff\xff\xff\x7f")}) {
        std::string lying = samplemap::gzip_compress(first);
        lying.replace(lying.size() - 4, 4, lie);
        const auto path = samplemap::test::write_file("lying.gz", lying);
        try {
            samplemap::read_input_file(path.string());
            ADD_FAILURE() << "a gzip file whose trailer lies was read";
        } catch (const samplemap::InputError& e) {
            EXPECT_NE(std::string(e.what()).find("corrupt gzip data"), std::string::npos)
                << e.what();
        }
    }
}

}  // namespace
