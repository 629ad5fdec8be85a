#include "samplemap/io/file_reader.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <zlib.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <system_error>
#include <vector>

#include "samplemap/io/input_error.h"

namespace samplemap {
namespace {

constexpr std::size_t kChunk = std::size_t{1} << 16;
// A stream of unknown length is held in blocks of this size until its end.
constexpr std::size_t kBlock = std::size_t{1} << 20;

std::string too_large(std::size_t max_bytes) {
    return "larger than the input limit of " + std::to_string(max_bytes >> 20) + " MiB";
}

/// An open file read forward once, or twice when it is a regular file (rewind()).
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
    /// The last four bytes of a regular file, little-endian: a gzip file's ISIZE, its last
    /// member's length mod 2^32 (RFC 1952), or 0 for a file too short to hold one.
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

/// Bytes of unknown total, held in blocks and joined once at the end, so that growing never
/// copies what is already held (a string that doubles needs three halves of its size or more).
class Blocks {
  public:
    void append(const char* data, std::size_t n) {
        while (n > 0) {
            if (blocks_.empty() || blocks_.back().size() == kBlock) {
                blocks_.emplace_back();
                blocks_.back().reserve(kBlock);
            }
            const std::size_t take = std::min(n, kBlock - blocks_.back().size());
            blocks_.back().append(data, take);
            data += take, n -= take, size_ += take;
        }
    }
    std::size_t size() const { return size_; }
    std::string join() {
        std::string out;
        out.reserve(size_);
        for (std::string& block : blocks_) {
            out += block;
            std::string().swap(block);
        }
        blocks_.clear();
        return out;
    }

  private:
    std::vector<std::string> blocks_;
    std::size_t size_ = 0;
};

/// Inflates every gzip member of `file` in turn (concatenated .gz files are valid gzip, and
/// bgzip and pigz write many members), starting with the `prefix` already read from it,
/// handing the output to `sink` piece by piece; after the last member only zero padding may
/// follow. Refuses more than `max_bytes` of output. Returns the bytes of output.
template <class Sink>
std::size_t gunzip(InputFile& file, const std::string& prefix, const std::string& path,
                   std::size_t max_bytes, const Sink& sink) {
    struct Inflater {
        z_stream zs{};
        ~Inflater() { inflateEnd(&zs); }
    } inflater;
    z_stream& zs = inflater.zs;
    if (inflateInit2(&zs, 15 + 16) != Z_OK) throw InputError::at(path, "cannot start gunzip");
    std::vector<char> in(kChunk), out(kChunk);
    std::memcpy(in.data(), prefix.data(), prefix.size());
    zs.next_in = reinterpret_cast<Bytef*>(in.data());
    zs.avail_in = static_cast<uInt>(prefix.size());
    bool input_ended = false;
    std::uint64_t fed = prefix.size();  // bytes of the file handed to zlib so far
    const auto refill = [&] {
        if (zs.avail_in > 0 || input_ended) return;
        const std::size_t got = file.read(in.data(), in.size());
        input_ended = got == 0;
        fed += got;
        zs.next_in = reinterpret_cast<Bytef*>(in.data());
        zs.avail_in = static_cast<uInt>(got);
    };
    // After the last member, zero bytes are padding (tapes and block devices add them; gzip(1)
    // ignores them too); anything else that is not another member is refused, at its offset.
    const auto expect_padding_only = [&] {
        const std::uint64_t at = fed - zs.avail_in;
        for (; zs.avail_in > 0 || !input_ended; refill()) {
            const Bytef* begin = zs.next_in;
            const Bytef* end = begin + zs.avail_in;
            if (std::find_if(begin, end, [](Bytef b) { return b != 0; }) != end)
                throw InputError::at(path, "bytes after the end of the gzip data at byte " +
                                               std::to_string(at) +
                                               " are neither another gzip member nor zero padding");
            zs.avail_in = 0;
        }
    };
    std::size_t total = 0;
    int status = Z_OK;
    while (true) {
        refill();
        zs.next_out = reinterpret_cast<Bytef*>(out.data());
        zs.avail_out = static_cast<uInt>(out.size());
        status = inflate(&zs, Z_NO_FLUSH);
        const std::size_t produced = out.size() - zs.avail_out;
        total += produced;
        if (total > max_bytes)
            throw InputError::at(path, "decompresses to " + too_large(max_bytes));
        sink(out.data(), produced);
        if (status == Z_STREAM_END) {
            refill();
            if (zs.avail_in == 0) break;
            if (zs.next_in[0] != 0x1f) {
                expect_padding_only();
                break;
            }
            inflateReset(&zs);  // another member follows
            continue;
        }
        if (status != Z_OK && status != Z_BUF_ERROR) break;
        if (input_ended && zs.avail_in == 0 && produced == 0) break;  // ended mid-stream
    }
    if (status == Z_DATA_ERROR || status == Z_NEED_DICT || status == Z_MEM_ERROR)
        throw InputError::at(path, "corrupt gzip data");
    if (status != Z_STREAM_END) throw InputError::at(path, "truncated gzip file");
    return total;
}

/// Thrown by a sink whose buffer the gzip trailer's size did not fit.
struct TrailerTooSmall {};

/// The gunzipped bytes. A regular file is inflated once into a buffer of the size its gzip
/// trailer states, when that holds the output (one member under 4 GiB: the usual file); else
/// twice, first only counting, so that its bytes go into one buffer of their exact size. A
/// stream is inflated once into blocks. Either way memory stays within the limit plus a block.
std::string gunzip_file(InputFile& file, const std::string& prefix, const std::string& path,
                        std::size_t max_bytes) {
    if (!file.regular()) {
        Blocks blocks;
        gunzip(file, prefix, path, max_bytes,
               [&](const char* data, std::size_t n) { blocks.append(data, n); });
        return blocks.join();
    }
    // Deflate expands at most 1032:1, so a trailer claiming more is not believed.
    const std::uintmax_t stated =
        std::min<std::uintmax_t>({file.last_word(), max_bytes, 1032 * file.size() + kChunk});
    {
        std::string bytes;
        bytes.reserve(static_cast<std::size_t>(stated));
        try {
            gunzip(file, prefix, path, max_bytes, [&](const char* data, std::size_t n) {
                if (n > stated - bytes.size()) throw TrailerTooSmall{};
                bytes.append(data, n);
            });
            return bytes;
        } catch (const TrailerTooSmall&) {
        }
    }
    file.rewind();
    const std::size_t size = gunzip(file, "", path, max_bytes, [](const char*, std::size_t) {});
    file.rewind();
    std::string bytes(size, '\0');
    std::size_t at = 0;
    const auto changed = [&] { return InputError::at(path, "changed while it was read"); };
    gunzip(file, "", path, max_bytes, [&](const char* data, std::size_t n) {
        if (n > size - at) throw changed();
        std::memcpy(bytes.data() + at, data, n);
        at += n;
    });
    if (at != size) throw changed();
    return bytes;
}

/// The bytes of a file that is not gzip, `prefix` being its first. A regular file is read into
/// one buffer of its size, a stream into blocks.
std::string read_plain(InputFile& file, const std::string& prefix, const std::string& path,
                       std::size_t max_bytes) {
    std::vector<char> chunk(kChunk);
    if (file.regular() && file.size() <= max_bytes) {
        std::string bytes(static_cast<std::size_t>(file.size()), '\0');
        std::memcpy(bytes.data(), prefix.data(), std::min(prefix.size(), bytes.size()));
        const std::size_t start = std::min(prefix.size(), bytes.size());
        bytes.resize(start + file.read_fully(bytes.data() + start, bytes.size() - start));
        // A file that grew since it was measured: the rest is appended as it comes.
        while (const std::size_t got = file.read(chunk.data(), chunk.size())) {
            if (bytes.size() + got > max_bytes) throw InputError::at(path, too_large(max_bytes));
            bytes.append(chunk.data(), got);
        }
        return bytes;
    }
    if (file.regular()) throw InputError::at(path, too_large(max_bytes));
    Blocks blocks;
    blocks.append(prefix.data(), prefix.size());
    while (const std::size_t got = file.read(chunk.data(), chunk.size())) {
        if (blocks.size() + got > max_bytes) throw InputError::at(path, too_large(max_bytes));
        blocks.append(chunk.data(), got);
    }
    return blocks.join();
}

}  // namespace

std::string read_input_file(const std::string& path, std::size_t max_bytes) {
    namespace fs = std::filesystem;
    std::error_code ec;
    const auto status = fs::status(path, ec);
    if (!fs::exists(status)) throw InputError::at(path, "no such file");
    if (fs::is_directory(status)) throw InputError::at(path, "is a directory, not a log file");
    InputFile file(path);
    // The first two bytes say whether it is gzip; a stream cannot be read again, so they are
    // handed on.
    std::string prefix(2, '\0');
    prefix.resize(file.read_fully(prefix.data(), prefix.size()));
    if (prefix.empty()) throw InputError::at(path, "empty file");
    const bool gzip = prefix.size() == 2 && static_cast<unsigned char>(prefix[0]) == 0x1f &&
                      static_cast<unsigned char>(prefix[1]) == 0x8b;
    if (!gzip) return read_plain(file, prefix, path, max_bytes);
    std::string text = gunzip_file(file, prefix, path, max_bytes);
    if (text.empty()) throw InputError::at(path, "empty file (after gunzip)");
    return text;
}

}  // namespace samplemap
