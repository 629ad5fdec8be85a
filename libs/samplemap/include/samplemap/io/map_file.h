// The .samplemap file: a learned map with what made it (its options, its input, its report),
// read and written without MRPT.
//
// The file is gzip around one object in MRPT's archive framing, so that MRPT's own archives
// (CSampleBasedMap's serialisation) and this code read and write the same bytes:
//   uint8 0x80 | n, n bytes of class name (kMapFileClass), uint8 payload version, the payload,
//   uint8 0x88 (MRPT's end-of-object flag).
// The payload's layouts (version 4 written, 0 to 4 read) are described in map_file.cpp.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "samplemap/io/file_reader.h"
#include "samplemap/learning/learn.h"
#include "samplemap/learning/learning_options.h"
#include "samplemap/localisation/scan_likelihood.h"

namespace samplemap {

/// What a map's points were learned from.
struct InputFingerprint {
    std::string name;           ///< the log's file name, or what inserted the scans
    std::uint64_t samples = 0;  ///< samples in the data the map was learned from
    bool operator==(const InputFingerprint& other) const {
        return name == other.name && samples == other.samples;
    }
};

/// Everything a map file holds.
struct StoredMap {
    std::vector<Eigen::Vector2d> points;
    /// As given (recorded_learning_options()): enough to learn the same map again.
    LearningOptions learning;
    InputFingerprint input;
    MapLikelihoodOptions likelihood;
    /// Without timings; report.samples is input.samples; report.free_space when learned.
    LearningReport report;
};

/// The class name the file's object carries: CSampleBasedMap's, which MRPT's archives look up.
inline constexpr std::string_view kMapFileClass = "samplemap::mrpt_adapter::CSampleBasedMap";
/// The payload version written; older ones are read.
inline constexpr std::uint8_t kMapPayloadVersion = 4;

/// A defect in a payload, as one line without the file's name ("truncated", "option sigma: …").
class MapPayloadError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

/// The payload of `map` in version kMapPayloadVersion.
std::string encode_map_payload(const StoredMap& map);

/// Reads up to `n` bytes into `out` and returns how many it read (fewer only at the end).
using PayloadSource = std::function<std::size_t(void* out, std::size_t n)>;

/// Decodes a payload of `version` from `source`, reading exactly its bytes. Throws
/// MapPayloadError for a newer version, a cut payload, counts the data cannot back, and
/// options outside the limits rawlog-reducer's flags and the .ini's keys have. Memory grows
/// with the data read, never with a count the payload claims.
StoredMap decode_map_payload(const PayloadSource& source, std::uint8_t version);

/// The file's bytes: gzip of the framed payload.
std::string map_file_bytes(const StoredMap& map);

/// True when `bytes` (gunzipped) start like a map file, so a caller that has read a file once
/// can tell maps from logs.
bool is_map_file_data(std::string_view bytes);

/// True when parse_map_file() is the reader for a file: its bytes (gunzipped) start like a
/// map file, or its name ends in ".samplemap", so that a damaged map is named as one rather
/// than as a log or point file of an unknown format.
bool is_map_file(std::string_view bytes, const std::string& path);

/// The map of a file's bytes (gunzipped), read by the caller; `path` names it in errors.
/// Throws InputError, one line: "PATH: not a .samplemap file …" or "PATH: corrupt .samplemap:
/// what" (an unknown class name, a cut or damaged payload, a point beyond kMaxCoordinate).
StoredMap parse_map_file(const std::string& bytes, const std::string& path);

/// parse_map_file() of the file at `path` (gzipped or not, within `max_input_bytes`).
StoredMap read_map_file(const std::string& path,
                        std::size_t max_input_bytes = kDefaultMaxInputBytes);

/// Writes map_file_bytes() to a temporary file beside `path`, then renames it into place.
/// Throws OutputError naming the file.
void write_map_file(const std::string& path, const StoredMap& map);

}  // namespace samplemap
