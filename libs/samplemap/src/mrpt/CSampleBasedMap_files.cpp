// CSampleBasedMap's serialization and its .samplemap files. The payload's codec and the file
// are the core's (samplemap/io/map_file.h); here MRPT's archive carries that same payload, so
// an MRPT archive of the map and a .samplemap file hold the same bytes.
#include <mrpt/io/CMemoryStream.h>
#include <mrpt/rtti/CObject.h>
#include <mrpt/serialization/CArchive.h>

#include "samplemap/io/file_reader.h"
#include "samplemap/io/map_file.h"
#include "samplemap/mrpt/CSampleBasedMap.h"

IMPLEMENTS_SERIALIZABLE(CSampleBasedMap, CPointsMap, samplemap::mrpt_adapter)

namespace {
// Deserialising needs the class in MRPT's registry as soon as the library is loaded. A static
// initialiser of this file runs after the class's runtime id above; MRPT_INITIALIZER's
// constructor attribute may run before it (it does with clang: the class was never registered).
[[maybe_unused]] const bool kClassRegistered =
    (mrpt::rtti::registerClass(CLASS_ID(samplemap::mrpt_adapter::CSampleBasedMap)), true);
}  // namespace

namespace samplemap::mrpt_adapter {

namespace {

/// A defect in the archive's content. Derived from CExceptionEOF because MRPT's object reader
/// passes that type through unchanged, so the one-line message survives to its caller.
class CorruptArchive : public mrpt::serialization::CExceptionEOF {
  public:
    using CExceptionEOF::CExceptionEOF;
};

}  // namespace

std::uint8_t CSampleBasedMap::serializeGetVersion() const {
    return kMapPayloadVersion;
}

void CSampleBasedMap::serializeTo(mrpt::serialization::CArchive& out) const {
    const std::string payload = encode_map_payload(toStoredMap());
    out.WriteBuffer(payload.data(), payload.size());
}

void CSampleBasedMap::serializeFrom(mrpt::serialization::CArchive& in, std::uint8_t version) {
    const PayloadSource source = [&](void* out, std::size_t n) -> std::size_t {
        try {  // MRPT throws a generic exception when no byte is left
            return in.ReadBuffer(out, n);
        } catch (const std::exception&) {
            return 0;
        }
    };
    try {
        setStoredMap(decode_map_payload(source, version), "an MRPT archive");
    } catch (const MapPayloadError& e) {
        throw CorruptArchive(e.what());
    }
}

samplemap::StoredMap CSampleBasedMap::toStoredMap() const {
    StoredMap map;
    map.points = points();
    map.learning = learningOptions;
    map.input = m_input;
    map.likelihood = likelihoodOptions;
    map.report = m_report;
    return map;
}

void CSampleBasedMap::setStoredMap(StoredMap map, const std::string& source) {
    setPoints(std::move(map.points), std::move(map.input));
    learningOptions = map.learning;
    likelihoodOptions = map.likelihood;
    m_report = std::move(map.report);
    m_loaded = LoadedContent{source, m_points, m_input, m_report};
}

std::string CSampleBasedMap::toFileBytes() const {
    return map_file_bytes(toStoredMap());
}

void CSampleBasedMap::saveToFile(const std::string& path) const {
    write_map_file(path, toStoredMap());
}

bool CSampleBasedMap::isSampleMapData(const std::string& bytes) {
    return is_map_file_data(bytes);
}

void CSampleBasedMap::loadFromData(const std::string& bytes, const std::string& path) {
    // The content only: how MRPT uses the map (genericMapParams) stays as configured. The
    // likelihood options are the file's, as learning's are.
    setStoredMap(parse_map_file(bytes, path), "'" + path + "'");  // unchanged on InputError
    m_insertionNoticeGiven = false;
}

void CSampleBasedMap::loadFromFile(const std::string& path) {
    loadFromData(read_input_file(path), path);  // gunzipped; InputError on failure
}

}  // namespace samplemap::mrpt_adapter
