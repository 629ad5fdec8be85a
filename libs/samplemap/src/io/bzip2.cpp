#include "io/bzip2.h"

#include <bzlib.h>

#include <new>

namespace samplemap {

bool is_bzip2(std::string_view prefix) {
    return prefix.size() >= 4 && prefix.substr(0, 3) == "BZh" && prefix[3] >= '1' &&
           prefix[3] <= '9';
}

namespace {

class Bzip2Decoder final : public StreamDecoder {
  public:
    Bzip2Decoder() { start(); }
    ~Bzip2Decoder() override { BZ2_bzDecompressEnd(&bz_); }
    Bzip2Decoder(const Bzip2Decoder&) = delete;
    Bzip2Decoder& operator=(const Bzip2Decoder&) = delete;

    const char* name() const override { return "bzip2"; }
    Step decode(const char*& in, std::size_t& in_left, char*& out, std::size_t& out_left) override {
        // Chunks are far below 4 GiB, libbz2's unsigned int.
        bz_.next_in = const_cast<char*>(in);
        bz_.avail_in = static_cast<unsigned>(in_left);
        bz_.next_out = out;
        bz_.avail_out = static_cast<unsigned>(out_left);
        const int status = BZ2_bzDecompress(&bz_);
        in = bz_.next_in;
        in_left = bz_.avail_in;
        out = bz_.next_out;
        out_left = bz_.avail_out;
        if (status == BZ_STREAM_END) return Step::StreamEnd;
        if (status == BZ_MEM_ERROR) throw std::bad_alloc();
        return status == BZ_OK ? Step::Progress : Step::Corrupt;
    }
    void restart() override {
        BZ2_bzDecompressEnd(&bz_);
        start();
    }

  private:
    void start() {
        bz_ = bz_stream{};
        // small = 0: the fast decoder (up to 3.7 MB for 900k blocks); verbosity 0.
        if (BZ2_bzDecompressInit(&bz_, 0, 0) != BZ_OK) throw std::bad_alloc();
    }
    bz_stream bz_{};
};

}  // namespace

std::unique_ptr<StreamDecoder> bzip2_decoder() {
    return std::make_unique<Bzip2Decoder>();
}

}  // namespace samplemap
