// CSampleBasedMap's serialization and its .samplemap files: a gzipped MRPT archive of one
// CSampleBasedMap.
//
// Archive layout, little-endian, strings as uint32 length + bytes:
//   version 3: uint64 k, k × (double x, double y);
//              learning options: uint32 m, m × (string key, string value), the recorded keys of
//              samplemap::learning_option_keys() in their text form;
//              input: string name, uint64 samples;
//              likelihood: double σ, cutoff, outlier_weight; uint32 decimation; double
//              lattice_step;
//              report: double parameter, int32 reducer runs, uint32 s, s × (string optimiser,
//              uint64 iterations, double log-likelihood before, after); double log-likelihood,
//              squared error. No timings and no thread count, so the same map is the same file.
//   version 2 (read only): as version 3 but int32 iterations, which could not hold simulated
//              annealing's longest runs.
//   version 0 and 1 (read only): k points; double σ; learning: string reducer, double
//              resolution, origin x, origin y, radius, threshold; string size; uint32 m,
//              m × string optimiser; double epsilon; uint64 seed; double max_range; int32
//              threads; input: string name, uint64 samples; version 1 then the likelihood as
//              in version 3.
// Nothing is allocated on a length's word: strings are capped at 64 KiB and points are read
// as they arrive, so a count the data cannot back ends in "truncated". Option values pass the
// same parser and limits as rawlog-reducer's flags and the .ini's keys.
#include <mrpt/io/CMemoryStream.h>
#include <mrpt/rtti/CObject.h>
#include <mrpt/serialization/CArchive.h>

#include <cmath>
#include <cstring>

#include "io/gzip.h"
#include "io/output_files.h"
#include "samplemap/io/file_reader.h"
#include "samplemap/io/input_error.h"
#include "samplemap/mrpt/CSampleBasedMap.h"

IMPLEMENTS_SERIALIZABLE(CSampleBasedMap, CMetricMap, samplemap::mrpt_adapter)

namespace {
// Deserialising needs the class in MRPT's registry as soon as the library is loaded. A static
// initialiser of this file runs after the class's runtime id above; MRPT_INITIALIZER's
// constructor attribute may run before it (it does with clang: the class was never registered).
[[maybe_unused]] const bool kClassRegistered =
    (mrpt::rtti::registerClass(CLASS_ID(samplemap::mrpt_adapter::CSampleBasedMap)), true);
}  // namespace

namespace samplemap::mrpt_adapter {

namespace {

constexpr std::uint8_t kArchiveVersion = 3;
constexpr std::uint32_t kMaxTextBytes = 1u << 16;  // names, paths, option values
constexpr std::uint64_t kMaxPoints = std::uint64_t{1} << 32;
constexpr std::uint32_t kMaxListEntries = 256;  // options, optimiser stages

/// A defect in the archive's content. Derived from CExceptionEOF because MRPT's object reader
/// passes that type through unchanged, so the one-line message survives to loadFromFile().
class CorruptArchive : public mrpt::serialization::CExceptionEOF {
  public:
    using CExceptionEOF::CExceptionEOF;
};

/// Reads exactly what was asked for or throws: MRPT's ReadBuffer accepts short reads.
class Reader {
  public:
    explicit Reader(mrpt::serialization::CArchive& in) : in_(in) {}

    void bytes(void* out, std::size_t n) {
        std::size_t done = 0;
        while (done < n) {
            std::size_t got = 0;
            try {  // MRPT throws a generic exception when no byte is left
                got = in_.ReadBuffer(static_cast<char*>(out) + done, n - done);
            } catch (const std::exception&) {
            }
            if (got == 0) throw CorruptArchive("truncated");
            done += got;
        }
    }
    template <class T>
    T value() {
        T v;
        bytes(&v, sizeof v);  // MRPT archives are little-endian, as every platform it runs on
        return v;
    }
    double finite(const char* what) {
        const double v = value<double>();
        if (!std::isfinite(v)) throw CorruptArchive(std::string(what) + " is not a finite number");
        return v;
    }
    std::string text(const char* what) {
        const auto n = value<std::uint32_t>();
        if (n > kMaxTextBytes)
            throw CorruptArchive(std::string(what) + " claims " + std::to_string(n) + " bytes");
        std::string s(n, '\0');
        bytes(s.data(), n);
        return s;
    }

  private:
    mrpt::serialization::CArchive& in_;
};

}  // namespace

std::uint8_t CSampleBasedMap::serializeGetVersion() const {
    return kArchiveVersion;
}

void CSampleBasedMap::serializeTo(mrpt::serialization::CArchive& out) const {
    const std::vector<Eigen::Vector2d>& p = points();
    out << static_cast<std::uint64_t>(p.size());
    for (const Eigen::Vector2d& x : p)
        out << x.x() << x.y();
    const auto options = recorded_learning_options(learningOptions);
    out << static_cast<std::uint32_t>(options.size());
    for (const auto& [key, text] : options)
        out << key << text;
    out << m_input.name << m_input.samples;
    const TLikelihoodOptions& m = likelihoodOptions;
    out << m.mixture.sigma << m.mixture.cutoff << m.mixture.outlier_weight
        << static_cast<std::uint32_t>(m.decimation) << m.mixture.lattice_step;
    const LearningReport& r = m_report;
    out << r.parameter << static_cast<std::int32_t>(r.reducer_runs)
        << static_cast<std::uint32_t>(r.stages.size());
    for (const OptimiserStage& stage : r.stages)
        out << std::string(optimiser_name(stage.optimiser)) << stage.iterations
            << stage.log_likelihood_before << stage.log_likelihood_after;
    out << r.log_likelihood << r.squared_error;
}

namespace {

/// Versions 0 and 1 wrote the learning options as fixed binary fields.
LearningOptions read_binary_learning_options(Reader& r) {
    LearningOptions l;
    l.sigma = r.finite("sigma");
    const std::string reducer = r.text("reducer");
    if (reducer == "none") {
        l.reducer.reset();
    } else {
        l.reducer = parse_reduce_method(reducer);
        if (!l.reducer) throw CorruptArchive("unknown reducer " + quoted_excerpt(reducer));
    }
    l.resolution = r.finite("resolution");
    const double ox = r.finite("origin"), oy = r.finite("origin");
    l.origin = {ox, oy};
    l.radius = r.finite("radius");
    l.threshold = r.finite("threshold");
    l.size = r.text("size");
    const auto m = r.value<std::uint32_t>();
    if (m > 64) throw CorruptArchive("claims " + std::to_string(m) + " optimisers");
    for (std::uint32_t i = 0; i < m; ++i) {
        const std::string name = r.text("optimiser");
        const auto o = parse_optimiser(name);
        if (!o) throw CorruptArchive("unknown optimiser " + quoted_excerpt(name));
        l.optimisers.push_back(*o);
    }
    l.epsilon = r.finite("epsilon");
    l.seed = r.value<std::uint64_t>();
    l.max_range = r.finite("max_range");
    r.value<std::int32_t>();  // threads: results never depended on it
    return l;
}

LearningOptions read_learning_options(Reader& r) {
    LearningOptions l;
    const auto m = r.value<std::uint32_t>();
    if (m > kMaxListEntries) throw CorruptArchive("claims " + std::to_string(m) + " options");
    std::vector<std::pair<std::string, std::string>> texts;
    for (std::uint32_t i = 0; i < m; ++i) {
        std::string key = r.text("option key");
        texts.emplace_back(std::move(key), r.text("option value"));
    }
    try {
        set_learning_options(l, texts);
    } catch (const OptionError& e) {
        throw CorruptArchive(std::string("option ") + e.what());
    }
    return l;
}

CSampleBasedMap::TLikelihoodOptions read_likelihood_options(Reader& r) {
    CSampleBasedMap::TLikelihoodOptions likelihood;
    likelihood.mixture.sigma = r.finite("likelihood sigma");
    likelihood.mixture.cutoff = r.finite("likelihood cutoff");
    likelihood.mixture.outlier_weight = r.finite("outlier weight");
    likelihood.decimation = r.value<std::uint32_t>();
    likelihood.mixture.lattice_step = r.finite("lattice step");
    return likelihood;
}

LearningReport read_report(Reader& r, std::uint8_t version, std::uint64_t samples) {
    LearningReport report;
    report.samples = samples;
    report.parameter = r.finite("report parameter");
    report.reducer_runs = r.value<std::int32_t>();
    const auto stages = r.value<std::uint32_t>();
    if (stages > kMaxListEntries)
        throw CorruptArchive("claims " + std::to_string(stages) + " optimiser stages");
    for (std::uint32_t i = 0; i < stages; ++i) {
        OptimiserStage stage;
        const std::string name = r.text("optimiser");
        const auto o = parse_optimiser(name);
        if (!o) throw CorruptArchive("unknown optimiser " + quoted_excerpt(name));
        stage.optimiser = *o;
        if (version >= 3) {
            stage.iterations = r.value<std::uint64_t>();
        } else {
            const auto iterations = r.value<std::int32_t>();
            if (iterations < 0)
                throw CorruptArchive("claims " + std::to_string(iterations) + " iterations");
            stage.iterations = static_cast<std::uint64_t>(iterations);
        }
        stage.log_likelihood_before = r.finite("a log-likelihood");
        stage.log_likelihood_after = r.finite("a log-likelihood");
        report.stages.push_back(stage);
    }
    report.log_likelihood = r.finite("the log-likelihood");
    report.squared_error = r.finite("the squared error");
    return report;
}

}  // namespace

void CSampleBasedMap::serializeFrom(mrpt::serialization::CArchive& in, std::uint8_t version) {
    if (version > kArchiveVersion)
        throw CorruptArchive("archive version " + std::to_string(version) +
                             " is newer than this library reads (" +
                             std::to_string(kArchiveVersion) + ")");
    Reader r(in);
    const auto k = r.value<std::uint64_t>();
    if (k >= kMaxPoints) throw CorruptArchive("claims " + std::to_string(k) + " points");
    // Grow as the data arrives, so a count the file cannot back is an error, not a huge
    // allocation.
    std::vector<Eigen::Vector2d> points;
    for (std::uint64_t i = 0; i < k; ++i) {
        const double x = r.finite("a point"), y = r.finite("a point");
        points.emplace_back(x, y);
    }
    const LearningOptions l =
        version >= 2 ? read_learning_options(r) : read_binary_learning_options(r);
    TInputFingerprint input;
    input.name = r.text("input name");
    input.samples = r.value<std::uint64_t>();
    // Version 0 maps get today's likelihood defaults.
    const TLikelihoodOptions likelihood =
        version >= 1 ? read_likelihood_options(r) : TLikelihoodOptions();
    const LearningReport report =
        version >= 2 ? read_report(r, version, input.samples) : LearningReport();
    // The same checks as the .ini's: a file must not smuggle in what a user could not set.
    try {
        validate(l);
    } catch (const OptionError& e) {
        throw CorruptArchive(std::string("option ") + e.what());
    }
    if (const std::string problem = likelihood.problem(); !problem.empty())
        throw CorruptArchive("option " + problem);
    setPoints(std::move(points), std::move(input));
    learningOptions = l;
    likelihoodOptions = likelihood;
    m_report = report;
    m_loaded = LoadedContent{"an MRPT archive", m_points, m_input, m_report};
}

std::string CSampleBasedMap::toFileBytes() const {
    mrpt::io::CMemoryStream buffer;
    mrpt::serialization::archiveFrom(buffer) << *this;
    const auto* data = static_cast<const char*>(buffer.getRawBufferData());
    // In memory: MRPT 2.5's compress_gz_data_block goes through a temporary file named by the
    // second, which concurrent writers share.
    return gzip_compress(std::string(data, data + buffer.getTotalBytesCount()));
}

void CSampleBasedMap::saveToFile(const std::string& path) const {
    write_files_atomically({{path, toFileBytes()}});
}

namespace {

CSampleBasedMap read_archive(const std::string& path, const std::string& bytes) {
    if (!CSampleBasedMap::isSampleMapData(bytes))
        throw InputError::at(path, "not a .samplemap file (no CSampleBasedMap archive)");
    CSampleBasedMap map;
    try {
        mrpt::io::CMemoryStream stream;
        stream.assignMemoryNotOwn(bytes.data(), bytes.size());
        mrpt::serialization::archiveFrom(stream) >> map;
    } catch (const CorruptArchive& e) {
        throw InputError::at(path, std::string("corrupt .samplemap: ") + e.what());
    } catch (const mrpt::serialization::CExceptionEOF&) {
        throw InputError::at(path, "corrupt .samplemap: truncated");
    } catch (const std::exception& e) {
        std::string what = e.what();
        what = what.substr(0, what.find('\n'));
        throw InputError::at(path, "corrupt .samplemap: " + what);
    }
    return map;
}

}  // namespace

bool CSampleBasedMap::isSampleMapData(const std::string& bytes) {
    const std::string name = CSampleBasedMap::className;
    return bytes.size() > name.size() &&
           static_cast<unsigned char>(bytes[0]) == (0x80 | name.size()) &&
           bytes.compare(1, name.size(), name) == 0;
}

void CSampleBasedMap::loadFromData(const std::string& bytes, const std::string& path) {
    const CSampleBasedMap map = read_archive(path, bytes);
    // The content only: how MRPT uses the map (genericMapParams) stays as configured.
    setPoints(map.m_points, map.m_input);
    learningOptions = map.learningOptions;
    likelihoodOptions = map.likelihoodOptions;
    m_report = map.m_report;
    m_loaded = map.m_loaded;
    m_loaded->source = "'" + path + "'";
    m_insertionNoticeGiven = false;
}

void CSampleBasedMap::loadFromFile(const std::string& path) {
    loadFromData(read_input_file(path), path);  // gunzipped; InputError on failure
}

}  // namespace samplemap::mrpt_adapter
