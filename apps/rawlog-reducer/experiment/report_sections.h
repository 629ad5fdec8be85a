// The parts of the experiment report, each written by one member of ReportWriter in a file of
// its own, and the table headings they share.
#pragma once

#include <cstddef>
#include <string>

#include "experiment/charts.h"
#include "experiment/report.h"

namespace rawlog_reducer {

/// The parts of the report, each appending its Markdown and charts in the report's order, and
/// what they read.
struct ReportWriter {
    ReportWriter(const Results& results, const ExperimentPlan& experiment_plan,
                 const Setting& setting, const ThesisDataset* thesis_dataset);
    ReportWriter(const ReportWriter&) = delete;
    ReportWriter& operator=(const ReportWriter&) = delete;

    const Results& r;
    const ExperimentPlan& plan;
    const Setting& s;
    const ThesisDataset* thesis;  ///< nullptr: no thesis numbers beside ours
    const double sigma;           ///< σ of every likelihood
    Report rep;
    std::string& md = rep.markdown;

    /// Adds the chart's PNG and its Markdown image.
    void figure(const Chart& c);

    /// The title, the command that regenerates the report, and the data and settings.
    void write_header(const std::string& input_path, const std::string& command);
    /// One table of every way the measurements depart from the thesis's.
    void write_deviations();
    /// Sec. 1-3: the reference sizes, the reducers' likelihoods (Fig. 5.3-5.4) and times
    /// (Fig. 5.5-5.6).
    void write_reducer_sections();
    /// Sec. 4: every start with k-means and fuzzy k-means (Fig. 5.7-5.11, Tables 5.1-5.6).
    void write_optimiser_section();
    /// Sec. 5: simulated annealing (Fig. 5.12-5.14).
    void write_annealing_section();
    /// Sec. 6-7: memory (Fig. 5.15) and the likelihood against σ (Fig. 2.3).
    void write_memory_and_sigma_sections();
    /// The thesis's claims with our numbers and verdicts.
    void write_claims_table();
};

/// "ours (thesis)" or "ours" when the thesis gives no number.
std::string with_thesis(const std::string& ours, double thesis, const char* pattern);
/// A reference size and its share of the samples, as a table heading.
std::string size_header(const Results& r, std::size_t i);
/// A table heading with `first` and one column a reference size.
std::string table_header(const Results& r, const std::string& first);
/// One heading cell a reducer, in the results' order: " gbs<suffix> | ic<suffix> |" …
std::string reducer_cells(const Results& r, const std::string& suffix);
/// `columns` right-aligned cells of a table's rule: "---:|---:|" …
std::string right_aligned_cells(std::size_t columns);

}  // namespace rawlog_reducer
