#include "samplemap/io/file_reader.h"

#include <zlib.h>

#include <filesystem>
#include <fstream>
#include <system_error>

#include "samplemap/io/input_error.h"

namespace samplemap {
namespace {

bool has_gzip_magic(const std::string& bytes) {
    return bytes.size() >= 2 && static_cast<unsigned char>(bytes[0]) == 0x1f &&
           static_cast<unsigned char>(bytes[1]) == 0x8b;
}

// Inflates every gzip member in turn (concatenated .gz files are valid gzip).
std::string too_large(std::size_t max_bytes) {
    return "larger than the input limit of " + std::to_string(max_bytes >> 20) + " MiB";
}

std::string gunzip(const std::string& compressed, const std::string& path, std::size_t max_bytes) {
    std::string out;
    z_stream zs{};
    if (inflateInit2(&zs, 15 + 16) != Z_OK) throw InputError::at(path, "cannot start gunzip");
    zs.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(compressed.data()));
    zs.avail_in = static_cast<uInt>(compressed.size());
    char buffer[1 << 16];
    int status = Z_OK;
    while (true) {
        zs.next_out = reinterpret_cast<Bytef*>(buffer);
        zs.avail_out = sizeof(buffer);
        status = inflate(&zs, Z_NO_FLUSH);
        out.append(buffer, sizeof(buffer) - zs.avail_out);
        if (out.size() > max_bytes) {
            inflateEnd(&zs);
            throw InputError::at(path, "decompresses to " + too_large(max_bytes));
        }
        if (status == Z_STREAM_END) {
            if (zs.avail_in == 0) break;
            inflateReset(&zs);  // another member follows
            continue;
        }
        if (status != Z_OK) break;
        if (zs.avail_in == 0 && zs.avail_out != 0) break;  // input ran out mid-stream
    }
    inflateEnd(&zs);
    if (status == Z_DATA_ERROR || status == Z_NEED_DICT || status == Z_MEM_ERROR)
        throw InputError::at(path, "corrupt gzip data");
    if (status != Z_STREAM_END) throw InputError::at(path, "truncated gzip file");
    return out;
}

}  // namespace

std::string read_input_file(const std::string& path, std::size_t max_bytes) {
    namespace fs = std::filesystem;
    std::error_code ec;
    const auto status = fs::status(path, ec);
    if (!fs::exists(status)) throw InputError::at(path, "no such file");
    if (fs::is_directory(status)) throw InputError::at(path, "is a directory, not a log file");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError::at(path, "cannot open for reading");
    std::string bytes;
    char chunk[1 << 16];
    while (in.read(chunk, sizeof chunk) || in.gcount() > 0) {
        bytes.append(chunk, static_cast<std::size_t>(in.gcount()));
        if (bytes.size() > max_bytes) throw InputError::at(path, too_large(max_bytes));
    }
    if (in.bad()) throw InputError::at(path, "read error");
    if (bytes.empty()) throw InputError::at(path, "empty file");
    if (!has_gzip_magic(bytes)) return bytes;
    std::string text = gunzip(bytes, path, max_bytes);
    if (text.empty()) throw InputError::at(path, "empty file (after gunzip)");
    return text;
}

}  // namespace samplemap
