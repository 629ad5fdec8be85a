// An input file opened once and read forward, as the readers of every format need it.
#pragma once

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <string>

#include "samplemap/io/input_error.h"

namespace samplemap {

/// An open file read forward once, or again from its start when it is a regular file
/// (rewind()).
class InputFile {
  public:
    explicit InputFile(const std::string& path) : path_(path) {
        fd_ = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
        if (fd_ < 0 || ::fstat(fd_, &stat_) != 0) {
            if (fd_ >= 0) ::close(fd_);
            throw InputError::at(path, "cannot open for reading");
        }
    }
    ~InputFile() { ::close(fd_); }
    InputFile(const InputFile&) = delete;
    InputFile& operator=(const InputFile&) = delete;

    const std::string& path() const { return path_; }
    /// Pipes, FIFOs and devices have no size to read into.
    bool regular() const { return S_ISREG(stat_.st_mode); }
    std::uintmax_t size() const { return static_cast<std::uintmax_t>(stat_.st_size); }

    /// Up to `n` bytes; 0 at the end.
    std::size_t read(char* data, std::size_t n) {
        while (true) {
            const ssize_t got = ::read(fd_, data, n);
            if (got >= 0) return static_cast<std::size_t>(got);
            if (errno != EINTR) throw InputError::at(path_, "read error");
        }
    }
    /// Fills `data` unless the file ends first; the bytes read.
    std::size_t read_fully(char* data, std::size_t n) {
        std::size_t done = 0;
        while (done < n) {
            const std::size_t got = read(data + done, n - done);
            if (got == 0) break;
            done += got;
        }
        return done;
    }
    void rewind() {
        if (::lseek(fd_, 0, SEEK_SET) != 0) throw InputError::at(path_, "read error");
    }
    /// The last four bytes of a regular file, little-endian (a gzip file's ISIZE), or 0 for a
    /// file too short to hold them.
    std::uint32_t last_word() const {
        unsigned char word[4];
        if (size() < sizeof word ||
            ::pread(fd_, word, sizeof word, static_cast<off_t>(size() - sizeof word)) != 4)
            return 0;
        return std::uint32_t{word[0]} | std::uint32_t{word[1]} << 8 | std::uint32_t{word[2]} << 16 |
               std::uint32_t{word[3]} << 24;
    }

  private:
    std::string path_;
    int fd_ = -1;
    struct stat stat_ {};
};

}  // namespace samplemap
