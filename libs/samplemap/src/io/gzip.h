// gzip: compression in memory, for the files the library writes, and the decoder the readers
// inflate gzip input with.
#pragma once

#include <memory>
#include <string>
#include <string_view>

#include "io/stream_decoder.h"

namespace samplemap {

/// The gzip file of `bytes` (one member, modification time 0, so equal input gives equal
/// output). Throws std::runtime_error only if zlib fails, e.g. for lack of memory.
std::string gzip_compress(const std::string& bytes, int level = 6);

/// Whether `prefix`, a file's first bytes, starts with the gzip magic (RFC 1952).
bool is_gzip(std::string_view prefix);

/// A gzip decoder (zlib's inflate); members concatenated are read one after another.
std::unique_ptr<StreamDecoder> gzip_decoder();

}  // namespace samplemap
