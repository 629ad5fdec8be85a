#include "io/stream_decoder.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <optional>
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
    std::uint64_t fed = prefix.size();  // bytes of the file handed to the decoder so far
    const auto refill = [&] {
        if (in_left > 0 || input_ended) return;
        const std::size_t got = file.read(in.data(), in.size());
        input_ended = got == 0;
        fed += got;
        next_in = in.data();
        in_left = got;
    };
    // After the last stream, zero bytes are padding (tapes and block devices add them; gzip(1)
    // ignores them too); anything else that does not start another stream is refused, named
    // by its offset.
    std::optional<std::uint64_t> after_stream;  // the offset where the last stream ended
    const auto not_a_stream = [&] {
        return InputError::at(file.path(), "bytes after the end of the " + codec +
                                               " data at byte " + std::to_string(*after_stream) +
                                               " are neither another " + codec +
                                               " stream nor zero padding");
    };
    const auto expect_padding_only = [&] {
        for (; in_left > 0 || !input_ended; refill()) {
            if (std::any_of(next_in, next_in + in_left, [](char c) { return c != 0; }))
                throw not_a_stream();
            in_left = 0;
        }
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
        if (step == StreamDecoder::Step::Corrupt) {
            if (after_stream) throw not_a_stream();  // garbage where a stream would start
            throw InputError::at(file.path(), "corrupt " + codec + " data");
        }
        if (produced > 0) after_stream.reset();
        if (step == StreamDecoder::Step::StreamEnd) {
            refill();
            if (in_left == 0) return total;
            after_stream = fed - in_left;
            if (*next_in == 0) {
                expect_padding_only();
                return total;
            }
            decoder.restart();  // another stream follows
            continue;
        }
        if (input_ended && in_left == 0 && produced == 0)
            throw InputError::at(file.path(), "truncated " + codec + " file");
    }
}

}  // namespace samplemap
