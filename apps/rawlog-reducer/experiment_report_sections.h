// The parts of the experiment report, one function a part, each appending its Markdown and
// charts to the report in its order.
#pragma once

#include <cstddef>
#include <string>

#include "experiment_charts.h"
#include "experiment_report.h"

namespace rawlog_reducer {

/// What every part of the report reads, and the report it writes.
struct ReportWriter {
    const Results& r;
    const ExperimentPlan& plan;
    const Setting& s;
    const ThesisDataset* thesis;
    Report rep;
    /// Adds the chart's PNG and its Markdown image.
    void figure(const Chart& c);
};

/// "ours (thesis)" or "ours" when the thesis gives no number.
std::string with_thesis(const std::string& ours, double thesis, const char* pattern);
/// A reference size and its share of the samples, as a table heading.
std::string size_header(const Results& r, std::size_t i);
/// A table heading with `first` and one column a reference size.
std::string table_header(const Results& r, const std::string& first);

/// Sec. 1-3: the reference sizes, the reducers' likelihoods (Fig. 5.3-5.4) and times
/// (Fig. 5.5-5.6).
void write_reducer_sections(ReportWriter& w);
/// Sec. 4: every start with k-means and fuzzy k-means (Fig. 5.7-5.11, Tables 5.1-5.6).
void write_optimiser_section(ReportWriter& w);
/// Sec. 5: simulated annealing (Fig. 5.12-5.14).
void write_annealing_section(ReportWriter& w);
/// Sec. 6-7: memory (Fig. 5.15) and the likelihood against σ (Fig. 2.3).
void write_memory_and_sigma_sections(ReportWriter& w);

}  // namespace rawlog_reducer
