// CSampleBasedMap's .ini sections: reading them strictly (unknown keys and malformed values are
// errors, named by section and key), writing them back, and the map definition MRPT's factory
// uses to create the map from `[MetricMap] CSampleBasedMap_count=1`.
#include <mrpt/config/CConfigFile.h>
#include <mrpt/config/CConfigFileBase.h>
#include <mrpt/maps/TMetricMapTypesRegistry.h>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <mutex>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <unordered_set>

#include "io/number_text.h"
#include "samplemap/io/input_error.h"
#include "samplemap/mrpt/CSampleBasedMap.h"

namespace samplemap::mrpt_adapter {

namespace {

std::string lower(std::string text) {
    std::transform(text.begin(), text.end(), text.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return text;
}

std::string_view trimmed(std::string_view text) {
    const std::size_t start = text.find_first_not_of(" \t\r");
    if (start == std::string_view::npos) return {};
    return text.substr(start, text.find_last_not_of(" \t\r") - start + 1);
}

/// The text of an .ini file as written: MRPT's reading keeps only the last of a key given
/// twice, so duplicates can be seen only there. nullopt for sources other than a file (an
/// in-memory .ini holds MRPT's parse, without them).
std::optional<std::string> ini_text(const mrpt::config::CConfigFileBase& source) {
    const auto* file = dynamic_cast<const mrpt::config::CConfigFile*>(&source);
    if (!file) return std::nullopt;
    std::ifstream in(file->getAssociatedFile(), std::ios::binary);
    if (!in) return std::nullopt;  // MRPT read it; what it read is all there is to check
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

/// The first key that `section` of the .ini `text` states twice (case aside, as MRPT reads
/// keys), in any of the section's blocks; nullopt if none.
std::optional<std::string> repeated_key(std::string_view text, const std::string& section) {
    std::unordered_set<std::string> seen;
    bool inside = false;
    for (std::size_t start = 0; start < text.size();) {
        std::size_t end = text.find('\n', start);
        if (end == std::string_view::npos) end = text.size();
        const std::string_view line = trimmed(text.substr(start, end - start));
        start = end + 1;
        if (line.empty() || line.front() == ';' || line.front() == '#') continue;
        if (line.front() == '[') {
            const std::size_t close = line.find(']');
            inside = close != std::string_view::npos &&
                     lower(std::string(trimmed(line.substr(1, close - 1)))) == lower(section);
            continue;
        }
        const std::size_t equals = line.find('=');
        if (!inside || equals == std::string_view::npos) continue;
        std::string key = lower(std::string(trimmed(line.substr(0, equals))));
        if (!seen.insert(key).second) return key;
    }
    return std::nullopt;
}

/// One section of an .ini, read by string and parsed here, so that "0.o5" is an error and not
/// the 0 that atof would make of it.
class Section {
  public:
    Section(const mrpt::config::CConfigFileBase& source, std::string name,
            std::vector<std::string> known)
        : source_(source), name_(std::move(name)) {
        if (const auto text = ini_text(source))
            if (const auto key = repeated_key(*text, name_))
                fail(*key, "given twice in the section (MRPT would keep only the last)");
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
        const auto v = parse_real(*value);
        if (!v) fail(key, "expected a number, got " + quoted_excerpt(*value));
        return *v;
    }

    std::uint64_t whole(const std::string& key, std::uint64_t fallback) const {
        const auto value = text(key);
        if (!value) return fallback;
        const auto v = parse_whole(*value);
        if (!v)
            fail(key, "expected a whole number from 0 to 2^64 - 1, got " + quoted_excerpt(*value));
        return *v;
    }

    /// Every key of the section, as written.
    std::vector<std::string> keys() const {
        std::vector<std::string> out;
        source_.getAllKeys(name_, out);
        return out;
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

}  // namespace

void CSampleBasedMap::TLearningOptions::loadFromConfigFile(
    const mrpt::config::CConfigFileBase& source, const std::string& name) {
    std::vector<std::string> known;
    for (const LearningOptionKey& k : learning_option_keys())
        known.push_back(k.key);
    const Section s(source, name, known);
    // The same parser and limits as rawlog-reducer's flags and the .samplemap loader.
    std::vector<std::pair<std::string, std::string>> texts;
    for (const std::string& key : s.keys())
        texts.emplace_back(lower(key), *s.text(key));
    const auto given = [&](const std::string& key) {
        return std::any_of(texts.begin(), texts.end(),
                           [&](const auto& text) { return text.first == key; });
    };
    try {
        set_learning_options(*this, texts);
        // The data-driven default gives way to a size the section picks in another way.
        const char* parameter = size_parameter_name(reducer);
        if (size == defaults::localisation_size && !given("size") &&
            (!reducer || (parameter && given(parameter))))
            size.clear();
        validate(*this);
    } catch (const OptionError& e) {
        s.fail(e.key(), e.problem());
    }
}

void CSampleBasedMap::TLearningOptions::saveToConfigFile(mrpt::config::CConfigFileBase& target,
                                                         const std::string& section) const {
    for (const LearningOptionKey& k : learning_option_keys())
        target.write(section, k.key, learning_option_text(*this, k.key));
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

void CSampleBasedMap::TLikelihoodOptions::saveToConfigFile(mrpt::config::CConfigFileBase& target,
                                                           const std::string& section) const {
    target.write(section, "sigma", round_trip_decimal(mixture.sigma));
    target.write(section, "cutoff", round_trip_decimal(mixture.cutoff));
    target.write(section, "outlier_weight", round_trip_decimal(mixture.outlier_weight));
    target.write(section, "decimation", std::to_string(decimation));
    target.write(section, "lattice_step", round_trip_decimal(mixture.lattice_step));
}

// --- the map definition: what `[MetricMap] CSampleBasedMap_count=N` creates -------------------

// The names `[MetricMap] <name>_count=N` may use.
#define SAMPLEMAP_MAP_NAMES "CSampleBasedMap,samplemap::mrpt_adapter::CSampleBasedMap"

MAP_DEFINITION_REGISTER(SAMPLEMAP_MAP_NAMES, samplemap::mrpt_adapter::CSampleBasedMap)

void registerClasses() {
    static std::once_flag once;
    std::call_once(once, [] {
        mrpt::rtti::registerClass(CLASS_ID(CSampleBasedMap));
        mrpt::maps::internal::TMetricMapTypesRegistry::Instance().doRegister(
            SAMPLEMAP_MAP_NAMES, &CSampleBasedMap::MapDefinition,
            &CSampleBasedMap::internal_CreateFromMapDefinition);
    });
}

CSampleBasedMap::TMapDefinition::TMapDefinition() = default;

void CSampleBasedMap::TMapDefinition::loadFromConfigFile_map_specific(
    const mrpt::config::CConfigFileBase& source, const std::string& prefix) {
    // MRPT has already read its generic keys from _creationOpts; they are known here too.
    const Section creation(source, prefix + "_creationOpts",
                           {"file", "on_insert", "enableSaveAs3DObject",
                            "enableObservationLikelihood", "enableObservationInsertion"});
    file = creation.text("file").value_or("");
    if (const auto on_insert = creation.text("on_insert")) {
        if (file.empty())
            creation.fail("on_insert", "applies to a map loaded from file=, and there is none");
        if (lower(*on_insert) == "ignore")
            onInsert = TLoadedMapInsertion::Ignore;
        else if (lower(*on_insert) == "append")
            onInsert = TLoadedMapInsertion::Append;
        else
            creation.fail("on_insert",
                          "expected ignore or append, got " + quoted_excerpt(*on_insert));
    }
    learningOpts.loadFromConfigFile(source, prefix + "_learningOpts");
    likelihoodOpts.loadFromConfigFile(source, prefix + "_likelihoodOpts");
    if (!file.empty()) {  // the file's σ and pipeline made its points; others cannot apply
        std::vector<std::string> keys;
        source.getAllKeys(prefix + "_learningOpts", keys);
        if (!keys.empty())
            throw std::invalid_argument("section " + prefix +
                                        "_creationOpts, key file: a learned map brings its own "
                                        "learning pipeline; remove the _learningOpts section, or "
                                        "the file");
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
    out << "file = " << file
        << "\non_insert = " << (onInsert == TLoadedMapInsertion::Ignore ? "ignore" : "append")
        << "\nlearning = " << describe(learningOpts) << ", sigma = " << learningOpts.sigma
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
    map->learningOptions = def.learningOpts;
    if (!def.file.empty()) map->loadFromFile(def.file);
    map->loadedMapInsertion = def.onInsert;
    map->likelihoodOptions = def.likelihoodOpts;  // how to use the map is the .ini's choice
    return map.release();
}

}  // namespace samplemap::mrpt_adapter
