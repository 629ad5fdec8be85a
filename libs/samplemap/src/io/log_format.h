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

/// Looks at the first bytes of an (already gunzipped) file.
DetectedFormat detect_format(std::string_view bytes);

}  // namespace samplemap
