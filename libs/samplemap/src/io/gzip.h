// gzip compression in memory, for the files the library writes.
#pragma once

#include <string>

namespace samplemap {

/// The gzip file of `bytes` (one member, modification time 0, so equal input gives equal
/// output). Throws std::runtime_error only if zlib fails, e.g. for lack of memory.
std::string gzip_compress(const std::string& bytes, int level = 6);

}  // namespace samplemap
