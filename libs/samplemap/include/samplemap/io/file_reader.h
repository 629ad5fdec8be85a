// Whole-file input with transparent gzip, and the checks every reader needs first.
#pragma once

#include <cstddef>
#include <string>

namespace samplemap {

/// The most bytes one input may hold, before and after gunzip: 2 GiB, far above any real 2-D
/// log and well inside this class of machine's memory, so a gzip bomb or
/// /dev/zero is an error instead of an exhausted memory.
constexpr std::size_t kDefaultMaxInputBytes = std::size_t{2} << 30;

/// The bytes of `path`, gunzipped when the content starts with the gzip magic (whatever the
/// file's name; every member of a multi-member file, then zero padding only); read once, so
/// pipes and FIFOs work. Throws InputError for a missing path, a
/// directory, an unreadable, empty or truncated/corrupt gzip file, and for more than
/// `max_bytes`, naming the file. A regular file needs memory for its bytes (gunzipped) and a
/// constant: it is read into one buffer of its size (gzip: of the size its trailer states, or,
/// when the output outgrows that, after inflating it once only counting). A pipe or device, whose
/// length is known only at its end, is held in blocks joined once: up to twice its bytes, and
/// `max_bytes` plus a block when it is refused.
std::string read_input_file(const std::string& path, std::size_t max_bytes = kDefaultMaxInputBytes);

}  // namespace samplemap
