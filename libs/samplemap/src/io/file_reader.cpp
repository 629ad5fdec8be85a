#include "samplemap/io/file_reader.h"

#include "io/bzip2.h"
#include "io/gzip.h"
#include "io/input_file.h"
#include "io/stream_decoder.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <functional>
#include <optional>
#include <system_error>
#include <vector>

#include "samplemap/io/input_error.h"

namespace samplemap {
namespace {

constexpr std::size_t kChunk = std::size_t{1} << 16;
// A stream of unknown length is held in blocks of this size until its end.
constexpr std::size_t kBlock = std::size_t{1} << 20;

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

/// Thrown by a sink whose buffer the size hint did not fit.
struct HintTooSmall {};

/// The decompressed bytes of `file`. A stream is decoded once into blocks. A regular file with
/// a `size_hint` (gzip's trailer) is decoded once into a buffer of that size when it holds the
/// output (one member under 4 GiB: the usual file); else, and without a hint, twice, first only
/// counting, so that its bytes go into one buffer of their exact size. Either way memory stays
/// within the limit plus a block.
std::string decompress_file(InputFile& file, const std::string& prefix,
                            const std::function<std::unique_ptr<StreamDecoder>()>& make_decoder,
                            std::optional<std::uintmax_t> size_hint, std::size_t max_bytes) {
    if (!file.regular()) {
        Blocks blocks;
        decode_stream(file, prefix, *make_decoder(), max_bytes,
                      [&](const char* data, std::size_t n) { blocks.append(data, n); });
        return blocks.join();
    }
    if (size_hint) {
        // Deflate expands at most 1032:1, so a hint claiming more is not believed.
        const std::uintmax_t stated =
            std::min<std::uintmax_t>({*size_hint, max_bytes, 1032 * file.size() + kChunk});
        std::string bytes;
        bytes.reserve(static_cast<std::size_t>(stated));
        try {
            decode_stream(file, prefix, *make_decoder(), max_bytes,
                          [&](const char* data, std::size_t n) {
                              if (n > stated - bytes.size()) throw HintTooSmall{};
                              bytes.append(data, n);
                          });
            return bytes;
        } catch (const HintTooSmall&) {
        }
    }
    file.rewind();
    const std::size_t size =
        decode_stream(file, "", *make_decoder(), max_bytes, [](const char*, std::size_t) {});
    file.rewind();
    std::string bytes(size, '\0');
    std::size_t at = 0;
    const auto changed = [&] { return InputError::at(file.path(), "changed while it was read"); };
    decode_stream(file, "", *make_decoder(), max_bytes, [&](const char* data, std::size_t n) {
        if (n > size - at) throw changed();
        std::memcpy(bytes.data() + at, data, n);
        at += n;
    });
    if (at != size) throw changed();
    return bytes;
}

/// The bytes of a file that is not compressed, `prefix` being its first. A regular file is read
/// into one buffer of its size, a stream into blocks.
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
            if (bytes.size() + got > max_bytes)
                throw InputError::at(path, larger_than_input_limit(max_bytes));
            bytes.append(chunk.data(), got);
        }
        return bytes;
    }
    if (file.regular()) throw InputError::at(path, larger_than_input_limit(max_bytes));
    Blocks blocks;
    blocks.append(prefix.data(), prefix.size());
    while (const std::size_t got = file.read(chunk.data(), chunk.size())) {
        if (blocks.size() + got > max_bytes)
            throw InputError::at(path, larger_than_input_limit(max_bytes));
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
    // The first bytes tell the codec; a stream cannot be read again, so they are handed on.
    std::string prefix(4, '\0');
    prefix.resize(file.read_fully(prefix.data(), prefix.size()));
    if (prefix.empty()) throw InputError::at(path, "empty file");
    std::string text;
    if (is_gzip(prefix))
        text = decompress_file(file, prefix, gzip_decoder, file.last_word(), max_bytes);
    else if (is_bzip2(prefix))
        text = decompress_file(file, prefix, bzip2_decoder, std::nullopt, max_bytes);
    else
        return read_plain(file, prefix, path, max_bytes);
    if (text.empty())
        throw InputError::at(path, std::string("empty file (after ") +
                                       (is_gzip(prefix) ? "gunzip" : "bunzip2") + ")");
    return text;
}

}  // namespace samplemap
