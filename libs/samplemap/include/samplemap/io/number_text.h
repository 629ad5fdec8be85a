// Numbers as text that reads back to the same double: for files, JSON and option echoes.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <string>

namespace samplemap {

/// The shorter of %.15g and %.17g that parses back to exactly `value` (0.1 stays "0.1").
inline std::string round_trip_decimal(double value) {
    char buffer[32];
    std::snprintf(buffer, sizeof(buffer), "%.15g", value);
    if (std::strtod(buffer, nullptr) != value)
        std::snprintf(buffer, sizeof(buffer), "%.17g", value);
    return buffer;
}

}  // namespace samplemap
