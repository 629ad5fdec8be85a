// rawlog-reducer experiment end to end on a miniature of Sieg Hall (its first scans, two
// resolutions, one seed, a short annealing budget): every section, table and chart of the
// report is there, and its numbers are those the library gives when called directly.
#include <gtest/gtest.h>

#include <cmath>
#include <regex>
#include <sstream>

#include "cli_runner.h"
#include "evaluation/memory.h"
#include "geometry/bounding_box.h"
#include "io/number_text.h"
#include "samplemap/geometry/projection.h"
#include "samplemap/io/file_reader.h"
#include "samplemap/learning/learn.h"
#include "samplemap/mrpt/log_reader.h"
#include "test_data.h"

namespace {

using samplemap::test::rawlog_reducer;
using samplemap::test::scratch_dir;
using samplemap::test::shell_quoted;
using samplemap::test::slurp;
using samplemap::test::fs::exists;
using samplemap::test::fs::file_size;

/// The log's header lines and its first `scans` FLASER lines.
std::string first_scans(const std::string& log, int scans) {
    std::istringstream in(log);
    std::string line, out;
    int kept = 0;
    while (std::getline(in, line)) {
        const bool scan = line.rfind("FLASER ", 0) == 0;
        if (scan && kept == scans) break;
        if (scan || line.rfind("PARAM ", 0) == 0 || line.rfind("#", 0) == 0) out += line + "\n";
        kept += scan;
    }
    return out;
}

/// The cells of the first Markdown table row after `heading` that starts with "| " + `first`,
/// split at '|'.
std::vector<std::string> row(const std::string& report, const std::string& heading,
                             const std::string& first) {
    const std::size_t section = report.find(heading);
    EXPECT_NE(section, std::string::npos) << "no " << heading;
    if (section == std::string::npos) return {};
    const std::size_t at = report.find("\n| " + first, section);
    EXPECT_NE(at, std::string::npos) << "no row " << first << " under " << heading;
    if (at == std::string::npos) return {};
    const std::string line = report.substr(at + 1, report.find('\n', at + 1) - at - 1);
    std::vector<std::string> cells;
    std::string cell;
    for (std::size_t i = 1; i < line.size(); ++i) {
        if (line[i] == '|' && line[i - 1] != '\\') {
            cells.push_back(cell.substr(cell.find_first_not_of(' ')));
            cell.clear();
        } else {
            cell += line[i];
        }
    }
    return cells;
}

double number(const std::string& cell) {
    return std::stod(cell);
}

class ExperimentCli : public ::testing::Test {
  protected:
    void SetUp() override {
        const std::string seattle = samplemap::test::carmen_log("seattle");
        SAMPLEMAP_REQUIRE_FILE(seattle);
        log_path_ = (scratch_dir() / "seattle-first-30.log").string();
        std::ofstream(log_path_) << first_scans(samplemap::read_input_file(seattle), 30);
        log_ = samplemap::mrpt_adapter::read_log(log_path_);
    }
    samplemap::LearningOptions gbs_options(double resolution) const {
        samplemap::LearningOptions o;
        o.resolution = resolution;
        o.epsilon = 0.04;
        return o;
    }
    std::string log_path_;
    samplemap::ScanLog log_;
};

TEST_F(ExperimentCli, MiniatureReportHasEverySectionAndTheLibrarysNumbers) {
    ASSERT_EQ(log_.scans.size(), 30u);
    const auto out = scratch_dir() / "report";
    const auto run = rawlog_reducer(
        "experiment " + shell_quoted(log_path_) + " --out " + shell_quoted(out.string()) +
        " --thesis seattle --resolutions 0.1,0.2 --seeds 1 --sa-size 300 --sa-iterations 3000"
        " --compare-sigmas 0.1 --epsilon 0.04 --quiet");
    ASSERT_EQ(run.exit_code, 0) << run.err;
    const std::string report = slurp(out / "report.md");

    for (const char* heading : {"## 1. Reference sizes (Sec. 5.1)",
                                "## 2. Reducers (Fig. 5.3, 5.4)",
                                "### Table R",
                                "### Table S",
                                "## 3. Reducer execution times (Fig. 5.5, 5.6)",
                                "## 4. The main table",
                                "### Table M: log-likelihood at σ = 0.05 m",
                                "### Table M at σ = 0.1 m",
                                "### Tables 5.1/5.2: k-means iterations",
                                "### k-means seconds (Fig. 5.9)",
                                "### Tables 5.3/5.5: fuzzy k-means iterations",
                                "### Tables 5.4/5.6: fuzzy k-means minutes",
                                "## 5. Simulated annealing",
                                "## 6. Memory (Sec. 5.5, Fig. 5.15)",
                                "## 7. Likelihood against σ (Fig. 2.3)",
                                "## Thesis claims vs our measurements",
                                "rawlog-reducer experiment seattle-first-30.log",
                                "### Where this report departs from the thesis",
                                "### Fig. 3.5",
                                "### Fig. 4.2"})
        EXPECT_NE(report.find(heading), std::string::npos) << "missing: " << heading;

    // Every chart the report shows exists, is a PNG and is small.
    const std::regex image(R"(!\[[^\]]*\]\(([^)]+\.png)\))");
    int charts = 0;
    for (auto it = std::sregex_iterator(report.begin(), report.end(), image);
         it != std::sregex_iterator(); ++it, ++charts) {
        const auto png = out / (*it)[1].str();
        ASSERT_TRUE(exists(png)) << png;
        EXPECT_EQ(slurp(png).substr(1, 3), "PNG") << png;
        EXPECT_LT(file_size(png), 150u * 1024) << png;
    }
    EXPECT_EQ(charts, 13);

    // Reference sizes and Table R against learn() with the same options.
    for (const double resolution : {0.2, 0.1}) {
        const samplemap::LearnedMap gbs = samplemap::learn(log_, gbs_options(resolution));
        const std::string res = samplemap::round_trip_decimal(resolution);
        const auto sizes = row(report, "## 1. Reference sizes", res + " |");
        ASSERT_GE(sizes.size(), 2u);
        EXPECT_EQ(std::stoul(sizes[1]), gbs.model.size());
        const std::string k = std::to_string(gbs.model.size());

        // gbs, its k-means and fuzzy k-means rows of the main table (σ = 0.05 m, then 0.1 m).
        const auto main = row(report, "### Table M: log-likelihood", "gbs | " + k + " |");
        ASSERT_EQ(main.size(), 7u);
        EXPECT_NEAR(number(main[2]), gbs.report.log_likelihood, 0.051);
        samplemap::LearningOptions kmeans = gbs_options(resolution);
        kmeans.optimisers = {samplemap::Optimiser::KMeans};
        EXPECT_NEAR(number(main[3]), samplemap::learn(log_, kmeans).report.log_likelihood, 0.051);
        samplemap::LearningOptions fuzzy = gbs_options(resolution);
        fuzzy.optimisers = {samplemap::Optimiser::Fuzzy};
        EXPECT_NEAR(number(main[4]), samplemap::learn(log_, fuzzy).report.log_likelihood, 0.051);
        // At a comparison σ fuzzy k-means's ε is scaled with σ.
        fuzzy.sigma = 0.1;
        fuzzy.epsilon = 0.04 * 0.1 / 0.05;
        const auto at_01 = row(report, "### Table M at σ = 0.1 m", "gbs | " + k + " |");
        ASSERT_EQ(at_01.size(), 7u);
        EXPECT_NEAR(number(at_01[4]), samplemap::learn(log_, fuzzy).report.log_likelihood, 0.051);

        // ic (seed 0) tuned to the size: the same as learn() asked for that size.
        samplemap::LearningOptions ic = gbs_options(resolution);
        ic.reducer = samplemap::ReduceMethod::IncrementalClustering;
        ic.size = k;
        const samplemap::LearnedMap ic_map = samplemap::learn(log_, ic);
        const auto reducers = row(report, "### Table R", k + " (");
        ASSERT_EQ(reducers.size(), 7u);
        EXPECT_NEAR(number(reducers[1]), gbs.report.log_likelihood, 0.051);
        EXPECT_NEAR(number(reducers[2]), ic_map.report.log_likelihood, 0.051);
        EXPECT_NE(reducers[2].find("± 0.0"), std::string::npos) << "one seed: no spread";
        samplemap::LearningOptions fps = ic;
        fps.reducer = samplemap::ReduceMethod::FarthestPoint;
        EXPECT_NEAR(number(reducers[3]), samplemap::learn(log_, fps).report.log_likelihood, 0.051);
    }

    // The counting grid of Fig. 5.15 and the σ sweep of Fig. 2.3 (gbs at the coarser size).
    const samplemap::BoundingBox box = samplemap::bounding_box(samplemap::project(log_).points);
    const auto memory = row(report, "## 6. Memory", "0.2 |");
    ASSERT_GE(memory.size(), 2u);
    EXPECT_EQ(std::stoull(memory[1]), samplemap::grid_cells(box, 0.2).count());
    for (const double sigma : {0.02, 0.1}) {
        samplemap::LearningOptions o = gbs_options(0.2);
        o.sigma = sigma;
        const auto swept =
            row(report, "## 7. Likelihood against σ", samplemap::round_trip_decimal(sigma) + " |");
        ASSERT_GE(swept.size(), 2u);
        EXPECT_NEAR(number(swept[1]), samplemap::learn(log_, o).report.log_likelihood, 0.051);
    }

    // Annealing from fps (300 samples, seed 0) with p0 = e^-1 and the budget given.
    samplemap::LearningOptions sa;
    sa.reducer = samplemap::ReduceMethod::FarthestPoint;
    sa.size = "300";
    sa.optimisers = {samplemap::Optimiser::Annealing};
    sa.sa_iterations = 3000;
    const samplemap::LearnedMap annealed = samplemap::learn(log_, sa);
    const auto fps37 = row(report, "## 5. Simulated annealing", "fps | 37 % |");
    ASSERT_EQ(fps37.size(), 13u);
    EXPECT_EQ(std::stoul(fps37[3]), 3000u);
    EXPECT_NEAR(number(fps37[8]), annealed.report.log_likelihood, 0.051);

    // The claims table: every claim has a test and one of the four verdicts.
    const std::size_t claims = report.find("## Thesis claims vs our measurements");
    ASSERT_NE(claims, std::string::npos);
    const std::regex claim_row(
        R"(\n\| \d+ \| [^\n]*\| [^|\n]+ \| \*\*(agree|disagree|partly|inconclusive)\*\* \|)");
    const std::string tail = report.substr(claims);
    const auto count = std::distance(std::sregex_iterator(tail.begin(), tail.end(), claim_row),
                                     std::sregex_iterator());
    EXPECT_GE(count, 25);
}

TEST_F(ExperimentCli, RefusesAnUnknownThesisDatasetBeforeWriting) {
    const auto out = scratch_dir() / "refused";
    const auto run = rawlog_reducer("experiment " + shell_quoted(log_path_) + " --out " +
                                    shell_quoted(out.string()) + " --thesis bruceton --quiet");
    EXPECT_EQ(run.exit_code, 2);
    EXPECT_NE(run.err.find("--thesis"), std::string::npos) << run.err;
    EXPECT_FALSE(exists(out / "report.md"));
}

TEST_F(ExperimentCli, RefusesAMemoryBudgetTooSmallAsReduceDoes) {
    // The experiment's first stage is gbs at its coarsest resolution; reduce with those options
    // is refused for the budget, and so is the experiment, in the same words, before writing.
    const std::string seattle = samplemap::test::carmen_log("seattle");
    const auto out = scratch_dir() / "budget";
    const auto experiment = rawlog_reducer(
        "experiment " + shell_quoted(seattle) + " --out " + shell_quoted(out.string()) +
        " --resolutions 0.2,0.1 --seeds 1 --memory-budget-mb 1 --quiet");
    const auto reduce =
        rawlog_reducer("reduce " + shell_quoted(seattle) +
                       " --reducer gbs --resolution 0.2 --memory-budget-mb 1 -o " +
                       shell_quoted((scratch_dir() / "budget.samplemap").string()) + " --quiet");
    EXPECT_EQ(experiment.exit_code, 2) << experiment.err;
    EXPECT_EQ(reduce.exit_code, 2) << reduce.err;
    EXPECT_NE(experiment.err.find("--memory-budget-mb: "), std::string::npos) << experiment.err;
    // "rawlog-reducer COMMAND: PROBLEM (see rawlog-reducer COMMAND --help)"
    const auto problem = [](std::string err, const std::string& command) {
        const std::string name = "rawlog-reducer " + command;
        for (std::size_t at; (at = err.find(name)) != std::string::npos;)
            err.replace(at, name.size(), "COMMAND");
        return err;
    };
    EXPECT_EQ(problem(experiment.err, "experiment"), problem(reduce.err, "reduce"));
    EXPECT_FALSE(exists(out / "report.md"));
}

}  // namespace
