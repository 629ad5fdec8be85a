// The learning pipeline, the one way from aligned scans to a sample-based map: samples by
// Eq. 2.1, a reducer of Chapter 3 (with size targeting), then the optimisers of Chapter 4 in
// order. rawlog-reducer's `reduce` and CSampleBasedMap both learn through learn().
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "samplemap/freespace/free_space.h"
#include "samplemap/learning/learning_options.h"
#include "samplemap/types.h"

namespace samplemap {

/// What one optimiser did.
struct OptimiserStage {
    Optimiser optimiser = Optimiser::KMeans;
    std::uint64_t iterations = 0;        ///< as OptimiseReport's
    double log_likelihood_before = 0.0;  ///< Eq. 2.7 at the options' σ
    double log_likelihood_after = 0.0;
    double seconds = 0.0;
};

/// What learn() did: with the options, everything needed to re-make the map and to judge it.
struct LearningReport {
    std::size_t samples = 0;                 ///< n, samples of the data
    std::optional<std::size_t> target_size;  ///< the size asked for, resolved against n
    /// The resolution (gbs, ogs) or radius (ic) the reducer used: the one given, or the one the
    /// size search found; 0 for fps and none. Learning again with the same options repeats the
    /// same search and finds the same value.
    double parameter = 0.0;
    int reducer_runs = 0;  ///< reducer evaluations, size search included
    double reduce_seconds = 0.0;
    std::vector<OptimiserStage> stages;
    double log_likelihood = 0.0;  ///< of the final map (Eq. 2.7, fast evaluation)
    double squared_error = 0.0;   ///< of the final map (Eq. 2.8), m²
    double seconds = 0.0;         ///< the whole pipeline
    /// The free space learned with the map (key free_space), from the same scans; stored in
    /// the .samplemap file.
    std::optional<FreeSpace> free_space;
};

struct LearnedMap {
    SampleSet samples;  ///< the data D (Eq. 2.1) the model indexes
    Model model;
    LearningReport report;

    /// The map's points, in model order.
    std::vector<Eigen::Vector2d> points() const;
};

/// A step of a long computation: `stage` ("ic", "kmeans" …) and a short status; `finished`
/// once per stage, when it is done.
struct ProgressUpdate {
    std::string stage;
    std::string status;
    bool finished = false;
};
using ProgressCallback = std::function<void(const ProgressUpdate&)>;

/// The resolution or radius a reducer's size search varies, or nullptr (fps, none).
const char* size_parameter_name(const std::optional<ReduceMethod>& reducer);

/// Learns a map from `log` with `options` (checked by validate()). Data without samples gives
/// an empty map. Throws OptionError for a size larger than the data and for a grid (gbs, ogs)
/// whose cells, counted from the origin, would be too many for the data's extent (the key named
/// is origin when one is set, else resolution), for a reducer's grid beyond the memory budget
/// (memory_budget_mb) or for the free space's tallies (memory_budget_mb, or
/// free_space_resolution beyond 2^28 cells), and std::invalid_argument
/// when the data cannot be reduced (e.g. non-finite samples). The same log, options and seed
/// give the same map bit for bit, for any thread count (sa_seconds aside).
LearnedMap learn(const ScanLog& log, const LearningOptions& options,
                 const ProgressCallback& progress = {});

}  // namespace samplemap
