// The thesis's reducers in the order of its tables, and the numbers it gives for its datasets
// (Sec. 5.1-5.3, Appendix B), shown beside ours in the experiment report.
#pragma once

#include <array>
#include <cstddef>
#include <string>

#include "samplemap/reducers/reduce.h"

namespace rawlog_reducer {

/// The thesis's reducers in the order of its tables.
inline const samplemap::ReduceMethod kReducers[] = {
    samplemap::ReduceMethod::GridSampling, samplemap::ReduceMethod::IncrementalClustering,
    samplemap::ReduceMethod::FarthestPoint, samplemap::ReduceMethod::OccupancyGridSampling};
constexpr int kReducerCount = 4;

inline const char* reducer_name(int reducer) {
    return samplemap::reduce_method_name(kReducers[reducer]);
}

/// A thesis table of four reducers × four sizes; negative where it gives no number.
using ThesisTable = std::array<std::array<double, 4>, kReducerCount>;
constexpr ThesisTable kNoTable = {
    {{-1, -1, -1, -1}, {-1, -1, -1, -1}, {-1, -1, -1, -1}, {-1, -1, -1, -1}}};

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

}  // namespace rawlog_reducer
