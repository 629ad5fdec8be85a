// Lists given as text on the benchmarks' command lines ("0.15,0.1,0.05").
#pragma once

#include <algorithm>
#include <string>
#include <vector>

namespace samplemap::bench {

/// The parts of `text` between separators; empty parts are kept.
inline std::vector<std::string> split(const std::string& text, char separator) {
    std::vector<std::string> parts;
    for (std::size_t start = 0; start <= text.size();) {
        const std::size_t end = std::min(text.find(separator, start), text.size());
        parts.push_back(text.substr(start, end - start));
        start = end + 1;
    }
    return parts;
}

}  // namespace samplemap::bench
