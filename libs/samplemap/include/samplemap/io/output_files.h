// Writing results so that a failure never leaves partial output behind.
#pragma once

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace samplemap {

/// Output could not be written; the message names the file.
class OutputError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

/// Writes every (path, bytes) pair to a temporary file beside its destination, then renames
/// them all into place. If any write fails, the temporaries are removed, no destination is
/// touched, and OutputError is thrown.
void write_files_atomically(const std::vector<std::pair<std::string, std::string>>& files);

}  // namespace samplemap
