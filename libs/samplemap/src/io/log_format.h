// Recognising a log by its content rather than by its file name.
#pragma once

#include <string>
#include <string_view>

namespace samplemap {

enum class LogFormat {
    Carmen,       ///< CARMEN text log (.log, .clf)
    MrptArchive,  ///< an MRPT serialized object stream (.rawlog, .simplemap)
    Unknown,
};

struct DetectedFormat {
    LogFormat format = LogFormat::Unknown;
    /// For MRPT archives, the class of the first object ("CSimpleMap", "CRawlog",
    /// "CSensoryFrame", "CObservation2DRangeScan", …); this tells the rawlog flavour apart.
    std::string first_class;
};

/// `text` without a leading UTF-8 byte-order mark, which some editors on Windows write at the
/// start of a text file.
inline std::string_view without_utf8_bom(std::string_view text) {
    return text.substr(0, 3) == "\xEF\xBB\xBF" ? text.substr(3) : text;
}

/// Looks at the first bytes of an (already gunzipped) file.
DetectedFormat detect_format(std::string_view bytes);

}  // namespace samplemap
