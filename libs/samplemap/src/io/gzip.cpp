#include "io/gzip.h"

#include <zlib.h>

#include <new>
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

bool is_gzip(std::string_view prefix) {
    return prefix.size() >= 2 && static_cast<unsigned char>(prefix[0]) == 0x1f &&
           static_cast<unsigned char>(prefix[1]) == 0x8b;
}

namespace {

class GzipDecoder final : public StreamDecoder {
  public:
    GzipDecoder() {
        if (inflateInit2(&zs_, 15 + 16) != Z_OK) throw std::bad_alloc();  // 15 + 16: gzip
    }
    ~GzipDecoder() override { inflateEnd(&zs_); }
    GzipDecoder(const GzipDecoder&) = delete;
    GzipDecoder& operator=(const GzipDecoder&) = delete;

    const char* name() const override { return "gzip"; }
    Step decode(const char*& in, std::size_t& in_left, char*& out, std::size_t& out_left) override {
        // Chunks are far below 4 GiB, zlib's uInt.
        zs_.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(in));
        zs_.avail_in = static_cast<uInt>(in_left);
        zs_.next_out = reinterpret_cast<Bytef*>(out);
        zs_.avail_out = static_cast<uInt>(out_left);
        const int status = inflate(&zs_, Z_NO_FLUSH);
        in = reinterpret_cast<const char*>(zs_.next_in);
        in_left = zs_.avail_in;
        out = reinterpret_cast<char*>(zs_.next_out);
        out_left = zs_.avail_out;
        if (status == Z_STREAM_END) return Step::StreamEnd;
        return status == Z_OK || status == Z_BUF_ERROR ? Step::Progress : Step::Corrupt;
    }
    void restart() override { inflateReset(&zs_); }

  private:
    z_stream zs_{};
};

}  // namespace

std::unique_ptr<StreamDecoder> gzip_decoder() {
    return std::make_unique<GzipDecoder>();
}

}  // namespace samplemap
