// The one exception type for bad input: its message is the single line shown to the user.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>

namespace samplemap {

class InputError : public std::runtime_error {
  public:
    explicit InputError(const std::string& message) : std::runtime_error(message) {}

    /// "file: what"
    static InputError at(const std::string& file, const std::string& what) {
        return InputError(file + ": " + what);
    }
    /// "file:line: what", the form compilers use, so editors can jump to the line.
    static InputError at(const std::string& file, std::size_t line, const std::string& what) {
        return InputError(file + ":" + std::to_string(line) + ": " + what);
    }
};

}  // namespace samplemap
