#include "io/stream_decoder.h"

#include <cstring>
#include <vector>

namespace samplemap {

std::string larger_than_input_limit(std::size_t max_bytes) {
    return "larger than the input limit of " + std::to_string(max_bytes >> 20) + " MiB";
}

std::size_t decode_stream(InputFile& file, const std::string& prefix, StreamDecoder& decoder,
                          std::size_t max_bytes,
                          const std::function<void(const char*, std::size_t)>& sink) {
    constexpr std::size_t kChunk = std::size_t{1} << 16;
    const std::string codec = decoder.name();
    std::vector<char> in(std::max(kChunk, prefix.size())), out(kChunk);
    std::memcpy(in.data(), prefix.data(), prefix.size());
    const char* next_in = in.data();
    std::size_t in_left = prefix.size();
    bool input_ended = false;
    const auto refill = [&] {
        if (in_left > 0 || input_ended) return;
        const std::size_t got = file.read(in.data(), in.size());
        input_ended = got == 0;
        next_in = in.data();
        in_left = got;
    };
    std::size_t total = 0;
    while (true) {
        refill();
        char* next_out = out.data();
        std::size_t out_left = out.size();
        const StreamDecoder::Step step = decoder.decode(next_in, in_left, next_out, out_left);
        const std::size_t produced = out.size() - out_left;
        total += produced;
        if (total > max_bytes)
            throw InputError::at(
                file.path(), codec + " data decompresses to " + larger_than_input_limit(max_bytes));
        sink(out.data(), produced);
        if (step == StreamDecoder::Step::Corrupt)
            throw InputError::at(file.path(), "corrupt " + codec + " data");
        if (step == StreamDecoder::Step::StreamEnd) {
            refill();
            if (in_left == 0) return total;
            decoder.restart();  // another stream follows
            continue;
        }
        if (input_ended && in_left == 0 && produced == 0)
            throw InputError::at(file.path(), "truncated " + codec + " file");
    }
}

}  // namespace samplemap
