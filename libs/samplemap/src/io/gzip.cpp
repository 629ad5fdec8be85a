#include "io/gzip.h"

#include <zlib.h>

#include <stdexcept>

namespace samplemap {

std::string gzip_compress(const std::string& bytes, int level) {
    z_stream zs{};
    // 15 + 16: a gzip wrapper instead of zlib's; the header zlib writes has no time stamp.
    if (deflateInit2(&zs, level, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY) != Z_OK)
        throw std::runtime_error("gzip: cannot start the compressor");
    std::string out(deflateBound(&zs, static_cast<uLong>(bytes.size())) + 32, '\0');
    zs.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(bytes.data()));
    zs.avail_in = static_cast<uInt>(bytes.size());
    zs.next_out = reinterpret_cast<Bytef*>(out.data());
    zs.avail_out = static_cast<uInt>(out.size());
    const int status = deflate(&zs, Z_FINISH);
    const std::size_t written = out.size() - zs.avail_out;
    deflateEnd(&zs);
    if (status != Z_STREAM_END) throw std::runtime_error("gzip: compression failed");
    out.resize(written);
    return out;
}

}  // namespace samplemap
