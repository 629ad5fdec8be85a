// The thesis's reducers in the order of its tables, and the numbers it gives for its datasets
// (Sec. 5.1-5.3, Appendix B), shown beside ours in the experiment report.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "samplemap/reducers/reduce.h"

namespace rawlog_reducer {

/// The reducers the experiment runs, in the order of the thesis's tables and figures.
inline const std::vector<samplemap::ReduceMethod> kThesisReducers = {
    samplemap::ReduceMethod::GridSampling, samplemap::ReduceMethod::IncrementalClustering,
    samplemap::ReduceMethod::FarthestPoint, samplemap::ReduceMethod::OccupancyGridSampling};

/// The reducers with randomness (their first sample or seed): run over seeds, averaged in
/// Fig. 5.3 and compared over sizes in Fig. 5.4.
inline const std::vector<samplemap::ReduceMethod> kSeededReducers = {
    samplemap::ReduceMethod::IncrementalClustering, samplemap::ReduceMethod::FarthestPoint};

/// Whether `reducer` is one of kSeededReducers.
bool is_seeded(samplemap::ReduceMethod reducer);

/// A thesis table: per reducer, its numbers at the thesis's four reference sizes (ascending).
/// Empty where the thesis gives no such table.
using ThesisTable = std::map<samplemap::ReduceMethod, std::array<double, 4>>;

/// The table's number for `reducer` at size column `size`; negative where it gives none.
double thesis_number(const ThesisTable& table, samplemap::ReduceMethod reducer, std::size_t size);

/// What the thesis gives for one dataset.
struct ThesisDataset {
    const char* key;
    const char* name;
    std::array<std::size_t, 4> sizes;  ///< reference sizes, ascending
    ThesisTable kmeans_iterations, fuzzy_iterations, fuzzy_minutes;
    const char* tables;  ///< where the tables come from
};

/// The dataset called `key` (intel, seattle, aces); nullptr for another key.
const ThesisDataset* find_thesis(const std::string& key);

/// Sec. 5.4's schedule: α = 0.95, m = 4500 (the model's size), t_f = 0.05, and the best case's
/// length by Eq. 4.24.
struct ThesisSchedule {
    double cooling = 0.95;
    std::uint64_t steps = 4500;
    double final_temperature = 0.05;
    std::uint64_t iterations = 382500;
};
inline constexpr ThesisSchedule kThesisSchedule{};

/// The starting temperatures t0 in (low, high] for which Eq. 4.24, m·⌈log_α(t_f/t0)⌉, gives
/// the schedule's iterations: the thesis's t0, which it does not state.
struct TemperatureRange {
    double low = 0.0, high = 0.0;
};
TemperatureRange implied_initial_temperature(const ThesisSchedule& schedule);

}  // namespace rawlog_reducer
