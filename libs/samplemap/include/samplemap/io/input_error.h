// The one exception type for bad input: its message is the single line shown to the user.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>

namespace samplemap {

/// `text` with every byte outside printable ASCII written as \xNN (a backslash as \\), so that
/// text a file supplies (a recorded name, a header word) prints as one line and cannot move the
/// cursor, colour the terminal or forge a message line. Every such text is printed through it.
inline std::string printable_text(std::string_view text) {
    static const char* const kHex = "0123456789abcdef";
    std::string out;
    out.reserve(text.size());
    for (const char byte : text) {
        const auto c = static_cast<unsigned char>(byte);
        if (c == '\\')
            out += "\\\\";
        else if (c >= 0x20 && c < 0x7f)
            out += static_cast<char>(c);
        else
            out += std::string("\\x") + kHex[c >> 4] + kHex[c & 15];
    }
    return out;
}

/// printable_text() of at most 40 bytes of `text` for an error message, and "..." for the rest,
/// so that a message stays one short line whatever it echoes.
inline std::string printable_excerpt(std::string_view text) {
    constexpr std::size_t kShown = 40;
    return printable_text(text.substr(0, kShown)) + (text.size() > kShown ? "..." : "");
}

/// printable_excerpt() in single quotes.
inline std::string quoted_excerpt(std::string_view text) {
    return "'" + printable_excerpt(text) + "'";
}

class InputError : public std::runtime_error {
  public:
    explicit InputError(const std::string& message) : std::runtime_error(message) {}

    /// "file: what"; the file's name made printable, as it may come from a file (an .ini's
    /// file=).
    static InputError at(const std::string& file, const std::string& what) {
        return InputError(printable_text(file) + ": " + what);
    }
    /// "file:line: what", the form compilers use, so editors can jump to the line.
    static InputError at(const std::string& file, std::size_t line, const std::string& what) {
        return InputError(printable_text(file) + ":" + std::to_string(line) + ": " + what);
    }
};

}  // namespace samplemap
