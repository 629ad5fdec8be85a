// Whole-file input with transparent gzip, and the checks every reader needs first.
#pragma once

#include <string>

namespace samplemap {

/// The bytes of `path`, gunzipped when the content starts with the gzip magic (whatever the
/// file's name). Throws InputError for a missing path, a directory, an unreadable, empty or
/// truncated/corrupt gzip file, naming the file.
std::string read_input_file(const std::string& path);

}  // namespace samplemap
