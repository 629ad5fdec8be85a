// bzip2: the decoder the readers decompress bzip2 input with (the form the Freiburg SLAM
// evaluation publishes its CARMEN logs in).
#pragma once

#include <memory>
#include <string_view>

#include "io/stream_decoder.h"

namespace samplemap {

/// Whether `prefix`, a file's first bytes, starts as a bzip2 stream does: "BZh" and the block
/// size digit 1 to 9.
bool is_bzip2(std::string_view prefix);

/// A bzip2 decoder (libbz2); streams concatenated (pbzip2) are read one after another.
std::unique_ptr<StreamDecoder> bzip2_decoder();

}  // namespace samplemap
