// The one exception type for bad input: its message is the single line shown to the user.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>

namespace samplemap {

/// At most 40 characters of `text` for an error message, bytes outside printable ASCII written
/// as \xNN and "..." for the rest, so that a message stays one short line whatever it echoes.
inline std::string printable_excerpt(std::string_view text) {
    constexpr std::size_t kShown = 40;
    static const char* const kHex = "0123456789abcdef";
    std::string out;
    for (std::size_t i = 0; i < text.size() && i < kShown; ++i) {
        const auto c = static_cast<unsigned char>(text[i]);
        if (c >= 0x20 && c < 0x7f)
            out += static_cast<char>(c);
        else
            out += std::string("\\x") + kHex[c >> 4] + kHex[c & 15];
    }
    return out + (text.size() > kShown ? "..." : "");
}

/// printable_excerpt() in single quotes.
inline std::string quoted_excerpt(std::string_view text) {
    return "'" + printable_excerpt(text) + "'";
}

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
