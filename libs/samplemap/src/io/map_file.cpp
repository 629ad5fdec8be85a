// The .samplemap payload, little-endian, strings as uint32 length + bytes:
//   version 4: as version 3, then the free space: uint8 0 (none) or 1, and then double
//              resolution, origin x, origin y; int32 first cell x, y; int32 cells x, y (at most
//              2^28 cells); double occupied radius; the tiles' words (FreeSpace::Tiles): w ×
//              uint64 all free, w × uint64 mixed (w = ⌈tiles / 64⌉), one uint64 mask per mixed
//              tile.
//   version 3 (read only): uint64 k, k × (double x, double y);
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
#include "samplemap/io/map_file.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>

#include "io/gzip.h"
#include "io/output_files.h"
#include "io/scan_checks.h"
#include "samplemap/io/input_error.h"
#include "samplemap/optimisers/optimise.h"
#include "samplemap/reducers/reduce.h"

namespace samplemap {
namespace {

constexpr std::uint32_t kMaxTextBytes = 1u << 16;  // names, paths, option values
constexpr std::uint64_t kMaxPoints = std::uint64_t{1} << 32;
constexpr std::uint32_t kMaxListEntries = 256;  // options, optimiser stages
constexpr std::uint8_t kEndOfObject = 0x88;     // MRPT's SERIALIZATION_END_FLAG

class Writer {
  public:
    template <class T>
    Writer& operator<<(T value) {
        char bytes[sizeof(T)];
        std::memcpy(bytes, &value, sizeof(T));  // little-endian, as every platform MRPT runs on
        out_.append(bytes, sizeof(T));
        return *this;
    }
    Writer& operator<<(const std::string& text) {
        *this << static_cast<std::uint32_t>(text.size());
        out_ += text;
        return *this;
    }
    std::string take() { return std::move(out_); }

  private:
    std::string out_;
};

/// Reads exactly what is asked for or throws "truncated".
class Reader {
  public:
    explicit Reader(const PayloadSource& source) : source_(source) {}

    void bytes(void* out, std::size_t n) {
        std::size_t done = 0;
        while (done < n) {
            const std::size_t got = source_(static_cast<char*>(out) + done, n - done);
            if (got == 0) throw MapPayloadError("truncated");
            done += got;
        }
    }
    template <class T>
    T value() {
        T v;
        bytes(&v, sizeof v);
        return v;
    }
    double finite(const char* what) {
        const double v = value<double>();
        if (!std::isfinite(v)) throw MapPayloadError(std::string(what) + " is not a finite number");
        return v;
    }
    std::string text(const char* what) {
        const auto n = value<std::uint32_t>();
        if (n > kMaxTextBytes)
            throw MapPayloadError(std::string(what) + " claims " + std::to_string(n) + " bytes");
        std::string s(n, '\0');
        bytes(s.data(), n);
        return s;
    }

  private:
    const PayloadSource& source_;
};

Optimiser read_optimiser(Reader& r) {
    const std::string name = r.text("optimiser");
    const auto o = parse_optimiser(name);
    if (!o) throw MapPayloadError("unknown optimiser " + quoted_excerpt(name));
    return *o;
}

/// The options of a file before any key is read: a file without fuzzy_rule was written before
/// the key existed, when fuzzy k-means stopped each independent part on its own; one without
/// free_space before maps had a free space. (Every writer since writes every recorded key.)
LearningOptions options_before_the_keys() {
    LearningOptions l;
    l.fuzzy_rule = FuzzyRule::PerPart;
    l.free_space = false;
    return l;
}

/// Versions 0 and 1 wrote the learning options as fixed binary fields.
LearningOptions read_binary_learning_options(Reader& r) {
    LearningOptions l = options_before_the_keys();
    l.sigma = r.finite("sigma");
    const std::string reducer = r.text("reducer");
    if (reducer == "none") {
        l.reducer.reset();
    } else {
        l.reducer = parse_reduce_method(reducer);
        if (!l.reducer) throw MapPayloadError("unknown reducer " + quoted_excerpt(reducer));
    }
    l.resolution = r.finite("resolution");
    const double ox = r.finite("origin"), oy = r.finite("origin");
    l.origin = {ox, oy};
    l.radius = r.finite("radius");
    l.threshold = r.finite("threshold");
    l.size = r.text("size");
    const auto m = r.value<std::uint32_t>();
    if (m > 64) throw MapPayloadError("claims " + std::to_string(m) + " optimisers");
    for (std::uint32_t i = 0; i < m; ++i)
        l.optimisers.push_back(read_optimiser(r));
    l.epsilon = r.finite("epsilon");
    l.seed = r.value<std::uint64_t>();
    l.max_range = r.finite("max_range");
    r.value<std::int32_t>();  // threads: results never depended on it
    return l;
}

LearningOptions read_learning_options(Reader& r) {
    LearningOptions l = options_before_the_keys();
    const auto m = r.value<std::uint32_t>();
    if (m > kMaxListEntries) throw MapPayloadError("claims " + std::to_string(m) + " options");
    std::vector<std::pair<std::string, std::string>> texts;
    for (std::uint32_t i = 0; i < m; ++i) {
        std::string key = r.text("option key");
        texts.emplace_back(std::move(key), r.text("option value"));
    }
    try {
        set_learning_options(l, texts);
    } catch (const OptionError& e) {
        throw MapPayloadError(std::string("option ") + e.what());
    }
    return l;
}

MapLikelihoodOptions read_likelihood_options(Reader& r) {
    MapLikelihoodOptions likelihood;
    likelihood.mixture.sigma = r.finite("likelihood sigma");
    likelihood.mixture.cutoff = r.finite("likelihood cutoff");
    likelihood.mixture.outlier_weight = r.finite("outlier weight");
    likelihood.decimation = r.value<std::uint32_t>();
    likelihood.mixture.lattice_step = r.finite("lattice step");
    return likelihood;
}

void write_free_space(Writer& out, const std::optional<FreeSpace>& free_space) {
    out << static_cast<std::uint8_t>(free_space ? 1 : 0);
    if (!free_space) return;
    const FreeSpace& f = *free_space;
    out << f.frame().resolution << f.frame().origin.x() << f.frame().origin.y()
        << static_cast<std::int32_t>(f.first_cell().x())
        << static_cast<std::int32_t>(f.first_cell().y()) << static_cast<std::int32_t>(f.cells().x())
        << static_cast<std::int32_t>(f.cells().y()) << f.occupied_radius();
    for (const auto* words : {&f.tiles().all_free, &f.tiles().mixed, &f.tiles().masks})
        for (const std::uint64_t w : *words)
            out << w;
}

std::optional<FreeSpace> read_free_space(Reader& r) {
    const auto present = r.value<std::uint8_t>();
    if (present > 1) throw MapPayloadError("free space flag " + std::to_string(present));
    if (present == 0) return std::nullopt;
    GridFrame frame;
    frame.resolution = r.finite("free space resolution");
    const double ox = r.finite("free space origin"), oy = r.finite("free space origin");
    frame.origin = {ox, oy};
    Eigen::Vector2i first, cells;
    first.x() = r.value<std::int32_t>();
    first.y() = r.value<std::int32_t>();
    cells.x() = r.value<std::int32_t>();
    cells.y() = r.value<std::int32_t>();
    const double radius = r.finite("free space occupied radius");
    // The size bounds the words before any is read; they still arrive one by one.
    if (cells.x() < 0 || cells.y() < 0 ||
        static_cast<double>(cells.x()) * cells.y() > static_cast<double>(FreeSpace::kMaxCells))
        throw MapPayloadError("free space claims " + std::to_string(cells.x()) + " x " +
                              std::to_string(cells.y()) + " cells (at most 2^28)");
    const std::uint64_t side = FreeSpace::kTileSide;
    const std::uint64_t tiles = ((static_cast<std::uint64_t>(cells.x()) + side - 1) / side) *
                                ((static_cast<std::uint64_t>(cells.y()) + side - 1) / side);
    FreeSpace::Tiles t;
    for (std::uint64_t i = 0; i < (tiles + 63) / 64; ++i)
        t.all_free.push_back(r.value<std::uint64_t>());
    std::uint64_t mixed = 0;
    for (std::uint64_t i = 0; i < (tiles + 63) / 64; ++i) {
        t.mixed.push_back(r.value<std::uint64_t>());
        for (std::uint64_t bits = t.mixed.back(); bits; bits &= bits - 1)
            ++mixed;
    }
    if (mixed > tiles) throw MapPayloadError("free space claims more mixed tiles than tiles");
    for (std::uint64_t i = 0; i < mixed; ++i)
        t.masks.push_back(r.value<std::uint64_t>());
    try {
        return FreeSpace::from_tiles(frame, first, cells, std::move(t), radius);
    } catch (const std::invalid_argument& e) {
        throw MapPayloadError(e.what());
    }
}

LearningReport read_report(Reader& r, std::uint8_t version, std::uint64_t samples) {
    LearningReport report;
    report.samples = samples;
    report.parameter = r.finite("report parameter");
    report.reducer_runs = r.value<std::int32_t>();
    const auto stages = r.value<std::uint32_t>();
    if (stages > kMaxListEntries)
        throw MapPayloadError("claims " + std::to_string(stages) + " optimiser stages");
    for (std::uint32_t i = 0; i < stages; ++i) {
        OptimiserStage stage;
        stage.optimiser = read_optimiser(r);
        if (version >= 3) {
            stage.iterations = r.value<std::uint64_t>();
        } else {
            const auto iterations = r.value<std::int32_t>();
            if (iterations < 0)
                throw MapPayloadError("claims " + std::to_string(iterations) + " iterations");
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

std::string encode_map_payload(const StoredMap& map) {
    Writer out;
    out << static_cast<std::uint64_t>(map.points.size());
    for (const Eigen::Vector2d& x : map.points)
        out << x.x() << x.y();
    const auto options = recorded_learning_options(map.learning);
    out << static_cast<std::uint32_t>(options.size());
    for (const auto& [key, text] : options)
        out << key << text;
    out << map.input.name << map.input.samples;
    const MapLikelihoodOptions& m = map.likelihood;
    out << m.mixture.sigma << m.mixture.cutoff << m.mixture.outlier_weight
        << static_cast<std::uint32_t>(m.decimation) << m.mixture.lattice_step;
    const LearningReport& r = map.report;
    out << r.parameter << static_cast<std::int32_t>(r.reducer_runs)
        << static_cast<std::uint32_t>(r.stages.size());
    for (const OptimiserStage& stage : r.stages)
        out << std::string(optimiser_name(stage.optimiser)) << stage.iterations
            << stage.log_likelihood_before << stage.log_likelihood_after;
    out << r.log_likelihood << r.squared_error;
    write_free_space(out, r.free_space);
    return out.take();
}

StoredMap decode_map_payload(const PayloadSource& source, std::uint8_t version) {
    if (version > kMapPayloadVersion)
        throw MapPayloadError("archive version " + std::to_string(version) +
                              " is newer than this library reads (" +
                              std::to_string(kMapPayloadVersion) + ")");
    Reader r(source);
    StoredMap map;
    const auto k = r.value<std::uint64_t>();
    if (k >= kMaxPoints) throw MapPayloadError("claims " + std::to_string(k) + " points");
    // Grow as the data arrives, so a count the data cannot back is an error, not a huge
    // allocation.
    for (std::uint64_t i = 0; i < k; ++i) {
        const auto x = r.value<double>(), y = r.value<double>();
        if (const std::string problem = point_problem(x, y); !problem.empty())
            throw MapPayloadError("point " + std::to_string(i + 1) + " " + problem);
        map.points.emplace_back(x, y);
    }
    map.learning = version >= 2 ? read_learning_options(r) : read_binary_learning_options(r);
    map.input.name = r.text("input name");
    map.input.samples = r.value<std::uint64_t>();
    // Version 0 maps get today's likelihood defaults.
    if (version >= 1) map.likelihood = read_likelihood_options(r);
    if (version >= 2) map.report = read_report(r, version, map.input.samples);
    if (version >= 4) map.report.free_space = read_free_space(r);
    // The same checks as the .ini's: a file must not smuggle in what a user could not set.
    try {
        validate(map.learning);
    } catch (const OptionError& e) {
        throw MapPayloadError(std::string("option ") + e.what());
    }
    if (const std::string problem = map.likelihood.problem(); !problem.empty())
        throw MapPayloadError("option " + problem);
    return map;
}

std::string map_file_bytes(const StoredMap& map) {
    std::string framed(1, static_cast<char>(0x80 | kMapFileClass.size()));
    framed += kMapFileClass;
    framed += static_cast<char>(kMapPayloadVersion);
    framed += encode_map_payload(map);
    framed += static_cast<char>(kEndOfObject);
    return gzip_compress(framed);
}

bool is_map_file_data(std::string_view bytes) {
    return bytes.size() > kMapFileClass.size() &&
           static_cast<unsigned char>(bytes[0]) == (0x80 | kMapFileClass.size()) &&
           bytes.substr(1, kMapFileClass.size()) == kMapFileClass;
}

bool is_map_file(std::string_view bytes, const std::string& path) {
    return is_map_file_data(bytes) || std::filesystem::path(path).extension() == ".samplemap";
}

StoredMap parse_map_file(const std::string& bytes, const std::string& path) {
    if (!is_map_file_data(bytes)) {
        // MRPT's framing starts with 0x80 | the class name's length: a damaged name, or
        // another class's object.
        const auto head = bytes.empty() ? 0u : static_cast<unsigned char>(bytes[0]);
        if (head & 0x80u)
            throw InputError::at(path, "corrupt .samplemap: unknown class " +
                                           quoted_excerpt(bytes.substr(1, head & 0x7fu)) +
                                           " (expected " + std::string(kMapFileClass) + ")");
        throw InputError::at(path, "not a .samplemap file (no CSampleBasedMap archive)");
    }
    std::size_t at = 1 + kMapFileClass.size();
    const PayloadSource source = [&](void* out, std::size_t n) {
        const std::size_t got = std::min(n, bytes.size() - at);
        std::memcpy(out, bytes.data() + at, got);
        at += got;
        return got;
    };
    try {
        std::uint8_t version = 0;
        if (source(&version, 1) == 0) throw MapPayloadError("truncated");
        StoredMap map = decode_map_payload(source, version);
        std::uint8_t end = 0;
        if (source(&end, 1) == 0) throw MapPayloadError("truncated");
        if (end != kEndOfObject)
            throw MapPayloadError("no end-of-object flag after the map, at byte " +
                                  std::to_string(at - 1));
        if (at != bytes.size())
            throw MapPayloadError(std::to_string(bytes.size() - at) +
                                  " bytes follow the map that ends at byte " + std::to_string(at));
        return map;
    } catch (const MapPayloadError& e) {
        throw InputError::at(path, std::string("corrupt .samplemap: ") + e.what());
    }
}

StoredMap read_map_file(const std::string& path, std::size_t max_input_bytes) {
    return parse_map_file(read_input_file(path, max_input_bytes), path);
}

void write_map_file(const std::string& path, const StoredMap& map) {
    write_files_atomically({{path, map_file_bytes(map)}});
}

}  // namespace samplemap
