#include "experiment/thesis.h"

#include <algorithm>
#include <cmath>

namespace rawlog_reducer {
namespace {

using samplemap::ReduceMethod;
constexpr ReduceMethod gbs = ReduceMethod::GridSampling, ic = ReduceMethod::IncrementalClustering,
                       fps = ReduceMethod::FarthestPoint, ogs = ReduceMethod::OccupancyGridSampling;

const ThesisDataset kThesisDatasets[] = {
    {"intel",
     "Intel Research Lab",
     {6970, 11654, 27752, 60651},
     {{gbs, {54, 37, 24, 17}},
      {ic, {55, 34, 21, 11}},
      {fps, {54, 35, 22, 13}},
      {ogs, {90, 41, 26, 26}}},
     {{gbs, {18, 24, 20, 12}},
      {ic, {21, 22, 19, 15}},
      {fps, {20, 24, 19, 16}},
      {ogs, {27, 20, 34, 21}}},
     {{gbs, {7.47, 17.08, 35.69, 80.46}},
      {ic, {9.08, 14.35, 30.78, 67.72}},
      {fps, {8.41, 17.22, 34.91, 68.36}},
      {ogs, {10.76, 13.13, 54.80, 78.38}}},
     "sizes Sec. 5.1 / Table 5.1; Tables 5.1, 5.3, 5.4"},
    {"seattle",
     "Sieg Hall",
     {2539, 4028, 9278, 21290},
     {{gbs, {72, 48, 29, 12}},
      {ic, {39, 30, 20, 10}},
      {fps, {59, 38, 22, 14}},
      {ogs, {70, 42, 30, 18}}},
     {{gbs, {15, 16, 29, 12}},
      {ic, {19, 17, 16, 12}},
      {fps, {17, 17, 13, 13}},
      {ogs, {20, 16, 25, 16}}},
     {{gbs, {1.60, 2.72, 11.66, 11.68}},
      {ic, {1.89, 2.72, 6.00, 11.52}},
      {fps, {1.76, 2.90, 4.93, 12.68}},
      {ogs, {2.04, 2.63, 9.33, 14.61}}},
     "Tables 5.2, 5.5, 5.6"},
    // Appendix B: Table B.2 ("ACES" k-means iterations) shows Table 5.2's Sieg Hall values digit
    // for digit under intel's sizes as headers, and Table B.6 (ACES fuzzy minutes) is headed by
    // Sieg Hall's sizes; only Table B.5 carries ACES's own sizes, so only it is used.
    {"aces",
     "Austin ACES",
     {8433, 13329, 28451, 50352},
     {},
     {{gbs, {20, 19, 15, 8}},
      {ic, {19, 18, 12, 9}},
      {fps, {19, 14, 13, 9}},
      {ogs, {38, 39, 23, 22}}},
     {},
     "Table B.5 (not used: Table B.2, which shows Table 5.2's Sieg Hall values under intel's "
     "sizes, and Table B.6, headed by Sieg Hall's sizes)"},
};

}  // namespace

bool is_seeded(ReduceMethod reducer) {
    return std::find(kSeededReducers.begin(), kSeededReducers.end(), reducer) !=
           kSeededReducers.end();
}

double thesis_number(const ThesisTable& table, ReduceMethod reducer, std::size_t size) {
    const auto row = table.find(reducer);
    return row == table.end() || size >= row->second.size() ? -1.0 : row->second[size];
}

TemperatureRange implied_initial_temperature(const ThesisSchedule& schedule) {
    // ⌈log_α(t_f/t0)⌉ = s  ⇔  s - 1 < ln(t0/t_f) / ln(1/α) <= s.
    const double s = static_cast<double>(schedule.iterations / schedule.steps);
    const double per_step = -std::log(schedule.cooling);
    return {schedule.final_temperature * std::exp((s - 1) * per_step),
            schedule.final_temperature * std::exp(s * per_step)};
}

const ThesisDataset* find_thesis(const std::string& key) {
    for (const ThesisDataset& d : kThesisDatasets)
        if (key == d.key) return &d;
    return nullptr;
}

}  // namespace rawlog_reducer
