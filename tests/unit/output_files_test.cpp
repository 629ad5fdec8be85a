// Writing outputs: links written through, special files refused, one file never written twice,
// temporary names that fit any file name.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <string>

#include "io/output_files.h"
#include "scratch_files.h"

namespace {

namespace fs = std::filesystem;
using samplemap::OutputError;
using samplemap::write_files_atomically;
using samplemap::test::scratch_dir;
using samplemap::test::slurp;
using samplemap::test::write_file;

std::string error_of(const std::vector<std::pair<std::string, std::string>>& files) {
    try {
        write_files_atomically(files);
    } catch (const OutputError& e) {
        return e.what();
    }
    return "";
}

TEST(OutputFiles, AFailedWriteTouchesNoDestination) {
    const fs::path dir = scratch_dir();
    const std::string kept = (dir / "kept.txt").string();
    write_file("kept.txt", "old");
    fs::create_directories(dir / "blocked");
    EXPECT_THROW(
        samplemap::write_files_atomically({{kept, "new"}, {(dir / "blocked").string(), "x"}}),
        samplemap::OutputError);
    EXPECT_EQ(slurp(kept), "old");
    EXPECT_THROW(samplemap::write_files_atomically({{(dir / "no/such/dir/f").string(), "x"}}),
                 samplemap::OutputError);
}

TEST(OutputFiles, ASymbolicLinkIsWrittenThroughAndKept) {
    const fs::path dir = scratch_dir();
    const fs::path target = dir / "target.txt", link = dir / "link.txt";
    fs::remove(link);
    write_files_atomically({{target.string(), "old"}});
    fs::create_symlink(target, link);
    write_files_atomically({{link.string(), "new"}});
    EXPECT_TRUE(fs::is_symlink(fs::symlink_status(link)));
    EXPECT_EQ(slurp(target), "new");
}

TEST(OutputFiles, SpecialFilesAreRefused) {
    const fs::path fifo = scratch_dir() / "fifo";
    fs::remove(fifo);
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    EXPECT_EQ(error_of({{fifo.string(), "x"}}),
              fifo.string() + ": is not a regular file (a device, pipe or socket)");
    EXPECT_TRUE(fs::is_fifo(fifo));
    EXPECT_EQ(error_of({{"/dev/null", "x"}}),
              "/dev/null: is not a regular file (a device, pipe or socket)");
    EXPECT_EQ(error_of({{scratch_dir().string(), "x"}}),
              scratch_dir().string() + ": is a directory");
}

TEST(OutputFiles, OneFileIsNeverWrittenTwice) {
    const fs::path dir = scratch_dir();
    const std::string a = (dir / "a.csv").string(), same = (dir / "." / "a.csv").string();
    fs::remove(a);
    EXPECT_EQ(error_of({{a, "1"}, {same, "2"}}), same + ": written twice (also as " + a + ")");
    EXPECT_FALSE(fs::exists(a));
}

TEST(OutputFiles, NamesAsLongAsTheFileSystemAllowsStillGetATemporary) {
    const fs::path path = scratch_dir() / std::string(255, 'n');
    write_files_atomically({{path.string(), "long"}});
    EXPECT_EQ(slurp(path), "long");
    for (const auto& entry : fs::directory_iterator(scratch_dir()))
        EXPECT_EQ(entry.path().string().find(".tmp."), std::string::npos) << entry.path();
}

}  // namespace
