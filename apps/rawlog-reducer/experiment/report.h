// The experiment report: every table and chart of the measurements, beside the thesis's
// numbers, and the claims with their verdicts, as Markdown with PNG charts.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "experiment/measurements.h"
#include "experiment/thesis.h"

namespace rawlog_reducer {

/// The report's Markdown and its charts.
struct Report {
    std::string markdown;
    std::vector<std::pair<std::string, std::string>> pngs;  ///< file name, bytes
};

/// The report of `r` measured by `plan` in `s` on the log at `input_path` (its file name is
/// shown); `command` regenerates it; `thesis` may be nullptr.
Report write_report(const Results& r, const ExperimentPlan& plan, const Setting& s,
                    const ThesisDataset* thesis, const std::string& input_path,
                    const std::string& command);

}  // namespace rawlog_reducer
