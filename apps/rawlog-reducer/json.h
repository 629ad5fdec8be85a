// Just enough JSON writing for the sub-commands' --json output.
#pragma once

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "samplemap/io/number_text.h"

namespace rawlog_reducer {

/// A JSON string literal, quoted and escaped.
inline std::string json_string(const std::string& text) {
    std::string out = "\"";
    for (unsigned char c : text) {
        switch (c) {
            case '"':
                out += "\\\"";
                break;
            case '\\':
                out += "\\\\";
                break;
            case '\n':
                out += "\\n";
                break;
            case '\t':
                out += "\\t";
                break;
            case '\r':
                out += "\\r";
                break;
            default:
                if (c < 0x20) {
                    char buffer[8];
                    std::snprintf(buffer, sizeof(buffer), "\\u%04x", c);
                    out += buffer;
                } else {
                    out += static_cast<char>(c);
                }
        }
    }
    return out + "\"";
}

using samplemap::round_trip_decimal;

/// A JSON number; JSON has no NaN or infinity, so those become null.
inline std::string json_number(double value) {
    return std::isfinite(value) ? round_trip_decimal(value) : "null";
}

}  // namespace rawlog_reducer
