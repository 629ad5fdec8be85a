// Decompression as a small family: one file per codec (gzip.cpp, bzip2.cpp) implements one
// step of its decoder; decode_stream() drives any of them under the one input budget.
#pragma once

#include <cstddef>
#include <functional>
#include <memory>
#include <string>

#include "io/input_file.h"

namespace samplemap {

/// A codec's streaming decoder.
class StreamDecoder {
  public:
    enum class Step {
        Progress,   ///< consumed input or produced output, or needs more input
        StreamEnd,  ///< a whole stream (a gzip member, a bzip2 stream) has ended
        Corrupt,    ///< the data cannot be decoded
    };
    virtual ~StreamDecoder() = default;
    /// The codec's name, for messages: "gzip", "bzip2".
    virtual const char* name() const = 0;
    /// Decodes from `in` (`in_left` bytes) into `out` (`out_left` bytes), advancing both.
    virtual Step decode(const char*& in, std::size_t& in_left, char*& out,
                        std::size_t& out_left) = 0;
    /// Gets ready for another stream, concatenated after the one that ended (valid in both
    /// formats: `cat a.gz b.gz`, pbzip2's output).
    virtual void restart() = 0;
};

/// Decodes every stream of `file` in turn, starting with the `prefix` already read from it,
/// handing the output to `sink` piece by piece; after the last stream only zero padding may
/// follow (anything else is refused, naming its offset). Throws InputError naming the file and the
/// codec when the data is corrupt or ends mid-stream, and when the output exceeds
/// `max_bytes` (before allocating for it). Returns the bytes of output.
std::size_t decode_stream(InputFile& file, const std::string& prefix, StreamDecoder& decoder,
                          std::size_t max_bytes,
                          const std::function<void(const char*, std::size_t)>& sink);

/// "larger than the input limit of N MiB", the words of every input budget refusal.
std::string larger_than_input_limit(std::size_t max_bytes);

}  // namespace samplemap
