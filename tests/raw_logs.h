// The raw CARMEN logs of ../shared/datasets/radish-raw/ beside their corrected counterparts,
// bzip2 made at test time, and the TUM trajectories written of them.
#pragma once

#include <bzlib.h>

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/number_text.h"

namespace samplemap::test {

/// A raw log's name in radish-raw/, its corrected counterpart's in carmen/, and its FLASER
/// lines as its README counts them.
struct RawLogPair {
    std::string raw, corrected;
    std::size_t raw_scans;
};

inline const std::vector<RawLogPair>& raw_log_pairs() {
    static const std::vector<RawLogPair> pairs = {{"intel", "intel", 13631},
                                                  {"aces", "aces", 7374},
                                                  {"fr079", "freiburg-079", 4934},
                                                  {"mit-csail", "csail", 1988}};
    return pairs;
}

/// The corrected logs of carmen/ (all six).
inline const std::vector<std::string>& corrected_logs() {
    static const std::vector<std::string> names = {"intel",        "aces",         "seattle",
                                                   "freiburg-101", "freiburg-079", "csail"};
    return names;
}

/// `bytes` as one bzip2 stream (libbz2, 900k blocks).
inline std::string bzip2_compress(const std::string& bytes) {
    // libbz2's bound: 1 % more plus 600 bytes.
    std::string out(bytes.size() + bytes.size() / 100 + 600, '\0');
    auto size = static_cast<unsigned>(out.size());
    if (BZ2_bzBuffToBuffCompress(out.data(), &size, const_cast<char*>(bytes.data()),
                                 static_cast<unsigned>(bytes.size()), 9, 0, 0) != BZ_OK)
        throw std::runtime_error("bzip2 compression failed");
    out.resize(size);
    return out;
}

/// The numbers of each line of a TUM trajectory's text, comment lines skipped; a field that is
/// not a number reads as NaN, which fails any comparison.
inline std::vector<std::vector<double>> tum_lines(const std::string& text) {
    std::vector<std::vector<double>> lines;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream fields(line);
        std::vector<double> numbers;
        for (std::string field; fields >> field;)
            numbers.push_back(samplemap::parse_real(field).value_or(NAN));
        lines.push_back(numbers);
    }
    return lines;
}

}  // namespace samplemap::test
