// The options of the learning pipeline (reducer of Ch. 3, size target, optimisers of Ch. 4, σ,
// seed) as plain data, with every key's text form and limits stated once. rawlog-reducer's
// flags, CSampleBasedMap's .ini section and the .samplemap loader all set options through
// set_learning_option() and check them with validate(), so a value is accepted or refused the
// same way, with the same key named, wherever it comes from.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "samplemap/defaults.h"
#include "samplemap/geometry/memory_budget.h"
#include "samplemap/optimisers/optimise.h"
#include "samplemap/reducers/reduce.h"

namespace samplemap {

/// An option value that cannot be used. what() is "key: what is wrong"; key() is the option's
/// key ("resolution"), which each front door shows in its own way (--resolution, an .ini key).
class OptionError : public std::invalid_argument {
  public:
    OptionError(std::string key, const std::string& what)
        : std::invalid_argument(key + ": " + what), key_(std::move(key)), what_(what) {}
    const std::string& key() const { return key_; }
    /// The message without the key.
    const std::string& problem() const { return what_; }

  private:
    std::string key_;
    std::string what_;
};

struct LearningOptions {
    double sigma = defaults::sigma;  ///< σ of the mixture (Eq. 2.7), metres
    /// Readings 0 < d <= max_range become samples (Eq. 2.1), metres.
    double max_range = defaults::max_range;
    /// gbs, ogs, ic, fps; nullopt ("none") keeps every sample.
    std::optional<ReduceMethod> reducer = ReduceMethod::GridSampling;
    double resolution = defaults::resolution;          ///< gbs, ogs: cell size, metres
    Eigen::Vector2d origin = Eigen::Vector2d::Zero();  ///< gbs, ogs: a cell corner, metres
    double radius = defaults::radius;                  ///< ic: r_max, metres
    double threshold = defaults::threshold;            ///< ogs: occupancy threshold ψ
    /// The wanted map size, "K" or "P%" of the samples; empty: the reducer's own parameter
    /// decides. fps needs it; gbs, ogs and ic search their resolution or radius for it,
    /// starting from the one given.
    std::string size;
    std::vector<Optimiser> optimisers;  ///< applied in order after the reducer
    /// fuzzy: an update this long or longer is a change (fuzzy_rule), m.
    double epsilon = defaults::epsilon;
    /// fuzzy: when it stops. A .samplemap without the key predates it: it ran PerPart.
    FuzzyRule fuzzy_rule = FuzzyKMeansOptions{}.rule;
    /// fuzzy, global rule: how the means move between the rule's checks. A .samplemap without
    /// the key predates it: it ran plain EM.
    FuzzyAcceleration fuzzy_acceleration = FuzzyKMeansOptions{}.acceleration;
    int fuzzy_iterations = defaults::fuzzy_iterations;  ///< fuzzy: at most, whatever epsilon
    /// Simulated annealing's schedule (Sec. 4.2.1, 5.4), proposal and budgets.
    double sa_cooling = defaults::sa_cooling;
    std::uint64_t sa_steps = 0;  ///< m; 0 = the model size
    double sa_final_temperature = defaults::sa_final_temperature;
    double sa_acceptance = defaults::sa_acceptance;  ///< p0
    AnnealingProposal sa_proposal = AnnealingProposal::Uniform;
    std::uint64_t sa_iterations = 0;  ///< 0 = the schedule's own length
    double sa_seconds = 0.0;          ///< wall-time budget; 0 = none (then reproducible)
    std::uint64_t seed = 0;           ///< ic, fps, sa
    /// Learn the free space with the map (freespace/free_space.h). A .samplemap without the
    /// key predates it and has none.
    bool free_space = true;
    double free_space_resolution = defaults::free_space_resolution;  ///< its cell side, metres
    /// Threads for the parallel loops of k-means, fuzzy k-means and the log-likelihood (the
    /// reducers and annealing run on one); 0 = all. Results do not depend on it, so it is never
    /// recorded in a map file.
    int threads = 0;
    /// The memory budget (geometry/memory_budget.h) of the reducers' grids, MiB. Like threads,
    /// not recorded: a map is the same under any budget that lets it be learned.
    std::uint64_t memory_budget_mb = MemoryBudget::kDefaultMiB;
};

/// One option key: how it is written and what it means.
struct LearningOptionKey {
    std::string key;    ///< the .ini key; the app's flag is --key with '_' written '-'
    std::string alias;  ///< another flag name the app accepts (historic), or empty
    std::string value;  ///< placeholder for help texts, e.g. "M"
    std::string help;   ///< one line: meaning, default and limits
    bool recorded;      ///< written into .samplemap files (threads and memory_budget_mb are not)
};

/// Every key, in the order help texts list them.
const std::vector<LearningOptionKey>& learning_option_keys();

/// Sets `key` from its text form. Throws OptionError naming the key for an unknown key or text
/// that is not of the key's kind (a number, a whole number, a known name). Limits are checked
/// by validate(), once every key is set.
void set_learning_option(LearningOptions& options, const std::string& key, const std::string& text);

/// Sets every (key, text) as set_learning_option does, but in learning_option_keys() order
/// whatever the order given, once every key is known to exist and given once (OptionError
/// "given twice" otherwise): of several bad values, the same key is then named wherever they come
/// from (flags, an .ini section, a file), in whatever order they are listed there.
void set_learning_options(LearningOptions& options,
                          const std::vector<std::pair<std::string, std::string>>& texts);

/// The text form of `key`'s value; set_learning_option reads it back to the same value.
std::string learning_option_text(const LearningOptions& options, const std::string& key);

/// (key, text) of every recorded key, in learning_option_keys() order.
std::vector<std::pair<std::string, std::string>> recorded_learning_options(
    const LearningOptions& options);

/// Throws OptionError for the first key whose value lies outside its limits or does not fit
/// the others (fps without a size, a size without a reducer).
void validate(const LearningOptions& options);

/// One line, e.g. "ic size=5% seed=42 max_range=8 > kmeans > fuzzy epsilon=0.002".
std::string describe(const LearningOptions& options);

/// Equal in every recorded key.
bool same_recorded_options(const LearningOptions& a, const LearningOptions& b);

}  // namespace samplemap
