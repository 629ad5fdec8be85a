// Writing outputs: links written through, special files refused, one file never written twice,
// temporary names that fit any file name, all outputs or none, one writer at a time, nothing
// left behind by a signal.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <linux/fs.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/ioctl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <string>
#include <thread>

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

/// The names in `dir` that are hidden temporaries of write_files_atomically.
std::vector<std::string> leftovers(const fs::path& dir) {
    std::vector<std::string> found;
    for (const auto& entry : fs::directory_iterator(dir)) {
        const std::string name = entry.path().filename().string();
        if (name[0] == '.' &&
            (name.find(".tmp.") != std::string::npos || name.find(".old.") != std::string::npos))
            found.push_back(name);
    }
    return found;
}

/// Makes a file immutable while it lives (a rename onto it fails with EPERM, whoever runs
/// it): a real failure of the last rename, after the others succeeded.
class Immutable {
  public:
    explicit Immutable(const fs::path& path) : fd_(::open(path.c_str(), O_RDONLY)) {
        int flags = 0;
        ok_ = fd_ >= 0 && ::ioctl(fd_, FS_IOC_GETFLAGS, &flags) == 0 &&
              (flags |= FS_IMMUTABLE_FL, ::ioctl(fd_, FS_IOC_SETFLAGS, &flags) == 0);
        error_ = std::strerror(errno);
    }
    ~Immutable() {
        int flags = 0;
        if (ok_ && ::ioctl(fd_, FS_IOC_GETFLAGS, &flags) == 0) {
            flags &= ~FS_IMMUTABLE_FL;
            ::ioctl(fd_, FS_IOC_SETFLAGS, &flags);
        }
        if (fd_ >= 0) ::close(fd_);
    }
    Immutable(const Immutable&) = delete;
    Immutable& operator=(const Immutable&) = delete;
    bool ok() const { return ok_; }
    const std::string& error() const { return error_; }

  private:
    int fd_;
    bool ok_ = false;
    std::string error_;
};

TEST(OutputFiles, ARenameThatFailsPutsTheOutputsRenamedBeforeItBack) {
    const fs::path dir = scratch_dir();
    const fs::path kept = write_file("kept.txt", "old"), stuck = write_file("stuck.txt", "old");
    const fs::path fresh = dir / "fresh.txt";
    const Immutable immutable(stuck);
    ASSERT_TRUE(immutable.ok()) << "this test needs FS_IMMUTABLE_FL on the scratch folder's "
                                   "file system (CAP_LINUX_IMMUTABLE, ext4 or tmpfs): "
                                << immutable.error();
    EXPECT_EQ(error_of({{kept.string(), "new"}, {fresh.string(), "new"}, {stuck.string(), "new"}}),
              stuck.string() +
                  ": cannot move into place: Operation not permitted (the outputs written "
                  "before it were restored)");
    EXPECT_EQ(slurp(kept), "old");
    EXPECT_FALSE(fs::exists(fresh));
    EXPECT_EQ(slurp(stuck), "old");
    EXPECT_EQ(leftovers(dir), std::vector<std::string>{});
}

TEST(OutputFiles, ADanglingLinkIsWrittenThroughAndKept) {
    const fs::path dir = scratch_dir();
    const fs::path link = dir / "link.txt", target = dir / "later" / "target.txt";
    fs::create_directories(dir / "later");
    fs::create_symlink(fs::path("later") / "target.txt", link);  // relative, as users make them
    write_files_atomically({{link.string(), "through"}});
    EXPECT_TRUE(fs::is_symlink(fs::symlink_status(link)));
    EXPECT_EQ(slurp(target), "through");
}

TEST(OutputFiles, ANameTooLongIsRefusedNamingTheOutput) {
    const fs::path path = scratch_dir() / (std::string(252, 'n') + ".txt");
    EXPECT_EQ(error_of({{path.string(), "x"}}),
              path.string() + ": the name is longer than the file system allows (255 bytes)");
    EXPECT_THROW(samplemap::check_output_path(path.string()), OutputError);
    EXPECT_NO_THROW(samplemap::check_output_path((scratch_dir() / "short.txt").string()));
}

TEST(OutputFiles, ErrorsNameTheOutputNeverItsTemporary) {
    const std::string path = (scratch_dir() / "no" / "such" / "folder.txt").string();
    EXPECT_EQ(error_of({{path, "x"}}), path + ": cannot create: No such file or directory");
}

// Writers hold an flock on the folder while they rename; a reader taking it too sees the
// outputs of one run, never one run's first file beside another's second.
TEST(OutputFiles, ConcurrentWritersNeverMixTheirOutputs) {
    const fs::path dir = scratch_dir();
    const std::string a = (dir / "a.txt").string(), b = (dir / "b.txt").string();
    write_files_atomically({{a, "start"}, {b, "start"}});
    std::vector<pid_t> writers;
    for (int w = 0; w < 2; ++w) {
        const pid_t pid = ::fork();
        ASSERT_GE(pid, 0);
        if (pid == 0) {
            for (int i = 0; i < 300; ++i) {
                const std::string run = std::to_string(w) + "." + std::to_string(i);
                write_files_atomically({{a, run}, {b, run}});
            }
            ::_exit(0);
        }
        writers.push_back(pid);
    }
    int mixed = 0, looks = 0;
    const int folder = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY);
    ASSERT_GE(folder, 0);
    for (bool running = true; running; ++looks) {
        ::flock(folder, LOCK_EX);
        if (slurp(a) != slurp(b)) ++mixed;
        ::flock(folder, LOCK_UN);
        running = false;
        for (const pid_t pid : writers)
            running = running || ::waitpid(pid, nullptr, WNOHANG) == 0;
    }
    ::close(folder);
    for (const pid_t pid : writers)
        ::waitpid(pid, nullptr, 0);
    EXPECT_EQ(mixed, 0) << "of " << looks << " looks";
    EXPECT_EQ(slurp(a), slurp(b));
    EXPECT_EQ(leftovers(dir), std::vector<std::string>{});
}

// A run stopped by SIGTERM (or SIGINT) while it writes leaves no temporary behind, and each
// output is either the old one or complete.
TEST(OutputFiles, ASignalWhileWritingLeavesNoTemporary) {
    const fs::path dir = scratch_dir();
    const std::string bytes(64 << 20, 'x');
    std::vector<std::pair<std::string, std::string>> outputs;  // 256 MB: a long window
    for (const char* name : {"a.bin", "b.bin", "c.bin", "d.bin"})
        outputs.emplace_back((dir / name).string(), bytes);
    for (const int signal_number : {SIGTERM, SIGINT}) {
        for (const auto& [out, unused] : outputs)
            fs::remove(out);
        const pid_t pid = ::fork();
        ASSERT_GE(pid, 0);
        if (pid == 0) {
            write_files_atomically(outputs);
            ::_exit(0);
        }
        // As soon as the temporary exists, the child is inside its write.
        int status = 0;
        pid_t ended = 0;
        while (leftovers(dir).empty() && (ended = ::waitpid(pid, &status, WNOHANG)) == 0)
            std::this_thread::sleep_for(std::chrono::microseconds(100));
        ASSERT_EQ(ended, 0) << "the write ended before the signal could be sent";
        ::kill(pid, signal_number);
        ASSERT_EQ(::waitpid(pid, &status, 0), pid);
        EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == signal_number) << status;
        EXPECT_EQ(leftovers(dir), std::vector<std::string>{});
        bool any = false, all = true;  // all or none, too
        for (const auto& [out, unused] : outputs) {
            any = any || fs::exists(out);
            all = all && fs::exists(out) && fs::file_size(out) == bytes.size();
        }
        EXPECT_TRUE(all || !any);
    }
}

}  // namespace
