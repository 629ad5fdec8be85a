#include "io/log_format.h"

#include <array>
#include <cctype>

namespace samplemap {
namespace {

bool is_identifier(std::string_view s) {
    if (s.empty() || !std::isalpha(static_cast<unsigned char>(s[0]))) return false;
    for (char c : s)
        if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != ':') return false;
    return true;
}

// CARMEN logs are plain text whose lines start with a message name or '#'. Looking at the
// first non-empty line is enough: every CARMEN writer starts with a comment or a message.
bool looks_like_carmen(std::string_view bytes) {
    static const std::array<std::string_view, 12> kMessages = {
        "#",    "FLASER", "RLASER",  "ROBOTLASER1", "ROBOTLASER2", "PARAM",
        "ODOM", "SYNC",   "TRUEPOS", "NEFF",        "RAWLASER1",   "POSITIONLASER"};
    std::size_t start = bytes.find_first_not_of(" \t\r\n");
    if (start == std::string_view::npos) return false;
    const std::string_view line = bytes.substr(start, bytes.find('\n', start) - start);
    for (unsigned char c : line)
        if (c != '\t' && c != '\r' && (c < 0x20 || c > 0x7e)) return false;
    for (std::string_view m : kMessages)
        if (line.substr(0, m.size()) == m && (m == "#" || line.size() == m.size() ||
                                              line[m.size()] == ' ' || line[m.size()] == '\t'))
            return true;
    return false;
}

// MRPT's CArchive starts an object with its class name: one byte 0x80 | length, then the name;
// files written before MRPT 0.5 use a little-endian 32-bit length instead.
std::string_view mrpt_class_name(std::string_view bytes) {
    if (bytes.empty()) return {};
    const auto head = static_cast<unsigned char>(bytes[0]);
    std::size_t length = head & 0x7f, start = 1;
    if (!(head & 0x80)) {
        if (bytes.size() < 4) return {};
        length = 0;
        for (int i = 3; i >= 0; --i)
            length = (length << 8) | static_cast<unsigned char>(bytes[i]);
        start = 4;
        if (length > 127) return {};
    }
    if (length == 0 || bytes.size() < start + length) return {};
    const std::string_view name = bytes.substr(start, length);
    return is_identifier(name) ? name : std::string_view{};
}

}  // namespace

DetectedFormat detect_format(std::string_view bytes) {
    const std::string_view name = mrpt_class_name(bytes);
    if (!name.empty()) return {LogFormat::MrptArchive, std::string(name)};
    if (looks_like_carmen(without_utf8_bom(bytes))) return {LogFormat::Carmen, {}};
    return {};
}

}  // namespace samplemap
