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
/// them all into place. A symbolic link is written through: its target is replaced, the link
/// kept. A directory, device, pipe or socket is refused, and so are two pairs naming one file.
/// If anything fails, the temporaries are removed, no destination is touched, and OutputError
/// is thrown naming the file.
void write_files_atomically(const std::vector<std::pair<std::string, std::string>>& files);

}  // namespace samplemap
