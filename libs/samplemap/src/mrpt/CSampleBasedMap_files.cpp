// CSampleBasedMap's serialization and its .samplemap files: a gzipped MRPT archive of one
// CSampleBasedMap, or (read only) the text layout earlier rawlog-reducer versions wrote.
//
// Archive layout, little-endian, strings as uint32 length + bytes:
//   version 0: uint64 k, k × (double x, double y); double σ;
//              learning: string reducer ("none", "gbs", …), double resolution, origin x, origin y,
//              radius, threshold; string size; uint32 m, m × string optimiser; double epsilon;
//              uint64 seed; double max_range; int32 threads;
//              input: string name, uint64 samples
//   version 1: version 0, then likelihood: double σ, cutoff, outlier_weight; uint32 decimation;
//              double lattice_step
// Nothing is allocated on a length's word: strings are capped at 64 KiB and points are read
// as they arrive, so a count the data cannot back ends in "truncated". Option values get the
// same checks as in an .ini.
#include <mrpt/core/initializer.h>
#include <mrpt/io/CMemoryStream.h>
#include <mrpt/rtti/CObject.h>
#include <mrpt/serialization/CArchive.h>

#include <zlib.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <sstream>

#include "samplemap/io/file_reader.h"
#include "samplemap/io/gzip.h"
#include "samplemap/io/input_error.h"
#include "samplemap/mrpt/CSampleBasedMap.h"
#include "samplemap/io/output_files.h"
#include "samplemap/reducers/size_targeting.h"

IMPLEMENTS_SERIALIZABLE(CSampleBasedMap, CMetricMap, samplemap::mrpt_adapter)

// Deserialising needs the class in MRPT's registry as soon as the library is loaded.
MRPT_INITIALIZER(samplemap_register_classes) {
    mrpt::rtti::registerClass(CLASS_ID(samplemap::mrpt_adapter::CSampleBasedMap));
}

namespace samplemap::mrpt_adapter {

namespace {

constexpr std::uint8_t kArchiveVersion = 1;
constexpr std::uint32_t kMaxTextBytes = 1u << 16;  // names, paths, option values
constexpr std::uint64_t kMaxPoints = std::uint64_t{1} << 32;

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
    out << sigma;
    const TLearningOptions& l = learningOptions;
    out << std::string(l.reducer ? reduce_method_name(*l.reducer) : "none") << l.resolution
        << l.origin.x() << l.origin.y() << l.radius << l.threshold << l.size
        << static_cast<std::uint32_t>(l.optimisers.size());
    for (const Optimiser o : l.optimisers)
        out << std::string(optimiser_name(o));
    out << l.epsilon << l.seed << l.max_range << static_cast<std::int32_t>(l.threads);
    out << m_input.name << m_input.samples;
    const TLikelihoodOptions& m = likelihoodOptions;
    out << m.mixture.sigma << m.mixture.cutoff << m.mixture.outlier_weight
        << static_cast<std::uint32_t>(m.decimation) << m.mixture.lattice_step;
}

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
    const double s = r.finite("sigma");
    TLearningOptions l;
    const std::string reducer = r.text("reducer");
    if (reducer == "none") {
        l.reducer.reset();
    } else {
        l.reducer = parse_reduce_method(reducer);
        if (!l.reducer) throw CorruptArchive("unknown reducer '" + reducer + "'");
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
        if (!o) throw CorruptArchive("unknown optimiser '" + name + "'");
        l.optimisers.push_back(*o);
    }
    l.epsilon = r.finite("epsilon");
    l.seed = r.value<std::uint64_t>();
    l.max_range = r.finite("max_range");
    l.threads = r.value<std::int32_t>();
    TInputFingerprint input;
    input.name = r.text("input name");
    input.samples = r.value<std::uint64_t>();
    TLikelihoodOptions likelihood;  // version 0 maps get today's defaults
    if (version >= 1) {
        likelihood.mixture.sigma = r.finite("likelihood sigma");
        likelihood.mixture.cutoff = r.finite("likelihood cutoff");
        likelihood.mixture.outlier_weight = r.finite("outlier weight");
        likelihood.decimation = r.value<std::uint32_t>();
        likelihood.mixture.lattice_step = r.finite("lattice step");
    }
    // The same checks as the .ini's: a file must not smuggle in what a user could not set.
    for (const std::string& problem : {map_sigma_problem(s), l.problem(), likelihood.problem()})
        if (!problem.empty()) throw CorruptArchive("option " + problem);
    setPoints(std::move(points), std::move(input));
    sigma = s;
    learningOptions = l;
    likelihoodOptions = likelihood;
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

bool starts_with(const std::string& text, const std::string& prefix) {
    return text.compare(0, prefix.size(), prefix) == 0;
}

/// The text .samplemap of earlier rawlog-reducer versions ("format samplemap-text 1").
CSampleBasedMap read_text_layout(const std::string& path, const std::string& text) {
    CSampleBasedMap map;
    CSampleBasedMap::TLearningOptions& l = map.learningOptions;
    CSampleBasedMap::TInputFingerprint input;
    std::vector<Eigen::Vector2d> points;
    std::istringstream lines(text);
    std::string line;
    std::size_t number = 0;
    std::uint64_t expected = 0;
    bool in_points = false, has_format = false;
    const auto fail = [&](const std::string& what) { throw InputError::at(path, number, what); };
    const auto whole = [&](const std::string& value) {
        const bool digits =
            !value.empty() && value.find_first_not_of("0123456789") == std::string::npos;
        errno = 0;
        const unsigned long long v = digits ? std::strtoull(value.c_str(), nullptr, 10) : 0;
        if (!digits || errno == ERANGE) fail("expected a whole number, got '" + value + "'");
        return static_cast<std::uint64_t>(v);
    };
    const auto real = [&](const std::string& value) {
        char* end = nullptr;
        const double v = std::strtod(value.c_str(), &end);
        if (value.empty() || *end != '\0' || !std::isfinite(v))
            fail("expected a number, got '" + value + "'");
        return v;
    };
    while (std::getline(lines, line)) {
        ++number;
        if (line.empty() || line[0] == '#') continue;
        std::istringstream fields(line);
        if (in_points) {
            double x = 0, y = 0;
            if (!(fields >> x >> y) || !std::isfinite(x) || !std::isfinite(y))
                fail("expected a point 'x y scan beam sample'");
            if (points.size() == expected)
                fail("more points than the header's " + std::to_string(expected));
            points.emplace_back(x, y);
            continue;
        }
        std::string key, value;
        fields >> key;
        std::getline(fields >> std::ws, value);
        if (key == "format") {
            if (value != "samplemap-text 1") fail("unknown format '" + value + "'");
            has_format = true;
        } else if (!has_format) {
            fail("not a .samplemap file (no 'format' line first)");
        } else if (key == "source") {
            input.name = value;
        } else if (key == "source_samples") {
            input.samples = whole(value);
        } else if (key == "method") {
            l.reducer = parse_reduce_method(value);
            if (!l.reducer) fail("unknown method '" + value + "'");
        } else if (key == "max_range") {
            l.max_range = real(value);
        } else if (key == "resolution") {
            l.resolution = real(value);
        } else if (key == "radius") {
            l.radius = real(value);
        } else if (key == "threshold") {
            l.threshold = real(value);
        } else if (key == "epsilon") {
            l.epsilon = real(value);
        } else if (key == "sigma") {
            map.sigma = real(value);
        } else if (key == "seed") {
            l.seed = whole(value);
        } else if (key == "target_size") {
            l.size = value;
        } else if (key == "origin") {
            std::istringstream xy(value);
            if (!(xy >> l.origin.x() >> l.origin.y())) fail("expected 'origin x y'");
        } else if (key == "optimise") {
            std::istringstream chain(value);
            for (std::string name; std::getline(chain, name, ',');) {
                const auto o = parse_optimiser(name);
                if (!o) fail("unknown optimiser '" + name + "'");
                l.optimisers.push_back(*o);
            }
        } else if (key == "points") {
            expected = whole(value);
            if (expected > text.size() / 10)  // a point line holds "x y s b i\n" at least
                fail("claims more points than the file holds");
            in_points = true;
        } else {
            fail("unknown header line '" + key + "'");
        }
    }
    if (!in_points) throw InputError::at(path, "no 'points' line: truncated or not a .samplemap");
    if (points.size() != expected)
        throw InputError::at(path, "truncated: " + std::to_string(points.size()) + " of " +
                                       std::to_string(expected) + " points");
    for (const std::string& problem : {CSampleBasedMap::map_sigma_problem(map.sigma), l.problem()})
        if (!problem.empty()) throw InputError::at(path, "option " + problem);
    map.setPoints(std::move(points), input);
    return map;
}

CSampleBasedMap read_archive(const std::string& path, const std::string& bytes) {
    const std::string name = CSampleBasedMap::className;
    if (bytes.size() < 1 + name.size() ||
        static_cast<unsigned char>(bytes[0]) != (0x80 | name.size()) ||
        bytes.compare(1, name.size(), name) != 0)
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

bool CSampleBasedMap::isSampleMapFile(const std::string& path) {
    gzFile file = gzopen(path.c_str(), "rb");  // reads plain files too
    if (!file) return false;
    char head[128];
    const int n = gzread(file, head, sizeof head);
    gzclose(file);
    if (n <= 0) return false;
    const std::string bytes(head, static_cast<std::size_t>(n));
    const std::string name = CSampleBasedMap::className;
    return starts_with(bytes, "format samplemap-text") || starts_with(bytes, "# samplemap") ||
           (bytes.size() > name.size() &&
            static_cast<unsigned char>(bytes[0]) == (0x80 | name.size()) &&
            bytes.compare(1, name.size(), name) == 0);
}

void CSampleBasedMap::loadFromFile(const std::string& path) {
    const std::string bytes = read_input_file(path);  // gunzipped; InputError on failure
    const CSampleBasedMap map = starts_with(bytes, "#") || starts_with(bytes, "format ")
                                    ? read_text_layout(path, bytes)
                                    : read_archive(path, bytes);
    // The content only: how MRPT uses the map (genericMapParams) stays as configured.
    sigma = map.sigma;
    learningOptions = map.learningOptions;
    likelihoodOptions = map.likelihoodOptions;
    setPoints(map.m_points, map.m_input);
}

}  // namespace samplemap::mrpt_adapter
