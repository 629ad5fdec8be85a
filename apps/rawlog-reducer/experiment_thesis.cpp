#include "experiment_thesis.h"

namespace rawlog_reducer {
namespace {

const ThesisDataset kThesisDatasets[] = {
    {"intel",
     "Intel Research Lab",
     {6970, 11654, 27752, 60651},
     {{{54, 37, 24, 17}, {55, 34, 21, 11}, {54, 35, 22, 13}, {90, 41, 26, 26}}},
     {{{18, 24, 20, 12}, {21, 22, 19, 15}, {20, 24, 19, 16}, {27, 20, 34, 21}}},
     {{{7.47, 17.08, 35.69, 80.46},
       {9.08, 14.35, 30.78, 67.72},
       {8.41, 17.22, 34.91, 68.36},
       {10.76, 13.13, 54.80, 78.38}}},
     "sizes Sec. 5.1 / Table 5.1; Tables 5.1, 5.3, 5.4"},
    {"seattle",
     "Sieg Hall",
     {2539, 4028, 9278, 21290},
     {{{72, 48, 29, 12}, {39, 30, 20, 10}, {59, 38, 22, 14}, {70, 42, 30, 18}}},
     {{{15, 16, 29, 12}, {19, 17, 16, 12}, {17, 17, 13, 13}, {20, 16, 25, 16}}},
     {{{1.60, 2.72, 11.66, 11.68},
       {1.89, 2.72, 6.00, 11.52},
       {1.76, 2.90, 4.93, 12.68},
       {2.04, 2.63, 9.33, 14.61}}},
     "Tables 5.2, 5.5, 5.6"},
    // Appendix B: Table B.2 ("ACES" k-means iterations) repeats Table 5.2 digit for digit under
    // Sieg Hall's sizes, and Table B.6 (ACES fuzzy minutes) is headed by Sieg Hall's sizes; only
    // Table B.5 carries ACES's own sizes, so only it is used.
    {"aces",
     "Austin ACES",
     {8433, 13329, 28451, 50352},
     kNoTable,
     {{{20, 19, 15, 8}, {19, 18, 12, 9}, {19, 14, 13, 9}, {38, 39, 23, 22}}},
     kNoTable,
     "Table B.5 (Tables B.2 and B.6 repeat Sieg Hall's headers and are not used)"},
};

}  // namespace

const ThesisDataset* find_thesis(const std::string& key) {
    for (const ThesisDataset& d : kThesisDatasets)
        if (key == d.key) return &d;
    return nullptr;
}

}  // namespace rawlog_reducer
