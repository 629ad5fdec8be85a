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

/// Throws OutputError naming `path` if no output can be written there whatever the bytes: a
/// directory, device, pipe or socket, a link that cannot be followed, a name or path longer
/// than the file system allows. A command checks its outputs so before any work.
void check_output_path(const std::string& path);

/// Writes every (path, bytes) pair to a temporary file beside its destination, then renames
/// them all into place, or none: the destinations replaced are kept (hard links, or copies)
/// until the last rename has succeeded, and put back if one fails. A symbolic link, dangling
/// or not, is written through: its final target is replaced, the link kept. Paths
/// check_output_path() refuses are refused, and so are two pairs naming one file. The renames
/// hold an flock on each destination folder, so two processes writing the same outputs commit
/// one after the other, never interleaved. SIGINT, SIGTERM and SIGHUP (when the program left
/// them at their default) remove the temporaries before the signal ends the process, and wait
/// for the renames to finish. If anything fails, no temporary remains, no destination is
/// changed, and OutputError is thrown naming the output as given (never a temporary).
void write_files_atomically(const std::vector<std::pair<std::string, std::string>>& files);

}  // namespace samplemap
