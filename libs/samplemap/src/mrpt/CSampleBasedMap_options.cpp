// CSampleBasedMap's .ini sections: reading them strictly (unknown keys and malformed values are
// errors, named by section and key), writing them back, and the map definition MRPT's factory
// uses to create the map from `[MetricMap] CSampleBasedMap_count=1`.
#include <mrpt/config/CConfigFileBase.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

#include "samplemap/mrpt/CSampleBasedMap.h"
#include "samplemap/io/number_text.h"
#include "samplemap/reducers/size_targeting.h"

namespace samplemap::mrpt_adapter {

namespace {

std::string lower(std::string text) {
    std::transform(text.begin(), text.end(), text.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return text;
}

/// One section of an .ini, read by string and parsed here, so that "0.o5" is an error and not
/// the 0 that atof would make of it.
class Section {
  public:
    Section(const mrpt::config::CConfigFileBase& source, std::string name,
            std::vector<std::string> known)
        : source_(source), name_(std::move(name)) {
        std::vector<std::string> keys;
        source.getAllKeys(name_, keys);
        for (const std::string& key : keys) {
            const bool is_known =
                std::any_of(known.begin(), known.end(),
                            [&](const std::string& k) { return lower(k) == lower(key); });
            if (!is_known) {
                std::string list;
                for (const std::string& k : known)
                    list += (list.empty() ? "" : ", ") + k;
                fail(key, "unknown key (this section knows: " + list + ")");
            }
        }
    }

    std::optional<std::string> text(const std::string& key) const {
        if (!source_.keyExists(name_, key)) return std::nullopt;
        return source_.read_string(name_, key, "");
    }

    double number(const std::string& key, double fallback) const {
        const auto value = text(key);
        if (!value) return fallback;
        char* end = nullptr;
        const double v = std::strtod(value->c_str(), &end);
        if (value->empty() || *end != '\0' || !std::isfinite(v))
            fail(key, "expected a number, got '" + *value + "'");
        return v;
    }

    std::uint64_t whole(const std::string& key, std::uint64_t fallback) const {
        const auto value = text(key);
        if (!value) return fallback;
        const bool digits =
            !value->empty() &&
            std::all_of(value->begin(), value->end(), [](char c) { return c >= '0' && c <= '9'; });
        errno = 0;
        const unsigned long long v = digits ? std::strtoull(value->c_str(), nullptr, 10) : 0;
        if (!digits || errno == ERANGE)
            fail(key, "expected a whole number from 0 to 2^64 - 1, got '" + *value + "'");
        return v;
    }

    /// Throws for `problem` ("key: what"), as the options' own checks report it.
    void check(const std::string& problem) const {
        if (!problem.empty()) throw std::invalid_argument("section " + name_ + ", key " + problem);
    }

    [[noreturn]] void fail(const std::string& key, const std::string& what) const {
        // No brackets: MRPT's exception report takes "[...]" for a source location.
        throw std::invalid_argument("section " + name_ + ", key " + key + ": " + what);
    }

  private:
    const mrpt::config::CConfigFileBase& source_;
    std::string name_;
};

std::vector<std::string> words(const std::string& text) {
    std::string spaced = text;
    std::replace(spaced.begin(), spaced.end(), ',', ' ');
    std::istringstream stream(spaced);
    std::vector<std::string> out;
    for (std::string word; stream >> word;)
        out.push_back(word);
    return out;
}

}  // namespace

void CSampleBasedMap::TLearningOptions::loadFromConfigFile(
    const mrpt::config::CConfigFileBase& source, const std::string& name) {
    const Section s(source, name,
                    {"reducer", "resolution", "origin", "radius", "threshold", "size", "optimisers",
                     "epsilon", "seed", "max_range", "threads"});
    if (const auto text = s.text("reducer")) {
        if (lower(*text) == "none") {
            reducer.reset();
        } else {
            reducer = parse_reduce_method(lower(*text));
            if (!reducer)
                s.fail("reducer", "expected none, gbs, ogs, ic or fps, got '" + *text + "'");
        }
    }
    resolution = s.number("resolution", resolution);
    if (const auto text = s.text("origin")) {
        const std::vector<std::string> xy = words(*text);
        if (xy.size() != 2) s.fail("origin", "expected two numbers 'x y'");
        char* end_x = nullptr;
        char* end_y = nullptr;
        origin = {std::strtod(xy[0].c_str(), &end_x), std::strtod(xy[1].c_str(), &end_y)};
        if (*end_x != '\0' || *end_y != '\0' || !origin.allFinite())
            s.fail("origin", "expected two numbers 'x y', got '" + *text + "'");
    }
    radius = s.number("radius", radius);
    threshold = s.number("threshold", threshold);
    if (const auto text = s.text("size")) size = *text;
    if (const auto text = s.text("optimisers")) {
        optimisers.clear();
        for (const std::string& word : words(*text)) {
            const auto optimiser = parse_optimiser(lower(word));
            if (!optimiser)
                s.fail("optimisers", "unknown optimiser '" + word + "' (kmeans, fuzzy, sa)");
            optimisers.push_back(*optimiser);
        }
    }
    epsilon = s.number("epsilon", epsilon);
    seed = s.whole("seed", seed);
    max_range = s.number("max_range", max_range);
    threads = static_cast<int>(std::min<std::uint64_t>(s.whole("threads", threads), 1u << 30));
    s.check(problem());
}

std::string CSampleBasedMap::TLearningOptions::problem() const {
    const auto between = [](double v, double lo, double hi) { return v >= lo && v <= hi; };
    if (!between(resolution, 1e-4, 1e4)) return "resolution: must lie between 0.0001 and 10000 m";
    if (!origin.allFinite()) return "origin: must be finite";
    if (!between(radius, 1e-4, 1e4)) return "radius: must lie between 0.0001 and 10000 m";
    if (!between(threshold, 0, 1)) return "threshold: must lie between 0 and 1";
    if (!size.empty() && !parse_map_size(size, 1))
        return "size: expected a count or a percentage such as 5%, got '" + size + "'";
    if (reducer == ReduceMethod::FarthestPoint && size.empty())
        return "size: reducer fps needs a size";
    if (optimisers.size() > 64) return "optimisers: more than 64";
    if (!between(epsilon, 0, 1e3)) return "epsilon: must lie between 0 and 1000 m";
    if (!between(max_range, 1e-3, 1e4)) return "max_range: must lie between 0.001 and 10000 m";
    if (!(threads >= 0 && threads <= 4096)) return "threads: must lie between 0 and 4096";
    return "";
}

void CSampleBasedMap::TLearningOptions::saveToConfigFile(mrpt::config::CConfigFileBase& target,
                                                         const std::string& section) const {
    target.write(section, "reducer", reducer ? reduce_method_name(*reducer) : "none");
    target.write(section, "resolution", round_trip_decimal(resolution));
    target.write(section, "origin",
                 round_trip_decimal(origin.x()) + " " + round_trip_decimal(origin.y()));
    target.write(section, "radius", round_trip_decimal(radius));
    target.write(section, "threshold", round_trip_decimal(threshold));
    target.write(section, "size", size);
    std::string chain;
    for (const Optimiser o : optimisers)
        chain += (chain.empty() ? "" : ",") + std::string(optimiser_name(o));
    target.write(section, "optimisers", chain);
    target.write(section, "epsilon", round_trip_decimal(epsilon));
    target.write(section, "seed", std::to_string(seed));
    target.write(section, "max_range", round_trip_decimal(max_range));
    target.write(section, "threads", std::to_string(threads));
}

std::string CSampleBasedMap::TLearningOptions::describe() const {
    std::string out = reducer ? reduce_method_name(*reducer) : "none";
    const bool gridded =
        reducer == ReduceMethod::GridSampling || reducer == ReduceMethod::OccupancyGridSampling;
    if (gridded && size.empty()) out += " resolution=" + round_trip_decimal(resolution);
    if (gridded && !origin.isZero())
        out += " origin=" + round_trip_decimal(origin.x()) + "," + round_trip_decimal(origin.y());
    if (reducer == ReduceMethod::OccupancyGridSampling)
        out += " threshold=" + round_trip_decimal(threshold);
    if (reducer == ReduceMethod::IncrementalClustering && size.empty())
        out += " radius=" + round_trip_decimal(radius);
    if (reducer && !size.empty()) out += " size=" + size;
    if (reducer && !gridded) out += " seed=" + std::to_string(seed);
    out += " max_range=" + round_trip_decimal(max_range);
    for (const Optimiser o : optimisers) {
        out += std::string(" > ") + optimiser_name(o);
        if (o == Optimiser::Fuzzy) out += " epsilon=" + round_trip_decimal(epsilon);
        if (o == Optimiser::Annealing) out += " seed=" + std::to_string(seed);
    }
    return out;
}

bool CSampleBasedMap::TLearningOptions::operator==(const TLearningOptions& o) const {
    return reducer == o.reducer && resolution == o.resolution && origin == o.origin &&
           radius == o.radius && threshold == o.threshold && size == o.size &&
           optimisers == o.optimisers && epsilon == o.epsilon && seed == o.seed &&
           max_range == o.max_range && threads == o.threads;
}

void CSampleBasedMap::TLikelihoodOptions::loadFromConfigFile(
    const mrpt::config::CConfigFileBase& source, const std::string& name) {
    const Section s(source, name,
                    {"sigma", "cutoff", "outlier_weight", "decimation", "lattice_step"});
    mixture.sigma = s.number("sigma", mixture.sigma);
    mixture.cutoff = s.number("cutoff", mixture.cutoff);
    mixture.outlier_weight = s.number("outlier_weight", mixture.outlier_weight);
    decimation =
        static_cast<unsigned>(std::min<std::uint64_t>(s.whole("decimation", decimation), 1u << 30));
    mixture.lattice_step = s.number("lattice_step", mixture.lattice_step);
    s.check(problem());
}

std::string CSampleBasedMap::TLikelihoodOptions::problem() const {
    if (decimation < 1 || decimation > 100000) return "decimation: must lie between 1 and 100000";
    return mixture.problem();
}

void CSampleBasedMap::TLikelihoodOptions::saveToConfigFile(mrpt::config::CConfigFileBase& target,
                                                           const std::string& section) const {
    target.write(section, "sigma", round_trip_decimal(mixture.sigma));
    target.write(section, "cutoff", round_trip_decimal(mixture.cutoff));
    target.write(section, "outlier_weight", round_trip_decimal(mixture.outlier_weight));
    target.write(section, "decimation", std::to_string(decimation));
    target.write(section, "lattice_step", round_trip_decimal(mixture.lattice_step));
}

bool CSampleBasedMap::TLikelihoodOptions::operator==(const TLikelihoodOptions& o) const {
    return mixture.sigma == o.mixture.sigma && mixture.cutoff == o.mixture.cutoff &&
           mixture.outlier_weight == o.mixture.outlier_weight &&
           mixture.lattice_step == o.mixture.lattice_step && decimation == o.decimation;
}

// --- the map definition: what `[MetricMap] CSampleBasedMap_count=N` creates -------------------

MAP_DEFINITION_REGISTER("CSampleBasedMap,samplemap::mrpt_adapter::CSampleBasedMap",
                        samplemap::mrpt_adapter::CSampleBasedMap)

CSampleBasedMap::TMapDefinition::TMapDefinition() = default;

void CSampleBasedMap::TMapDefinition::loadFromConfigFile_map_specific(
    const mrpt::config::CConfigFileBase& source, const std::string& prefix) {
    // MRPT has already read its generic keys from _creationOpts; they are known here too.
    const Section creation(source, prefix + "_creationOpts",
                           {"sigma", "file", "enableSaveAs3DObject", "enableObservationLikelihood",
                            "enableObservationInsertion"});
    sigma = creation.number("sigma", sigma);
    creation.check(map_sigma_problem(sigma));
    file = creation.text("file").value_or("");
    learningOpts.loadFromConfigFile(source, prefix + "_learningOpts");
    likelihoodOpts.loadFromConfigFile(source, prefix + "_likelihoodOpts");
    if (!file.empty()) {  // the file's σ and pipeline made its points; others cannot apply
        std::vector<std::string> keys;
        source.getAllKeys(prefix + "_learningOpts", keys);
        if (creation.text("sigma") || !keys.empty())
            throw std::invalid_argument(
                "section " + prefix +
                "_creationOpts, key file: a learned map brings its own sigma and "
                "learning pipeline; remove sigma and the _learningOpts section, or the file");
    }
    for (const char* section : {"_insertOpts", "_renderOpts"}) {
        std::vector<std::string> keys;
        source.getAllKeys(prefix + section, keys);
        if (!keys.empty())
            throw std::invalid_argument("section " + prefix + section +
                                        ": CSampleBasedMap has no such section (it reads " +
                                        prefix + "_creationOpts, _learningOpts, _likelihoodOpts)");
    }
}

void CSampleBasedMap::TMapDefinition::dumpToTextStream_map_specific(std::ostream& out) const {
    out << "sigma = " << sigma << "\nfile = " << file << "\nlearning = " << learningOpts.describe()
        << "\nlikelihood sigma = " << likelihoodOpts.mixture.sigma
        << ", cutoff = " << likelihoodOpts.mixture.cutoff
        << ", outlier_weight = " << likelihoodOpts.mixture.outlier_weight
        << ", decimation = " << likelihoodOpts.decimation
        << ", lattice_step = " << likelihoodOpts.mixture.lattice_step << "\n";
}

mrpt::maps::CMetricMap* CSampleBasedMap::internal_CreateFromMapDefinition(
    const mrpt::maps::TMetricMapInitializer& base) {
    const auto& def = dynamic_cast<const CSampleBasedMap::TMapDefinition&>(base);
    auto map = std::make_unique<CSampleBasedMap>();
    map->sigma = def.sigma;
    map->learningOptions = def.learningOpts;
    if (!def.file.empty()) map->loadFromFile(def.file);
    map->likelihoodOptions = def.likelihoodOpts;  // how to use the map is the .ini's choice
    return map.release();
}

}  // namespace samplemap::mrpt_adapter
