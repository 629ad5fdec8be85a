#include "samplemap/learning/learning_options.h"

#include <algorithm>
#include <functional>
#include <sstream>
#include <type_traits>

#include "enum_names.h"
#include "io/number_text.h"
#include "reducers/size_targeting.h"
#include "samplemap/io/input_error.h"

namespace samplemap {
namespace {

std::vector<std::string> words(const std::string& text) {
    std::string spaced = text;
    std::replace(spaced.begin(), spaced.end(), ',', ' ');
    std::istringstream stream(spaced);
    std::vector<std::string> out;
    for (std::string word; stream >> word;)
        out.push_back(word);
    return out;
}

constexpr detail::EnumName<AnnealingProposal> kProposalNames[] = {
    {AnnealingProposal::Uniform, "uniform"}, {AnnealingProposal::Local, "local"}};

constexpr detail::EnumName<FuzzyRule> kFuzzyRuleNames[] = {
    {FuzzyRule::Global, "global"}, {FuzzyRule::Alg42, "alg42"}, {FuzzyRule::PerPart, "part"}};

constexpr detail::EnumName<FuzzyAcceleration> kFuzzyAccelerationNames[] = {
    {FuzzyAcceleration::None, "none"},
    {FuzzyAcceleration::Squarem, "squarem"},
    {FuzzyAcceleration::LocalSquarem, "local-squarem"},
    {FuzzyAcceleration::QuasiNewton, "quasi-newton"}};

/// An interval of allowed values; open ends exclude the bound itself.
struct Limits {
    double lo, hi;
    bool lo_open = false, hi_open = false;
    const char* unit = "";

    bool contain(double v) const {
        return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
    }
    std::string text() const {
        const std::string u = *unit ? std::string(" ") + unit : "";
        if (!lo_open && !hi_open)
            return "from " + round_trip_decimal(lo) + " to " + round_trip_decimal(hi) + u;
        return std::string(lo_open ? "(" : "[") + round_trip_decimal(lo) + ", " +
               round_trip_decimal(hi) + (hi_open ? ")" : "]") + u;
    }
};

struct Entry {
    LearningOptionKey info;
    std::function<void(LearningOptions&, const std::string&)> parse;  // throws the problem text
    std::function<std::string(const LearningOptions&)> format;
    std::function<std::string(const LearningOptions&)> problem;  // "" when within limits
};

/// Thrown by the parsers below; set_learning_option adds the key.
struct BadText {
    std::string what;
};

template <class Member>
Entry real(const char* key, Member member, Limits limits, const char* help, double fallback) {
    Entry e;
    e.info = {key, "", "X",
              std::string(help) + " (default " + round_trip_decimal(fallback) + "; " +
                  limits.text() + ")",
              true};
    e.parse = [member](LearningOptions& o, const std::string& text) {
        const auto v = parse_real(text);
        if (!v) throw BadText{"expected a number, got " + quoted_excerpt(text)};
        o.*member = *v;
    };
    e.format = [member](const LearningOptions& o) { return round_trip_decimal(o.*member); };
    e.problem = [member, limits](const LearningOptions& o) {
        return limits.contain(o.*member) ? std::string() : "must lie " + limits.text();
    };
    return e;
}

template <class T>
Entry whole(const char* key, T LearningOptions::*member, std::uint64_t hi, const char* help,
            std::uint64_t fallback, std::uint64_t lo = 0) {
    const std::string range = "from " + std::to_string(lo) + " to " + std::to_string(hi);
    Entry e;
    e.info = {key, "", "N",
              std::string(help) + " (default " + std::to_string(fallback) + "; " + range + ")",
              true};
    e.parse = [member, hi, range](LearningOptions& o, const std::string& text) {
        const auto v = parse_whole(text);
        if (!v) throw BadText{"expected a whole number, got " + quoted_excerpt(text)};
        // Range is checked here as well as in problem(): a value must fit its type to be kept.
        if (*v > hi) throw BadText{"must lie " + range};
        o.*member = static_cast<T>(*v);
    };
    e.format = [member](const LearningOptions& o) {
        return std::to_string(static_cast<std::uint64_t>(o.*member));
    };
    e.problem = [member, lo, hi, range](const LearningOptions& o) {
        const auto v = o.*member;
        bool negative = false;
        if constexpr (std::is_signed_v<T>) negative = v < 0;
        return !negative && static_cast<std::uint64_t>(v) >= lo &&
                       static_cast<std::uint64_t>(v) <= hi
                   ? std::string()
                   : "must lie " + range;
    };
    return e;
}

std::string no_problem(const LearningOptions&) {
    return {};
}

const std::vector<Entry>& entries() {
    static const std::vector<Entry> table = [] {
        const LearningOptions d;
        std::vector<Entry> t;
        t.push_back(real("sigma", &LearningOptions::sigma, {1e-4, 1e3, false, false, "m"},
                         "sigma of the mixture (Eq. 2.7): fuzzy k-means' and annealing's model, "
                         "and the log-likelihood reported",
                         d.sigma));
        t.push_back(real("max_range", &LearningOptions::max_range, {1e-3, 1e4, false, false, "m"},
                         "longest range that becomes a sample", d.max_range));
        t.push_back(
            {{"reducer", "method", "M",
              "gbs, ogs, ic, fps (Ch. 3), or none to keep every sample (default gbs)", true},
             [](LearningOptions& o, const std::string& text) {
                 if (text == "none") {
                     o.reducer.reset();
                     return;
                 }
                 const auto method = parse_reduce_method(text);
                 if (!method)
                     throw BadText{"expected none, gbs, ogs, ic or fps, got " +
                                   quoted_excerpt(text)};
                 o.reducer = method;
             },
             [](const LearningOptions& o) -> std::string {
                 return o.reducer ? reduce_method_name(*o.reducer) : "none";
             },
             no_problem});
        t.push_back(real("resolution", &LearningOptions::resolution, {1e-4, 1e4, false, false, "m"},
                         "gbs, ogs: cell size", d.resolution));
        t.push_back({{"origin", "", "X,Y",
                      "gbs, ogs: a cell corner, metres (default 0,0: cells at multiples of the "
                      "resolution; within 1e9 m)",
                      true},
                     [](LearningOptions& o, const std::string& text) {
                         const std::vector<std::string> xy = words(text);
                         const auto x = xy.size() == 2 ? parse_real(xy[0]) : std::nullopt;
                         const auto y = xy.size() == 2 ? parse_real(xy[1]) : std::nullopt;
                         if (!x || !y)
                             throw BadText{"expected two numbers X,Y, got " + quoted_excerpt(text)};
                         o.origin = {*x, *y};
                     },
                     [](const LearningOptions& o) {
                         return round_trip_decimal(o.origin.x()) + "," +
                                round_trip_decimal(o.origin.y());
                     },
                     [](const LearningOptions& o) {
                         return o.origin.allFinite() && o.origin.cwiseAbs().maxCoeff() <= 1e9
                                    ? std::string()
                                    : "must be finite and within 1e9 m";
                     }});
        t.push_back(real("radius", &LearningOptions::radius, {1e-4, 1e4, false, false, "m"},
                         "ic: r_max, the cluster radius", d.radius));
        t.push_back(real("threshold", &LearningOptions::threshold, {0, 1},
                         "ogs: occupancy threshold psi on hits / (hits + misses)", d.threshold));
        const std::string size_syntax =
            "expected a count from 1 to 2^53 or a percentage in (0, 100], or auto, got ";
        const auto size_text_ok = [](const std::string& text) {
            return text == defaults::auto_size || parse_map_size(text, 1).has_value();
        };
        t.push_back(
            {{"size", "", "auto|K|P%",
              "wanted map size: auto (the BIC_E size of Sec. 2.2, alpha " +
                  round_trip_decimal(defaults::auto_size_alpha) +
                  " 1/m^2), a count or a percentage of the samples; fps needs it, gbs, ogs and "
                  "ic search their resolution or radius for it",
              true},
             [size_syntax, size_text_ok](LearningOptions& o, const std::string& text) {
                 if (!text.empty() && !size_text_ok(text))
                     throw BadText{size_syntax + quoted_excerpt(text)};
                 o.size = text;
             },
             [](const LearningOptions& o) { return o.size; },
             [size_syntax, size_text_ok](const LearningOptions& o) {
                 if (!o.size.empty() && !size_text_ok(o.size))
                     return size_syntax + quoted_excerpt(o.size);
                 if (o.size.empty() && o.reducer == ReduceMethod::FarthestPoint)
                     return std::string("reducer fps needs a size");
                 if (!o.size.empty() && !o.reducer)
                     return std::string("reducer none keeps every sample; it takes no size");
                 return std::string();
             }});
        t.push_back(
            {{"optimisers", "optimise", "LIST",
              "kmeans, fuzzy, sa (Ch. 4), applied in order, e.g. kmeans,fuzzy (default none; "
              "at most 64)",
              true},
             [](LearningOptions& o, const std::string& text) {
                 std::vector<Optimiser> chain;
                 const std::vector<std::string> names = words(text);
                 for (const std::string& name : names) {
                     if (name == "none" && names.size() == 1) break;
                     const auto optimiser = parse_optimiser(name);
                     if (!optimiser)
                         throw BadText{"unknown optimiser " + quoted_excerpt(name) +
                                       " (kmeans, fuzzy, sa)"};
                     chain.push_back(*optimiser);
                 }
                 o.optimisers = std::move(chain);
             },
             [](const LearningOptions& o) {
                 std::string chain;
                 for (const Optimiser optimiser : o.optimisers)
                     chain += (chain.empty() ? "" : ",") + std::string(optimiser_name(optimiser));
                 return chain;
             },
             [](const LearningOptions& o) {
                 return o.optimisers.size() <= 64 ? std::string() : "more than 64 optimisers";
             }});
        t.push_back(real("epsilon", &LearningOptions::epsilon, {1e-9, 1e3, false, false, "m"},
                         "fuzzy: a mean whose update is this long or longer changes (fuzzy_rule)",
                         d.epsilon));
        t.push_back(
            {{"fuzzy_rule", "", "R",
              std::string("fuzzy: global (stop when no mean changes), alg42 (as global, but a "
                          "mean that would not change keeps its place: Alg. 4.2 as printed) or "
                          "part (each independent part stops when none of its means changes) "
                          "(default ") +
                  detail::name_of(kFuzzyRuleNames, d.fuzzy_rule) + ")",
              true},
             [](LearningOptions& o, const std::string& text) {
                 const auto rule = detail::enum_from_name(kFuzzyRuleNames, text);
                 if (!rule)
                     throw BadText{"expected global, alg42 or part, got " + quoted_excerpt(text)};
                 o.fuzzy_rule = *rule;
             },
             [](const LearningOptions& o) -> std::string {
                 return detail::name_of(kFuzzyRuleNames, o.fuzzy_rule);
             },
             no_problem});
        t.push_back(
            {{"fuzzy_acceleration", "", "A",
              std::string("fuzzy, global rule: none (plain EM), squarem (SQUAREM between pairs of "
                          "EM steps), local-squarem (SQUAREM with a step length per tile of "
                          "means) or quasi-newton (L-BFGS on the log-likelihood); each stops "
                          "on an EM step that changes no mean, but ends at another fixed point "
                          "than plain EM (default ") +
                  detail::name_of(kFuzzyAccelerationNames, d.fuzzy_acceleration) + ")",
              true},
             [](LearningOptions& o, const std::string& text) {
                 const auto acceleration = detail::enum_from_name(kFuzzyAccelerationNames, text);
                 if (!acceleration)
                     throw BadText{"expected none, squarem, local-squarem or quasi-newton, got " +
                                   quoted_excerpt(text)};
                 o.fuzzy_acceleration = *acceleration;
             },
             [](const LearningOptions& o) -> std::string {
                 return detail::name_of(kFuzzyAccelerationNames, o.fuzzy_acceleration);
             },
             [](const LearningOptions& o) -> std::string {
                 return o.fuzzy_acceleration == FuzzyAcceleration::None ||
                                o.fuzzy_rule == FuzzyRule::Global
                            ? std::string()
                            : "needs fuzzy_rule global";
             }});
        t.push_back(whole("fuzzy_iterations", &LearningOptions::fuzzy_iterations, 1000000,
                          "fuzzy: iterations at most, a budget for large maps, where some mean "
                          "creeps by epsilon for hundreds of iterations",
                          static_cast<std::uint64_t>(d.fuzzy_iterations)));
        t.push_back(real("sa_cooling", &LearningOptions::sa_cooling, {0, 1, true, true},
                         "sa: alpha, the temperature's factor after every m moves", d.sa_cooling));
        t.push_back(whole("sa_steps", &LearningOptions::sa_steps, 1000000000,
                          "sa: m, moves per temperature; 0 = the map size", d.sa_steps));
        t.push_back(real("sa_final_temperature", &LearningOptions::sa_final_temperature,
                         {0, 1e6, true, false, "nats"}, "sa: t_f, where the schedule ends",
                         d.sa_final_temperature));
        t.push_back(real("sa_acceptance", &LearningOptions::sa_acceptance, {0, 1, true, true},
                         "sa: p0, t0 accepts a mean worse trial move with this probability",
                         d.sa_acceptance));
        t.push_back({{"sa_proposal", "", "P",
                      "sa: uniform (the thesis) or local (a sample near the one replaced) (default "
                      "uniform)",
                      true},
                     [](LearningOptions& o, const std::string& text) {
                         const auto proposal = detail::enum_from_name(kProposalNames, text);
                         if (!proposal)
                             throw BadText{"expected uniform or local, got " +
                                           quoted_excerpt(text)};
                         o.sa_proposal = *proposal;
                     },
                     [](const LearningOptions& o) -> std::string {
                         return detail::name_of(kProposalNames, o.sa_proposal);
                     },
                     no_problem});
        t.push_back(
            whole("sa_iterations", &LearningOptions::sa_iterations, std::uint64_t{1000000000000000},
                  "sa: stop after this many moves; 0 = the schedule's length", d.sa_iterations));
        t.push_back(real("sa_seconds", &LearningOptions::sa_seconds, {0, 1e6, false, false, "s"},
                         "sa: wall-time budget, 0 = none (a budget makes the map depend on the "
                         "machine's speed)",
                         d.sa_seconds));
        t.push_back(whole("seed", &LearningOptions::seed, ~std::uint64_t{0},
                          "seed of ic's and fps's first sample and of annealing", d.seed));
        t.push_back(
            {{"free_space", "", "on|off",
              "learn the free space with the map: free, occupied and unknown places, "
              "poses over free space, occupancy grids (default on)",
              true},
             [](LearningOptions& o, const std::string& text) {
                 if (text != "on" && text != "off")
                     throw BadText{"expected on or off, got " + quoted_excerpt(text)};
                 o.free_space = text == "on";
             },
             [](const LearningOptions& o) -> std::string { return o.free_space ? "on" : "off"; },
             no_problem});
        t.push_back(real("free_space_resolution", &LearningOptions::free_space_resolution,
                         {1e-3, 1e2, false, false, "m"},
                         "free_space: cell side of the free space (at most 2^28 cells over the "
                         "rays' extent)",
                         d.free_space_resolution));
        Entry threads = whole(
            "threads", &LearningOptions::threads, 1024,
            "threads; 0 = all; at most 4 per processor start; results do not depend on it", 0);
        threads.info.recorded = false;
        t.push_back(threads);
        Entry budget =
            whole("memory_budget_mb", &LearningOptions::memory_budget_mb, std::uint64_t{1} << 20,
                  "MiB the reducers' cell grids may take (beyond it ogs' cell bitmap and "
                  "CSampleBasedMap's likelihood lattice are left out); a learning that needs "
                  "more is refused; results do not depend on it",
                  d.memory_budget_mb, 1);
        budget.info.recorded = false;
        t.push_back(budget);
        return t;
    }();
    return table;
}

const Entry& entry(const std::string& key) {
    for (const Entry& e : entries())
        if (e.info.key == key) return e;
    std::string known;
    for (const Entry& e : entries())
        known += (known.empty() ? "" : ", ") + e.info.key;
    throw OptionError(printable_excerpt(key), "unknown option (known: " + known + ")");
}

}  // namespace

const std::vector<LearningOptionKey>& learning_option_keys() {
    static const std::vector<LearningOptionKey> keys = [] {
        std::vector<LearningOptionKey> out;
        for (const Entry& e : entries())
            out.push_back(e.info);
        return out;
    }();
    return keys;
}

void set_learning_option(LearningOptions& options, const std::string& key,
                         const std::string& text) {
    const Entry& e = entry(key);
    try {
        e.parse(options, text);
    } catch (const BadText& bad) {
        throw OptionError(key, bad.what);
    }
}

void set_learning_options(LearningOptions& options,
                          const std::vector<std::pair<std::string, std::string>>& texts) {
    for (auto at = texts.begin(); at != texts.end(); ++at) {
        entry(at->first);  // throws for an unknown key before any value is looked at
        // A file that states a key twice is ambiguous (which did its writer mean?), not "the
        // last wins".
        if (std::any_of(texts.begin(), at, [&](const auto& t) { return t.first == at->first; }))
            throw OptionError(at->first, "given twice");
    }
    for (const Entry& e : entries())
        for (const auto& [key, text] : texts)
            if (key == e.info.key) set_learning_option(options, key, text);
}

std::string learning_option_text(const LearningOptions& options, const std::string& key) {
    return entry(key).format(options);
}

std::vector<std::pair<std::string, std::string>> recorded_learning_options(
    const LearningOptions& options) {
    std::vector<std::pair<std::string, std::string>> out;
    for (const Entry& e : entries())
        if (e.info.recorded) out.emplace_back(e.info.key, e.format(options));
    return out;
}

void validate(const LearningOptions& options) {
    for (const Entry& e : entries()) {
        const std::string problem = e.problem(options);
        if (!problem.empty()) throw OptionError(e.info.key, problem);
    }
}

bool same_recorded_options(const LearningOptions& a, const LearningOptions& b) {
    return recorded_learning_options(a) == recorded_learning_options(b);
}

std::string describe(const LearningOptions& o) {
    const auto text = [&](const char* key) { return learning_option_text(o, key); };
    std::string out = text("reducer");
    const bool gridded =
        o.reducer == ReduceMethod::GridSampling || o.reducer == ReduceMethod::OccupancyGridSampling;
    if (gridded && o.size.empty()) out += " resolution=" + text("resolution");
    if (gridded && !o.origin.isZero()) out += " origin=" + text("origin");
    if (o.reducer == ReduceMethod::OccupancyGridSampling) out += " threshold=" + text("threshold");
    if (o.reducer == ReduceMethod::IncrementalClustering && o.size.empty())
        out += " radius=" + text("radius");
    if (o.reducer && !o.size.empty()) out += " size=" + o.size;
    if (o.reducer && (!gridded || o.size == defaults::auto_size)) out += " seed=" + text("seed");
    out += " max_range=" + text("max_range");
    for (const Optimiser optimiser : o.optimisers) {
        out += std::string(" > ") + optimiser_name(optimiser);
        if (optimiser == Optimiser::Fuzzy) {
            out += " epsilon=" + text("epsilon");
            if (o.fuzzy_rule != LearningOptions{}.fuzzy_rule)
                out += " fuzzy_rule=" + text("fuzzy_rule");
            if (o.fuzzy_acceleration != LearningOptions{}.fuzzy_acceleration)
                out += " fuzzy_acceleration=" + text("fuzzy_acceleration");
            if (o.fuzzy_iterations != LearningOptions{}.fuzzy_iterations)
                out += " fuzzy_iterations=" + text("fuzzy_iterations");
        }
        if (optimiser == Optimiser::Annealing) out += " seed=" + text("seed");
    }
    return out;
}

}  // namespace samplemap
