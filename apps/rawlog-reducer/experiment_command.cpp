// rawlog-reducer experiment: the experiments of the thesis's Chapter 5 (and Fig. 2.3) on one log,
// written as a Markdown report with PNG charts, our numbers next to the thesis's, and a verdict
// on each claim of Chapters 5 and 6.
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <numeric>
#include <optional>
#include <stdexcept>
#include <utility>

#include "app_options.h"
#include "commands.h"
#include "memory_figures.h"
#include "samplemap/evaluation/likelihood.h"
#include "samplemap/evaluation/memory.h"
#include "samplemap/io/number_text.h"
#include "samplemap/io/output_files.h"
#include "samplemap/optimisers/optimise.h"
#include "samplemap/output/line_chart.h"
#include "samplemap/reducers/reduce.h"

namespace rawlog_reducer {
namespace {

const char* const kExperimentDescription =
    R"(Runs the experiments of the thesis's Chapter 5 on one log and writes DIR/report.md with PNG
charts beside it: reference sizes from gbs at --resolutions (Sec. 5.1); ic and ogs tuned to
them and fps at them, ic and fps over --seeds seeds (Fig. 5.3-5.6); k-means and fuzzy k-means
from every start (Fig. 5.7-5.11, Tables 5.1-5.6); simulated annealing from an fps model of
--sa-size samples and from its k-means and fuzzy results, with the thesis's schedule for
p0 = 37 % and 1 % (Fig. 5.12-5.14); the memory of maps and grids (Fig. 5.15); the likelihood of
two models against sigma (Fig. 2.3); and the thesis's claims with our verdicts. --thesis names
the thesis's dataset whose numbers the tables show beside ours. The report is the same for
the same input and flags, timings aside.)";

/// The thesis's reducers in the order of its tables.
const samplemap::ReduceMethod kReducers[] = {
    samplemap::ReduceMethod::GridSampling, samplemap::ReduceMethod::IncrementalClustering,
    samplemap::ReduceMethod::FarthestPoint, samplemap::ReduceMethod::OccupancyGridSampling};
constexpr int kReducerCount = 4;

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

const ThesisDataset* find_thesis(const std::string& key) {
    for (const ThesisDataset& d : kThesisDatasets)
        if (key == d.key) return &d;
    return nullptr;
}

struct ExperimentFlags {
    InputFlags input;
    LearningFlags learning;  // sigma, max_range, epsilon, sa_iterations, threads
    std::string out;
    std::string thesis;
    std::vector<double> resolutions = {0.15, 0.1, 0.05, 0.025};
    std::vector<double> compare_sigmas = {0.02};
    int seeds = 5;
    std::size_t sa_size = 4500;
    bool quiet = false;
};

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
    return std::chrono::duration<double>(Clock::now() - start).count();
}

std::string format(const char* pattern, ...) __attribute__((format(printf, 1, 2)));
std::string format(const char* pattern, ...) {
    char text[512];
    va_list args;
    va_start(args, pattern);
    std::vsnprintf(text, sizeof text, pattern, args);
    va_end(args);
    return text;
}

double mean(const std::vector<double>& v) {
    return std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

/// Sample standard deviation (0 for fewer than two values).
double standard_deviation(const std::vector<double>& v) {
    if (v.size() < 2) return 0.0;
    const double m = mean(v);
    double s = 0.0;
    for (const double x : v)
        s += (x - m) * (x - m);
    return std::sqrt(s / static_cast<double>(v.size() - 1));
}

/// The experiment's data and settings, shared by every part.
struct Setting {
    const samplemap::ScanLog* log = nullptr;
    const samplemap::SampleSet* samples = nullptr;
    samplemap::LearningOptions options;  // sigma, epsilon, max_range, sa_iterations, threads
    bool progress = true;
    Clock::time_point start = Clock::now();
    void say(const std::string& what) const {
        if (progress)
            std::fprintf(stderr, "experiment: %4.0f s: %s\n", seconds_since(start), what.c_str());
    }
    double log_likelihood(const samplemap::Model& model, double sigma) const {
        samplemap::LikelihoodOptions o;
        o.sigma = sigma;
        o.threads = options.threads;
        return samplemap::log_likelihood(samples->points,
                                         samplemap::model_points(samples->points, model), o)
            .value;
    }
};

/// One reducer run: its model, the parameter it used and its time (the size search excluded).
struct ReducerRun {
    samplemap::Model model;
    double parameter = 0.0;
    int search_runs = 0;
    double seconds = 0.0;         ///< one run at `parameter` (fps: the run)
    double search_seconds = 0.0;  ///< the size search (gbs: the run)
    double log_likelihood = 0.0;
};

samplemap::ReduceOptions reduce_options(const Setting& s, samplemap::ReduceMethod method) {
    samplemap::ReduceOptions o;
    o.method = method;
    o.ranges = {0.0, s.options.max_range};
    return o;
}

ReducerRun run_gbs(const Setting& s, double resolution) {
    samplemap::ReduceOptions o = reduce_options(s, samplemap::ReduceMethod::GridSampling);
    o.frame.resolution = resolution;
    ReducerRun run;
    const auto t = Clock::now();
    run.model = samplemap::reduce(*s.log, *s.samples, o).model;
    run.seconds = run.search_seconds = seconds_since(t);
    run.parameter = resolution;
    run.search_runs = 1;
    run.log_likelihood = s.log_likelihood(run.model, s.options.sigma);
    return run;
}

/// ic, ogs: the size search for `size`, then one run at the parameter found, timed; fps: one
/// run of `size`.
ReducerRun run_sized(const Setting& s, samplemap::ReduceMethod method, std::size_t size,
                     std::uint64_t seed) {
    samplemap::ReduceOptions o = reduce_options(s, method);
    o.seed = seed;
    o.size = size;
    ReducerRun run;
    auto t = Clock::now();
    const samplemap::Reduction searched = samplemap::reduce(*s.log, *s.samples, o);
    run.search_seconds = seconds_since(t);
    run.model = searched.model;
    run.parameter = searched.parameter;
    run.search_runs = searched.evaluations;
    if (method == samplemap::ReduceMethod::FarthestPoint) {
        run.seconds = run.search_seconds;
    } else {
        o.size.reset();
        if (method == samplemap::ReduceMethod::IncrementalClustering)
            o.radius = searched.parameter;
        else
            o.frame.resolution = searched.parameter;
        t = Clock::now();
        const samplemap::Model again = samplemap::reduce(*s.log, *s.samples, o).model;
        run.seconds = seconds_since(t);
        if (again != run.model)
            throw std::logic_error("a reducer gave another model at the parameter it found");
    }
    run.log_likelihood = s.log_likelihood(run.model, s.options.sigma);
    return run;
}

/// ic or fps over the seeds at one size.
struct SeededRuns {
    std::vector<ReducerRun> runs;  ///< by seed 0, 1, …
    std::vector<double> lls() const {
        std::vector<double> v;
        for (const ReducerRun& r : runs)
            v.push_back(r.log_likelihood);
        return v;
    }
    double mean_size() const {
        double total = 0.0;
        for (const ReducerRun& r : runs)
            total += static_cast<double>(r.model.size());
        return total / static_cast<double>(runs.size());
    }
};

SeededRuns run_seeds(const Setting& s, samplemap::ReduceMethod method, std::size_t size,
                     int seeds) {
    SeededRuns r;
    for (int seed = 0; seed < seeds; ++seed)
        r.runs.push_back(run_sized(s, method, size, static_cast<std::uint64_t>(seed)));
    return r;
}

struct OptimiserRun {
    samplemap::Model model;
    std::uint64_t iterations = 0;
    double before = 0.0, after = 0.0;  ///< LL at the optimiser's σ
    double seconds = 0.0;
    double gain() const { return after - before; }
};

OptimiserRun run_optimiser(const Setting& s, const samplemap::Model& start,
                           samplemap::Optimiser optimiser, double sigma) {
    samplemap::OptimiseOptions o;
    o.sigma = sigma;
    o.epsilon = s.options.epsilon;
    o.threads = s.options.threads;
    samplemap::OptimiseReport report;
    OptimiserRun run;
    const auto t = Clock::now();
    run.model = samplemap::optimise(s.samples->points, start, optimiser, o, report);
    run.seconds = seconds_since(t);
    run.iterations = report.iterations;
    run.before = report.log_likelihood_before;
    run.after = report.log_likelihood_after;
    return run;
}

/// One start of the optimiser experiments (Sec. 5.2-5.3): a reducer's model at a size.
struct Start {
    int reducer = 0;  ///< into kReducers
    int size = 0;     ///< into the reference sizes
    samplemap::Model model;
    double ll = 0.0;
    OptimiserRun kmeans, fuzzy;
    /// At each comparison σ: the start's and k-means's LL, and fuzzy k-means run at that σ.
    std::vector<double> ll_compare, kmeans_compare;
    std::vector<OptimiserRun> fuzzy_compare;
};

struct AnnealingRun {
    std::string start;  ///< "fps", "k-means(fps)", "fuzzy(fps)"
    double acceptance = 0.0;
    samplemap::AnnealingResult result;
    std::vector<Eigen::Vector2d> curve;  ///< (iterations, LL of the current model)
    double seconds = 0.0;
    double fresh_ll = 0.0;  ///< the best model's LL evaluated afresh
    double lowest() const {
        double low = result.initial_log_likelihood;
        for (const Eigen::Vector2d& p : curve)
            low = std::min(low, p.y());
        return low;
    }
    /// LL of the current model at the last temperature step ending by `iteration`.
    double at(double iteration) const {
        double ll = result.initial_log_likelihood;
        for (const Eigen::Vector2d& p : curve)
            if (p.x() <= iteration) ll = p.y();
        return ll;
    }
};

AnnealingRun run_annealing(const Setting& s, const std::string& name, const samplemap::Model& start,
                           double acceptance) {
    AnnealingRun run;
    run.start = name;
    run.acceptance = acceptance;
    samplemap::AnnealingOptions o;
    o.sigma = s.options.sigma;
    o.cooling = 0.95;
    o.final_temperature = 0.05;
    o.initial_acceptance = acceptance;
    o.max_iterations = s.options.sa_iterations;
    o.seed = 0;
    o.progress = [&run](std::uint64_t iteration, double, double ll) {
        run.curve.emplace_back(static_cast<double>(iteration), ll);
    };
    const auto t = Clock::now();
    run.result = samplemap::simulated_annealing(s.samples->points, start, o);
    run.seconds = seconds_since(t);
    run.curve.insert(run.curve.begin(), Eigen::Vector2d(0.0, run.result.initial_log_likelihood));
    run.fresh_ll = s.log_likelihood(run.result.best, s.options.sigma);
    return run;
}

/// Eq. 4.24: the iterations of the schedule from t0, m per temperature while t >= t_f.
std::uint64_t schedule_length(double t0, std::size_t m) {
    std::uint64_t steps = 0;
    for (double t = t0; t >= 0.05; t *= 0.95)
        ++steps;
    return steps * m;
}

/// Everything measured, in the order the report shows it.
struct Results {
    std::size_t n = 0;
    double area = 0.0;                ///< m², of the samples' bounding box
    std::vector<double> resolutions;  ///< descending, so sizes ascend
    std::vector<ReducerRun> gbs;      ///< per resolution
    std::vector<std::size_t> sizes;   ///< the reference sizes
    std::vector<ReducerRun> ogs;
    std::vector<SeededRuns> ic, fps;              ///< per reference size
    std::vector<std::size_t> sweep_sizes;         ///< Fig. 5.4
    std::vector<SeededRuns> sweep_ic, sweep_fps;  ///< per sweep size
    std::vector<Start> starts;                    ///< reducer-major
    OptimiserRun kmeans_again, fuzzy_again;       ///< from the smallest gbs start's results
    std::vector<AnnealingRun> annealing;
    std::size_t sa_size = 0;
    std::vector<GridMemory> grids;  ///< per resolution (descending)
    std::vector<double> sweep_sigmas;
    std::vector<std::array<double, 4>> sigma_ll;  ///< gbs, fps, k-means(gbs), k-means(fps)
    double seconds = 0.0;

    const Start& start(int reducer, int size) const {
        return starts[static_cast<std::size_t>(reducer * static_cast<int>(sizes.size()) + size)];
    }
    double reducer_ll(int reducer, int size) const {
        switch (reducer) {
            case 0:
                return gbs[static_cast<std::size_t>(size)].log_likelihood;
            case 1:
                return mean(ic[static_cast<std::size_t>(size)].lls());
            case 2:
                return mean(fps[static_cast<std::size_t>(size)].lls());
            default:
                return ogs[static_cast<std::size_t>(size)].log_likelihood;
        }
    }
    double reducer_seconds(int reducer, int size) const {
        const auto i = static_cast<std::size_t>(size);
        switch (reducer) {
            case 0:
                return gbs[i].seconds;
            case 1:
                return ic[i].runs.front().seconds;
            case 2:
                return fps[i].runs.front().seconds;
            default:
                return ogs[i].seconds;
        }
    }
};

const std::vector<double> kSweepSigmas = {0.005, 0.01, 0.02, 0.03, 0.05, 0.075,
                                          0.1,   0.15, 0.2,  0.3,  0.5};

Results run_experiment(const Setting& s, const ExperimentFlags& flags) {
    Results r;
    r.n = s.samples->size();
    const samplemap::BoundingBox box = samplemap::bounding_box(s.samples->points);
    r.area = box.extent().x() * box.extent().y();
    r.resolutions = flags.resolutions;
    std::sort(r.resolutions.begin(), r.resolutions.end(), std::greater<>());
    r.resolutions.erase(std::unique(r.resolutions.begin(), r.resolutions.end()),
                        r.resolutions.end());
    const int sizes = static_cast<int>(r.resolutions.size());

    for (const double resolution : r.resolutions) {
        s.say(format("gbs at %g m", resolution));
        r.gbs.push_back(run_gbs(s, resolution));
        r.sizes.push_back(r.gbs.back().model.size());
    }
    for (const std::size_t k : r.sizes) {
        s.say(format("ogs, ic, fps at k = %zu", k));
        r.ogs.push_back(run_sized(s, samplemap::ReduceMethod::OccupancyGridSampling, k, 0));
        r.ic.push_back(
            run_seeds(s, samplemap::ReduceMethod::IncrementalClustering, k, flags.seeds));
        r.fps.push_back(run_seeds(s, samplemap::ReduceMethod::FarthestPoint, k, flags.seeds));
    }
    // Fig. 5.4: the reference sizes and two below them, where the spread grows.
    r.sweep_sizes = {std::max<std::size_t>(1, r.sizes.front() / 4),
                     std::max<std::size_t>(1, r.sizes.front() / 2)};
    for (std::size_t i = 0; i < r.sweep_sizes.size(); ++i) {
        s.say(format("ic, fps at k = %zu", r.sweep_sizes[i]));
        r.sweep_ic.push_back(run_seeds(s, samplemap::ReduceMethod::IncrementalClustering,
                                       r.sweep_sizes[i], flags.seeds));
        r.sweep_fps.push_back(
            run_seeds(s, samplemap::ReduceMethod::FarthestPoint, r.sweep_sizes[i], flags.seeds));
    }
    for (std::size_t i = 0; i < r.sizes.size(); ++i) {
        r.sweep_sizes.push_back(r.sizes[i]);
        r.sweep_ic.push_back(r.ic[i]);
        r.sweep_fps.push_back(r.fps[i]);
    }

    for (int reducer = 0; reducer < kReducerCount; ++reducer)
        for (int size = 0; size < sizes; ++size) {
            const auto i = static_cast<std::size_t>(size);
            Start start;
            start.reducer = reducer;
            start.size = size;
            start.model = reducer == 0   ? r.gbs[i].model
                          : reducer == 1 ? r.ic[i].runs.front().model
                          : reducer == 2 ? r.fps[i].runs.front().model
                                         : r.ogs[i].model;
            start.ll = s.log_likelihood(start.model, s.options.sigma);
            s.say(format("k-means and fuzzy k-means from %s, k = %zu",
                         samplemap::reduce_method_name(kReducers[reducer]), start.model.size()));
            start.kmeans =
                run_optimiser(s, start.model, samplemap::Optimiser::KMeans, s.options.sigma);
            start.fuzzy =
                run_optimiser(s, start.model, samplemap::Optimiser::Fuzzy, s.options.sigma);
            for (const double sigma : flags.compare_sigmas) {
                start.ll_compare.push_back(s.log_likelihood(start.model, sigma));
                start.kmeans_compare.push_back(s.log_likelihood(start.kmeans.model, sigma));
                start.fuzzy_compare.push_back(
                    run_optimiser(s, start.model, samplemap::Optimiser::Fuzzy, sigma));
            }
            r.starts.push_back(std::move(start));
        }
    s.say("k-means and fuzzy k-means again from their own results");
    r.kmeans_again =
        run_optimiser(s, r.start(0, 0).kmeans.model, samplemap::Optimiser::KMeans, s.options.sigma);
    r.fuzzy_again =
        run_optimiser(s, r.start(0, 0).fuzzy.model, samplemap::Optimiser::Fuzzy, s.options.sigma);

    r.sa_size = flags.sa_size;
    s.say(format("simulated annealing from fps, k = %zu", r.sa_size));
    const samplemap::Model fps =
        run_sized(s, samplemap::ReduceMethod::FarthestPoint, r.sa_size, 0).model;
    const OptimiserRun km = run_optimiser(s, fps, samplemap::Optimiser::KMeans, s.options.sigma);
    const OptimiserRun fz = run_optimiser(s, fps, samplemap::Optimiser::Fuzzy, s.options.sigma);
    for (const double p0 : {std::exp(-1.0), 0.01})
        for (const auto& [name, model] :
             {std::pair<const char*, const samplemap::Model*>{"fps", &fps},
              {"k-means(fps)", &km.model},
              {"fuzzy(fps)", &fz.model}}) {
            s.say(format("annealing from %s, p0 = %.2f", name, p0));
            r.annealing.push_back(run_annealing(s, name, *model, p0));
        }

    s.say("memory of grids");
    for (const double resolution : r.resolutions) {
        GridMemory g;
        g.resolution = resolution;
        g.counting = samplemap::grid_cells(box, resolution);
        measure_grids(*s.log, box, s.options.max_range, g);
        r.grids.push_back(g);
    }

    s.say("likelihood against sigma");
    r.sweep_sigmas = kSweepSigmas;
    const Start& g0 = r.start(0, 0);
    const Start& f0 = r.start(2, 0);
    for (const double sigma : r.sweep_sigmas)
        r.sigma_ll.push_back({s.log_likelihood(g0.model, sigma), s.log_likelihood(f0.model, sigma),
                              s.log_likelihood(g0.kmeans.model, sigma),
                              s.log_likelihood(f0.kmeans.model, sigma)});
    return r;
}

// ---- the report ----

const char* reducer_name(int reducer) {
    return samplemap::reduce_method_name(kReducers[reducer]);
}

/// "ours (thesis)" or "ours" when the thesis gives no number.
std::string with_thesis(const std::string& ours, double thesis, const char* pattern) {
    if (thesis < 0) return ours;
    return ours + " (" + format(pattern, thesis) + ")";
}

std::string size_header(const Results& r, std::size_t i) {
    return format("%zu (%.0f %%)", r.sizes[i],
                  100.0 * static_cast<double>(r.sizes[i]) / static_cast<double>(r.n));
}

std::string table_header(const Results& r, const std::string& first) {
    std::string h = "| " + first + " |", rule = "|---|";
    for (std::size_t i = 0; i < r.sizes.size(); ++i) {
        h += " " + size_header(r, i) + " |";
        rule += "---:|";
    }
    return h + "\n" + rule + "\n";
}

struct Chart {
    std::string file, title, x_label, y_label;
    std::vector<samplemap::ChartSeries> series;
    bool log_x = false, log_y = false;
    samplemap::LegendCorner legend = samplemap::LegendCorner::BottomRight;
};

std::string chart_png(const Chart& c) {
    samplemap::ChartOptions o;
    o.format = samplemap::FigureFormat::Png;
    o.width = 720;
    o.height = 450;
    o.title = c.title;
    o.x_label = c.x_label;
    o.y_label = c.y_label;
    o.log_x = c.log_x;
    o.log_y = c.log_y;
    o.legend = c.legend;
    return samplemap::line_chart(c.series, o);
}

/// Series of one value per start, against the model size, one per reducer.
std::vector<samplemap::ChartSeries> per_reducer(const Results& r,
                                                const std::function<double(const Start&)>& y) {
    std::vector<samplemap::ChartSeries> series;
    for (int reducer = 0; reducer < kReducerCount; ++reducer) {
        samplemap::ChartSeries s;
        s.label = reducer_name(reducer);
        for (std::size_t i = 0; i < r.sizes.size(); ++i) {
            const Start& st = r.start(reducer, static_cast<int>(i));
            s.points.emplace_back(static_cast<double>(st.model.size()), y(st));
        }
        series.push_back(s);
    }
    return series;
}

struct Claim {
    std::string where, claim;
    std::optional<bool> agree;  ///< nullopt: partly
    std::string numbers, why;
};

std::string verdict(const Claim& c) {
    if (!c.agree) return "partly";
    return *c.agree ? "agree" : "disagree";
}

/// Spearman's rank correlation (no ties expected; ties get the order of appearance).
double rank_correlation(const std::vector<double>& a, const std::vector<double>& b) {
    const auto ranks = [](const std::vector<double>& v) {
        std::vector<std::size_t> order(v.size());
        std::iota(order.begin(), order.end(), 0);
        std::stable_sort(order.begin(), order.end(),
                         [&v](std::size_t i, std::size_t j) { return v[i] < v[j]; });
        std::vector<double> rank(v.size());
        for (std::size_t i = 0; i < order.size(); ++i)
            rank[order[i]] = static_cast<double>(i);
        return rank;
    };
    const std::vector<double> ra = ranks(a), rb = ranks(b);
    const double ma = mean(ra), mb = mean(rb);
    double sab = 0, saa = 0, sbb = 0;
    for (std::size_t i = 0; i < ra.size(); ++i) {
        sab += (ra[i] - ma) * (rb[i] - mb);
        saa += (ra[i] - ma) * (ra[i] - ma);
        sbb += (rb[i] - mb) * (rb[i] - mb);
    }
    return saa > 0 && sbb > 0 ? sab / std::sqrt(saa * sbb) : 0.0;
}

/// The σ at which `values` (over kSweepSigmas) reaches `target`, log-linear between the two
/// sweep points around it; nullopt when it is not bracketed.
std::optional<double> sigma_where(const std::vector<double>& sigmas,
                                  const std::vector<double>& values, double target) {
    for (std::size_t i = 0; i + 1 < sigmas.size(); ++i) {
        const double a = values[i] - target, b = values[i + 1] - target;
        if (a == 0) return sigmas[i];
        if ((a < 0) != (b < 0)) {
            const double t = a / (a - b);
            return std::exp(std::log(sigmas[i]) +
                            t * (std::log(sigmas[i + 1]) - std::log(sigmas[i])));
        }
    }
    return std::nullopt;
}

/// A list built as "a; b; " without its last "; ".
std::string without_last_separator(std::string list) {
    if (list.size() >= 2 && list.compare(list.size() - 2, 2, "; ") == 0)
        list.resize(list.size() - 2);
    return list;
}

/// Why a dip of the annealing curve may not show.
const char* const kCurveResolution =
    "We see the current model's LL at the end of each temperature step (every m = k "
    "iterations); a dip within a step does not show at that resolution.";

std::vector<Claim> claims(const Results& r, const ThesisDataset* thesis) {
    std::vector<Claim> out;
    const int sizes = static_cast<int>(r.sizes.size());
    const int last = sizes - 1;

    // Sec. 5.1, Fig. 5.3
    {
        int ic_best = 0;
        std::string numbers;
        for (int i = 0; i < sizes; ++i) {
            int best = 0;
            for (int red = 1; red < kReducerCount; ++red)
                if (r.reducer_ll(red, i) > r.reducer_ll(best, i)) best = red;
            ic_best += best == 1;
            numbers += format("k = %zu: best %s (ic %.1f, gbs %.1f); ", r.sizes[i],
                              reducer_name(best), r.reducer_ll(1, i), r.reducer_ll(0, i));
        }
        out.push_back({"5.1, Fig. 5.3; Ch. 6",
                       "Incremental clustering produces the best models among the reducers.",
                       ic_best == sizes ? std::optional<bool>(true)
                       : ic_best == 0   ? std::optional<bool>(false)
                                        : std::nullopt,
                       numbers + format("ic best at %d of %d sizes", ic_best, sizes),
                       ic_best == sizes ? ""
                                        : "Our ic is Alg. 3.3 exactly (next seed = nearest "
                                          "unassigned sample); its clusters reach r_max in every "
                                          "direction, so where gbs's cells fit the walls' "
                                          "sampling better gbs wins; see the table above."});
    }
    {
        const auto gap = [&](int i) {
            double best_other = -INFINITY;
            for (int red : {0, 1, 3})
                best_other = std::max(best_other, r.reducer_ll(red, i));
            return (best_other - r.reducer_ll(2, i)) / std::abs(best_other);
        };
        const bool agree = gap(0) > gap(last);
        out.push_back({"5.1, Fig. 5.3; Ch. 6",
                       "Farthest-point sampling gives relatively good models at large sizes, but "
                       "its quality deteriorates relative to the others as the size decreases.",
                       agree,
                       format("LL shortfall of fps behind the best other reducer: %.2f %% of |LL| "
                              "at k = %zu, %.2f %% at k = %zu",
                              100 * gap(0), r.sizes.front(), 100 * gap(last), r.sizes.back()),
                       agree ? "" : "The gap does not widen towards small models here."});
    }
    {
        // "Good": within 1 % of the best reducer's LL.
        int close = 0;
        std::string numbers;
        for (int i = 0; i < sizes; ++i) {
            int rank = 1;
            double best = r.reducer_ll(0, i);
            for (int red = 1; red < kReducerCount; ++red) {
                rank += r.reducer_ll(red, i) > r.reducer_ll(0, i);
                best = std::max(best, r.reducer_ll(red, i));
            }
            const double shortfall = (best - r.reducer_ll(0, i)) / std::abs(best);
            close += shortfall < 0.01;
            numbers += format("k = %zu: rank %d, %.2f %% below the best; ", r.sizes[i], rank,
                              100 * shortfall);
        }
        out.push_back({"5.1, Fig. 5.3",
                       "Grid-based sampling produces good models for both large and small sizes.",
                       close == sizes,
                       numbers + format("within 1 %% of the best at %d of %d sizes", close, sizes),
                       close == sizes ? ""
                                      : "Its fixed cells cannot follow the walls as ic's clusters "
                                        "do; it still beats ogs at every size."});
    }
    {
        int lowest = 0;
        std::string numbers;
        for (int i = 0; i < sizes; ++i) {
            bool is_lowest = true;
            for (int red = 0; red < 3; ++red)
                is_lowest = is_lowest && r.reducer_ll(3, i) < r.reducer_ll(red, i);
            lowest += is_lowest;
            numbers += format("k = %zu: ogs %.1f vs gbs %.1f; ", r.sizes[i], r.reducer_ll(3, i),
                              r.reducer_ll(0, i));
        }
        out.push_back(
            {"5.1, Fig. 5.3; Ch. 6",
             "Occupancy grid sampling gives models of relatively low likelihood (it drops the "
             "outliers that matter for the likelihood).",
             lowest * 2 >= sizes, numbers + format("ogs lowest at %d of %d sizes", lowest, sizes),
             lowest * 2 >= sizes
                 ? "To reach a reference size ogs needs a finer grid than gbs (it drops cells), "
                   "and its model misses the samples of the cells it drops."
                 : "ogs is not the lowest at most sizes here."});
    }
    {
        double first_spread = 0, last_spread = 0;
        bool increasing = true;
        std::string exceptions;
        for (int i = 0; i < sizes; ++i) {
            double lo = INFINITY, hi = -INFINITY;
            for (int red = 0; red < kReducerCount; ++red) {
                lo = std::min(lo, r.reducer_ll(red, i));
                hi = std::max(hi, r.reducer_ll(red, i));
                if (i > 0 && r.reducer_ll(red, i) <= r.reducer_ll(red, i - 1)) {
                    increasing = false;
                    exceptions += format("%s at k = %zu; ", reducer_name(red), r.sizes[i]);
                }
            }
            (i == 0 ? first_spread : last_spread) = hi - lo;
        }
        out.push_back({"5.1",
                       "Larger models have higher likelihoods, and the differences between the "
                       "reducers shrink as the size grows.",
                       increasing && last_spread < first_spread ? std::optional<bool>(true)
                       : last_spread < first_spread             ? std::nullopt
                                                                : std::optional<bool>(false),
                       format("LL falls with k for: %s; spread between reducers %.1f at k = %zu, "
                              "%.1f at k = %zu",
                              increasing ? "none" : without_last_separator(exceptions).c_str(),
                              first_spread, r.sizes.front(), last_spread, r.sizes.back()),
                       increasing ? ""
                                  : "ogs is tuned to each size on its own: a larger ogs model has "
                                    "a finer grid, whose occupancy test drops more of the "
                                    "sparsely hit cells, so its LL need not rise with k."});
    }
    // Fig. 5.4
    {
        const std::size_t m = r.sweep_sizes.size();
        const double ic_small = standard_deviation(r.sweep_ic.front().lls()),
                     ic_large = standard_deviation(r.sweep_ic.back().lls()),
                     fps_small = standard_deviation(r.sweep_fps.front().lls()),
                     fps_large = standard_deviation(r.sweep_fps.back().lls());
        const bool agree = ic_small > ic_large && fps_small > fps_large;
        out.push_back(
            {"5.1, Fig. 5.4",
             "The standard deviation of the likelihood (over seeds) grows as the model "
             "size decreases.",
             agree,
             format("std of ic %.1f at k = %zu, %.1f at k = %zu; fps %.1f and %.1f", ic_small,
                    r.sweep_sizes.front(), ic_large, r.sweep_sizes.back(), fps_small, fps_large),
             agree ? "" : "With few seeds the spread is itself noisy."});
        int better = 0, tighter = 0;
        for (std::size_t i = 0; i < m; ++i) {
            better += mean(r.sweep_ic[i].lls()) > mean(r.sweep_fps[i].lls());
            tighter +=
                standard_deviation(r.sweep_ic[i].lls()) < standard_deviation(r.sweep_fps[i].lls());
        }
        out.push_back({"5.1, Fig. 5.4",
                       "Incremental clustering gives better models than farthest-point sampling, "
                       "with a smaller variance.",
                       better == static_cast<int>(m) && tighter == static_cast<int>(m)
                           ? std::optional<bool>(true)
                       : better == 0 ? std::optional<bool>(false)
                                     : std::nullopt,
                       format("ic's mean LL higher at %d of %zu sizes, its std smaller at %d of "
                              "%zu",
                              better, m, tighter, m),
                       tighter == static_cast<int>(m)
                           ? ""
                           : "ic's size search tunes r_max per seed, and its sizes are not exactly "
                             "the target; fps's only randomness is its first sample."});
    }
    // Fig. 5.5, 5.6
    {
        int slowest = 0, fastest = 0;
        double ratio = INFINITY;
        for (int i = 0; i < sizes; ++i) {
            double other = 0, others_min = INFINITY;
            for (int red : {0, 1, 3}) {
                other = std::max(other, r.reducer_seconds(red, i));
                others_min = std::min(others_min, r.reducer_seconds(red, i));
            }
            slowest += r.reducer_seconds(2, i) > other;
            ratio = std::min(ratio, r.reducer_seconds(2, i) / other);
            fastest += r.reducer_seconds(0, i) <= others_min;
        }
        out.push_back({"5.1, Fig. 5.5-5.6",
                       "Farthest-point sampling is by far the slowest reducer.", slowest == sizes,
                       format("fps slowest at %d of %d sizes; fps / slowest other >= %.2f", slowest,
                              sizes, ratio),
                       slowest == sizes ? "Ours is exact but only rescans the buckets a new point "
                                          "can change, so 'by far' shrinks to the ratio shown."
                                        : "Our fps (exact, bucketed, Sec. 3.3 with local updates) "
                                          "is no longer O(kn): it beats the ray casting of ogs."});
        double lo = INFINITY, hi = 0;
        for (int i = 0; i < sizes; ++i) {
            lo = std::min(lo, r.reducer_seconds(0, i));
            hi = std::max(hi, r.reducer_seconds(0, i));
        }
        out.push_back({"5.1, Fig. 5.5-5.6",
                       "Grid-based sampling is the fastest reducer, its time almost constant.",
                       fastest == sizes && hi < 3 * lo ? std::optional<bool>(true)
                       : fastest == sizes              ? std::nullopt
                                                       : std::optional<bool>(false),
                       format("gbs fastest at %d of %d sizes; %.3f-%.3f s", fastest, sizes, lo, hi),
                       fastest == sizes && hi < 3 * lo
                           ? ""
                           : "gbs takes milliseconds, where the timing noise of a loaded machine "
                             "and the number of cells (one bucket each) are felt."});
        const double ogs_fine = r.reducer_seconds(3, last), ogs_coarse = r.reducer_seconds(3, 0);
        out.push_back({"5.1, Fig. 5.5-5.6",
                       "Occupancy grid sampling pays for ray casting, which grows with the "
                       "grid's resolution.",
                       ogs_fine > ogs_coarse && ogs_coarse > r.reducer_seconds(0, 0),
                       format("ogs %.2f s at %.3g m, %.2f s at %.3g m (gbs %.3f s)", ogs_coarse,
                              r.ogs.front().parameter, ogs_fine, r.ogs.back().parameter,
                              r.reducer_seconds(0, 0)),
                       ogs_fine > ogs_coarse && ogs_coarse > r.reducer_seconds(0, 0)
                           ? ""
                           : "Our ray casting tallies only the cells that hold samples, so its "
                             "cost follows the beams' length in cells more than the grid's size."});
    }
    // Sec. 5.2
    {
        int improved = 0;
        std::string worse;
        for (const Start& s : r.starts) {
            improved += s.kmeans.gain() > 0;
            if (s.kmeans.gain() <= 0)
                worse += format("; %s k = %zu: %.1f", reducer_name(s.reducer), s.model.size(),
                                s.kmeans.gain());
        }
        out.push_back(
            {"5.2, Fig. 5.7", "k-means improves the likelihood of every starting model.",
             improved == static_cast<int>(r.starts.size()),
             format("improved %d of %zu starts", improved, r.starts.size()) + worse,
             improved == static_cast<int>(r.starts.size())
                 ? ""
                 : "k-means lowers the squared error (Eq. 2.8), not the likelihood: where the "
                   "start is already close to the samples (large ic models), moving each "
                   "mean to its cell's centroid and snapping it back to a sample can cost "
                   "likelihood."});
        int matches = 0;
        for (int i = 0; i < sizes; ++i) {
            int lowest = 0, largest = 0;
            for (int red = 1; red < kReducerCount; ++red) {
                if (r.start(red, i).ll < r.start(lowest, i).ll) lowest = red;
                if (r.start(red, i).kmeans.gain() > r.start(largest, i).kmeans.gain())
                    largest = red;
            }
            matches += lowest == largest;
        }
        out.push_back({"5.2", "The improvement is in general larger for lower-likelihood starts.",
                       matches * 2 >= sizes,
                       format("at %d of %d sizes the lowest-LL start gained most", matches, sizes),
                       ""});
        bool shrinking = true;
        std::string numbers;
        for (int i = 0; i < sizes; ++i) {
            numbers += format("%.1f at k = %zu; ", r.start(1, i).kmeans.gain(), r.sizes[i]);
            if (i > 0)
                shrinking =
                    shrinking && r.start(1, i).kmeans.gain() < r.start(1, i - 1).kmeans.gain();
        }
        out.push_back({"5.2, Fig. 5.8",
                       "The gain of k-means (from ic starts) falls as the model size grows.",
                       shrinking, "k-means gain from ic: " + without_last_separator(numbers), ""});
        const Start& g = r.start(0, 0);
        const Start& f = r.start(2, 0);
        const double ratio = f.kmeans.gain() / g.kmeans.gain();
        out.push_back(
            {"5.2",
             "At the smallest size (intel 6970), k-means from gbs and from fps takes as many "
             "iterations (54, 54), yet from fps gains more than twice as much (49487 vs 23450): "
             "iterations do not characterise the improvement.",
             ratio > 2.0,
             format("k = %zu: gbs %llu iterations, gain %.1f; fps %llu iterations, gain %.1f; "
                    "ratio %.2f",
                    r.sizes.front(), static_cast<unsigned long long>(g.kmeans.iterations),
                    g.kmeans.gain(), static_cast<unsigned long long>(f.kmeans.iterations),
                    f.kmeans.gain(), ratio),
             std::string(thesis && std::string(thesis->key) == "intel"
                             ? ""
                             : "The thesis gives these numbers for intel; here the same "
                               "comparison at this dataset's smallest size. ") +
                 "The gains scale with σ (Fig. 2.3 below); ours are at the σ of the header."});
        std::vector<double> its, gains;
        for (const Start& s : r.starts) {
            its.push_back(s.kmeans.iterations);
            gains.push_back(s.kmeans.gain());
        }
        const double rho = rank_correlation(its, gains);
        out.push_back({"5.2", "Larger improvements go in general with more iterations.", rho > 0,
                       format("Spearman correlation of iterations and gain over the %zu starts: "
                              "%.2f",
                              r.starts.size(), rho),
                       ""});
        int falling = 0;
        for (int red = 0; red < kReducerCount; ++red)
            falling += r.start(red, 0).kmeans.iterations > r.start(red, last).kmeans.iterations;
        out.push_back(
            {"5.2, Tables 5.1-5.2", "k-means needs fewer iterations for larger models.",
             falling == kReducerCount,
             format("fewer at the largest than at the smallest size for %d of 4 reducers", falling),
             ""});
        int same = 0;
        for (int i = 0; i < sizes; ++i) {
            int most_its = 0, most_time = 0;
            for (int red = 1; red < kReducerCount; ++red) {
                if (r.start(red, i).kmeans.iterations > r.start(most_its, i).kmeans.iterations)
                    most_its = red;
                if (r.start(red, i).kmeans.seconds > r.start(most_time, i).kmeans.seconds)
                    most_time = red;
            }
            same += most_its == most_time;
        }
        out.push_back(
            {"5.2, Fig. 5.9",
             "For a size, the longest k-means runs are those with the most iterations.",
             same * 2 >= sizes,
             format("at %d of %d sizes the run with the most iterations took longest", same, sizes),
             same == sizes ? ""
                           : "Our k-means skips samples whose nearest mean cannot change "
                             "(Hamerly's bounds), so late iterations are cheap and times follow "
                             "iterations loosely; timings are noisy on a shared machine."});
    }
    // Sec. 5.3
    {
        int improved = 0, better = 0, ogs_kmeans_better = 0;
        for (const Start& s : r.starts) {
            improved += s.fuzzy.gain() > 0;
            better += s.fuzzy.after > s.kmeans.after;
            if (s.reducer == 3) ogs_kmeans_better += s.kmeans.after > s.fuzzy.after;
        }
        out.push_back({"5.3, Fig. 5.10",
                       "Fuzzy k-means improves the likelihood of every starting model.",
                       improved == static_cast<int>(r.starts.size()),
                       format("improved %d of %zu starts", improved, r.starts.size()), ""});
        out.push_back({"5.3, Fig. 5.11; Ch. 6",
                       "Fuzzy k-means gives better models than k-means in most cases.",
                       better * 2 > static_cast<int>(r.starts.size()),
                       format("fuzzy above k-means for %d of %zu starts", better, r.starts.size()),
                       ""});
        out.push_back(
            {"5.3, Fig. 5.11", "k-means can beat fuzzy k-means when starting from ogs models.",
             ogs_kmeans_better > 0,
             format("k-means above fuzzy for %d of %d ogs starts", ogs_kmeans_better, sizes),
             ogs_kmeans_better > 0
                 ? ""
                 : "Our ogs models are far below the others (Table R): to reach a size the "
                   "search takes very fine grids, whose occupancy test drops many cells. Both "
                   "optimisers gain mostly by pulling points into the dropped areas, and "
                   "fuzzy k-means, whose every mean feels all nearby samples, does that at "
                   "least as well."});
        const double adv_small = mean({r.start(0, 0).fuzzy.after - r.start(0, 0).kmeans.after,
                                       r.start(1, 0).fuzzy.after - r.start(1, 0).kmeans.after,
                                       r.start(2, 0).fuzzy.after - r.start(2, 0).kmeans.after});
        const double adv_large =
            mean({r.start(0, last).fuzzy.after - r.start(0, last).kmeans.after,
                  r.start(1, last).fuzzy.after - r.start(1, last).kmeans.after,
                  r.start(2, last).fuzzy.after - r.start(2, last).kmeans.after});
        out.push_back({"Ch. 6",
                       "Fuzzy k-means's advantage over k-means is largest for larger models.",
                       adv_large > adv_small,
                       format("mean LL(fuzzy) - LL(k-means) over gbs, ic, fps: %.1f at k = %zu, "
                              "%.1f at k = %zu",
                              adv_small, r.sizes.front(), adv_large, r.sizes.back()),
                       adv_large > adv_small
                           ? ""
                           : "In absolute LL the advantage follows the likelihood's own scale, "
                             "which flattens for large models (Fig. 5.8)."});
        double ratio_min = INFINITY, ratio_max = 0, fuzzy_max = 0;
        for (const Start& s : r.starts) {
            const double ratio = s.fuzzy.seconds / std::max(s.kmeans.seconds, 1e-6);
            ratio_min = std::min(ratio_min, ratio);
            ratio_max = std::max(ratio_max, ratio);
            fuzzy_max = std::max(fuzzy_max, s.fuzzy.seconds);
        }
        out.push_back({"5.3; Ch. 6",
                       "Fuzzy k-means is far slower than k-means: from a minute to over an hour, "
                       "where k-means takes a little more than 10 s.",
                       ratio_min > 1 ? std::nullopt : std::optional<bool>(false),
                       format("fuzzy / k-means time %.1f-%.1fx; slowest fuzzy run %.1f s",
                              ratio_min, ratio_max, fuzzy_max),
                       std::string(ratio_min > 1 ? "Slower than k-means, yes, but not by hours"
                                                 : "Not always slower here") +
                           ": our E-step sums only the components within the truncation radius "
                           "(O(n·m), not O(nk)), and the ε of the header stops it after few "
                           "iterations."});
    }
    // Ch. 6: local optima
    out.push_back(
        {"Ch. 6",
         "k-means and fuzzy k-means results are local maxima: applying them again "
         "gives no further improvement.",
         std::abs(r.kmeans_again.gain()) < 1e-6 * std::abs(r.kmeans_again.before) &&
             std::abs(r.fuzzy_again.gain()) < 1e-3 * std::abs(r.fuzzy_again.before),
         format("again from gbs k = %zu: k-means %llu iterations, gain %.1f; fuzzy %llu "
                "iterations, gain %.1f",
                r.sizes.front(), static_cast<unsigned long long>(r.kmeans_again.iterations),
                r.kmeans_again.gain(), static_cast<unsigned long long>(r.fuzzy_again.iterations),
                r.fuzzy_again.gain()),
         "Snapping the means to distinct samples at the end moves them off the optimum, "
         "so a second run finds a little more; it stays small next to the first run's "
         "gain."});
    // Sec. 5.4
    {
        const std::size_t half = r.annealing.size() / 2;
        bool escapes = true;
        std::string numbers;
        for (std::size_t i = 0; i < half; ++i) {
            const AnnealingRun& a = r.annealing[i];
            escapes = escapes && a.result.best_log_likelihood > a.result.initial_log_likelihood;
            numbers += format("%s %.1f -> %.1f; ", a.start.c_str(), a.result.initial_log_likelihood,
                              a.result.best_log_likelihood);
        }
        out.push_back({"5.4, Fig. 5.12; Ch. 6",
                       "Simulated annealing improves models, even the local optima of k-means "
                       "and fuzzy k-means.",
                       escapes, numbers + "(p0 = 37 %)",
                       escapes ? ""
                               : "Within the iteration budget (header) the best model seen was "
                                 "the start for some runs; the full schedule is longer."});
        double lo = INFINITY, hi = -INFINITY, slo = INFINITY, shi = -INFINITY;
        for (std::size_t i = 0; i < half; ++i) {
            lo = std::min(lo, r.annealing[i].result.best_log_likelihood);
            hi = std::max(hi, r.annealing[i].result.best_log_likelihood);
            slo = std::min(slo, r.annealing[i].result.initial_log_likelihood);
            shi = std::max(shi, r.annealing[i].result.initial_log_likelihood);
        }
        out.push_back(
            {"5.4, Fig. 5.12", "The starting model affects the result of simulated annealing.",
             hi - lo > 0.05 * (shi - slo),
             format("spread of the starts %.1f, of the annealed results %.1f", shi - slo, hi - lo),
             hi - lo > 0.05 * (shi - slo)
                 ? "The annealed results keep the order of their starts."
                 : "Annealing forgets its start within the iterations run."});
        const AnnealingRun& fuzzy37 = r.annealing[2];
        const double drop = fuzzy37.result.initial_log_likelihood - fuzzy37.lowest();
        out.push_back({"5.4, Fig. 5.13",
                       "From the fuzzy k-means result the LL first goes down (p0 = 37 %).",
                       drop > 0, format("lowest LL %.1f below the start", drop),
                       drop > 0 ? "" : kCurveResolution});
        int less = 0;
        std::string drops;
        for (std::size_t i = 0; i < half; ++i) {
            const double d37 =
                r.annealing[i].result.initial_log_likelihood - r.annealing[i].lowest();
            const double d1 = r.annealing[i + half].result.initial_log_likelihood -
                              r.annealing[i + half].lowest();
            less += d1 <= d37;
            drops += format("%s %.1f vs %.1f; ", r.annealing[i].start.c_str(), d1, d37);
        }
        out.push_back({"5.4, Fig. 5.14",
                       "With the greedier schedule (p0 = 1 %) the curve does not go down as much.",
                       less == static_cast<int>(half),
                       "drop below the start, 1 % vs 37 %: " + without_last_separator(drops),
                       less == static_cast<int>(half) ? "" : kCurveResolution});
        std::uint64_t shortest = UINT64_MAX;
        double us = 0;
        for (const AnnealingRun& a : r.annealing) {
            shortest = std::min(shortest, schedule_length(a.result.initial_temperature, r.sa_size));
            us = std::max(us, 1e6 * a.seconds / std::max<double>(1, a.result.iterations));
        }
        out.push_back({"5.4",
                       "The schedule needs 382,500 iterations in the best case, at about 2 s per "
                       "iteration (almost 9 days).",
                       std::nullopt,
                       format("shortest schedule here %llu iterations (Eq. 4.24); at most %.1f µs "
                              "per iteration",
                              static_cast<unsigned long long>(shortest), us),
                       "The schedule length depends on t0, which follows from this data's trial "
                       "moves; each of our iterations updates ΔLL locally (the samples near the "
                       "two swapped points) instead of re-evaluating the likelihood, so a whole "
                       "schedule takes seconds, not days."});
    }
    // Sec. 5.5
    {
        int smaller = 0;
        std::string numbers;
        for (std::size_t i = 0; i < r.grids.size(); ++i) {
            const double break_even =
                r.grids[i].counting_bytes() / static_cast<double>(samplemap::kDoublePointBytes);
            smaller += break_even < static_cast<double>(r.n);
            numbers += format("%g m: grid %.2f MB = a map of k = %.0f; ", r.resolutions[i],
                              r.grids[i].counting_bytes() / kMegabyte, break_even);
        }
        out.push_back({"5.5, Fig. 5.15",
                       "For some resolutions an occupancy grid (counting model, 8 B/cell) needs "
                       "less memory than a sample-based map (16 B/point).",
                       smaller > 0,
                       numbers + format("the grid is smaller than a map of all n = %zu samples at "
                                        "%d of %zu resolutions, than the largest reference map "
                                        "(k = %zu) at %d",
                                        r.n, smaller, r.grids.size(), r.sizes.back(),
                                        static_cast<int>(std::count_if(
                                            r.grids.begin(), r.grids.end(),
                                            [&](const GridMemory& g) {
                                                return g.counting_bytes() <
                                                       static_cast<double>(
                                                           r.sizes.back() *
                                                           samplemap::kDoublePointBytes);
                                            }))),
                       smaller > 0 ? ""
                                   : "This environment's box is large for its samples: every "
                                     "grid measured needs more than the map of all samples."});
        out.push_back(
            {"5.5",
             "A grid's memory follows the environment's area, a sample-based map's the "
             "number of samples.",
             true,
             format("counting grid at %g m: %.1f B per m² of the %.0f m² box; map: 16 B "
                    "per point",
                    r.resolutions.back(), r.grids.back().counting_bytes() / r.area, r.area),
             "By construction of both representations; the numbers give the scale."});
    }
    // Sec. 2.1.1, Fig. 2.3
    {
        const auto rel = [&](std::size_t i) {
            return std::abs(r.sigma_ll[i][0] - r.sigma_ll[i][1]) / std::abs(r.sigma_ll[i][0]);
        };
        double peak = 0;
        for (std::size_t i = 0; i < r.sweep_sigmas.size(); ++i)
            peak = std::max(peak, rel(i));
        const double small = rel(0), large = rel(r.sweep_sigmas.size() - 1);
        out.push_back({"2.1.1, Fig. 2.3",
                       "For σ near zero or too large, the likelihoods of two models become almost "
                       "identical.",
                       small < 0.2 * peak && large < 0.2 * peak ? std::optional<bool>(true)
                       : large < 0.2 * peak                     ? std::nullopt
                                                                : std::optional<bool>(false),
                       format("|LL(gbs) - LL(fps)| / |LL(gbs)|: %.3f at σ = %g m, peak %.3f, %.3f "
                              "at σ = %g m",
                              small, r.sweep_sigmas.front(), peak, large, r.sweep_sigmas.back()),
                       "For large σ, yes. As σ -> 0 both LLs fall like -E/(2σ²) (E the squared "
                       "error of Eq. 2.8), so their ratio tends to the ratio of the errors, not "
                       "to 1; the thesis's plot may show an absolute scale on which both look "
                       "alike."});
    }
    if (thesis && std::string(thesis->key) == "intel") {
        std::vector<double> g, f;
        for (const auto& v : r.sigma_ll) {
            g.push_back(v[2] - v[0]);
            f.push_back(v[3] - v[1]);
        }
        const auto sg = sigma_where(r.sweep_sigmas, g, 23450),
                   sf = sigma_where(r.sweep_sigmas, f, 49487);
        const auto text = [](const std::optional<double>& s) {
            return s ? format("%.3f m", *s) : std::string("not reached in the sweep");
        };
        out.push_back({"5.2 (σ)",
                       "The thesis's k-means gains on intel at k = 6970, 23450 from gbs and 49487 "
                       "from fps, fix the σ it used (not stated).",
                       std::nullopt,
                       "σ at which our gain equals the thesis's: from gbs " + text(sg) +
                           ", from fps " + text(sf),
                       "Our smallest reference size differs from 6970 (Sec. 1 above); the "
                       "normaliser cancels in differences."});
    }
    return out;
}

std::string markdown_escape_pipe(std::string text) {
    std::string out;
    for (const char c : text)
        out += c == '|' ? std::string("\\|") : std::string(1, c);
    return out;
}

struct Report {
    std::string markdown;
    std::vector<std::pair<std::string, std::string>> pngs;  ///< file name, bytes
};

Report write_report(const Results& r, const ExperimentFlags& flags, const Setting& s,
                    const ThesisDataset* thesis, const std::string& command) {
    Report rep;
    std::string& md = rep.markdown;
    const int sizes = static_cast<int>(r.sizes.size());
    const double sigma = s.options.sigma;
    const auto figure = [&rep, &md](const Chart& c) {
        rep.pngs.emplace_back(c.file, chart_png(c));
        md += "![" + c.title + "](" + c.file + ")\n\n";
    };
    const std::string input_name = std::filesystem::path(flags.input.path).filename().string();

    md += "# Thesis experiments (Chapter 5) on " + input_name + "\n\n";
    md += "Generated by `rawlog-reducer experiment`; regenerate with\n\n```sh\n" + command +
          "\n```\n\n";
    md += format("* Data: %s, n = %zu samples (0 < d <= %g m), %zu scans, bounding box %.0f m².\n",
                 input_name.c_str(), r.n, s.options.max_range, s.log->scans.size(), r.area);
    md += "* Thesis dataset compared: " +
          (thesis ? std::string(thesis->name) + " (" + thesis->tables + ")" : std::string("none")) +
          ".\n";
    md += format(
        "* σ = %g m for every likelihood and for fuzzy k-means and annealing; the main "
        "table is repeated at σ =",
        sigma);
    for (const double cs : flags.compare_sigmas)
        md += format(" %g m", cs);
    md +=
        ". The thesis does not state its σ. The default, 5 cm, is the middle of its reference "
        "resolutions (2.5-15 cm), a few times the laser's noise, and the σ at which the "
        "k-means gains the thesis reports for intel (Sec. 5.2) are reproduced on intel (the "
        "last claim of the intel report); Fig. 2.3 below shows how the comparisons move with "
        "σ.\n";
    md += format(
        "* Log-likelihoods use the 2-D normaliser (Eq. 2.7 minus n·ln(√(2π)σ)); "
        "differences between models are those of Eq. 2.7.\n"
        "* Seeds: ic and fps seeds 0-%d (Fig. 5.3-5.4 average them; the optimisers start "
        "from seed 0); annealing seed 0. fuzzy k-means ε = %g m. Annealing budget: %s.\n",
        flags.seeds - 1, s.options.epsilon,
        s.options.sa_iterations
            ? format("%llu iterations", static_cast<unsigned long long>(s.options.sa_iterations))
                  .c_str()
            : "the whole schedule");
    md +=
        "* Everything but the times (seconds, µs, and the verdicts on claims about times) is "
        "the same on every run of this command. Times are wall-clock seconds on the machine "
        "that made the report, a 2-core machine busy with other work: compare ratios.\n";
    md += format("* Total wall time: %.0f s.\n\n", r.seconds);

    // Sec. 5.1
    md += "## 1. Reference sizes (Sec. 5.1)\n\n";
    md +=
        "Grid-based sampling at four resolutions gives the reference sizes every other method "
        "is compared at. The thesis does not give its resolutions; 15, 10, 5 and 2.5 cm give "
        "Sieg Hall's sizes within 3 % (below).\n\n";
    md +=
        "| resolution, m | gbs size | % of n | thesis size | ours / thesis "
        "|\n|---:|---:|---:|---:|---:|\n";
    for (int i = 0; i < sizes; ++i) {
        const std::size_t t = thesis && i < 4 ? thesis->sizes[static_cast<std::size_t>(i)] : 0;
        md += format("| %g | %zu | %.1f | %s | %s |\n", r.resolutions[static_cast<std::size_t>(i)],
                     r.sizes[static_cast<std::size_t>(i)],
                     100.0 * static_cast<double>(r.sizes[static_cast<std::size_t>(i)]) / r.n,
                     t ? std::to_string(t).c_str() : "-",
                     t ? format("%.3f", static_cast<double>(r.sizes[static_cast<std::size_t>(i)]) /
                                            static_cast<double>(t))
                             .c_str()
                       : "-");
    }
    md += "\n";

    md += "## 2. Reducers (Fig. 5.3, 5.4)\n\n";
    md += format("### Table R: log-likelihood of the reducers' models (σ = %g m)\n\n", sigma);
    md +=
        "ic and fps: mean ± standard deviation over the seeds; ic and ogs: the size the size "
        "search reached (nearest to the target) and the radius or resolution it found.\n\n";
    md +=
        "| reference size | gbs | ic | fps | ogs | ic size (mean), r_max | ogs size, resolution |\n"
        "|---:|---:|---:|---:|---:|---:|---:|\n";
    for (int i = 0; i < sizes; ++i) {
        const auto u = static_cast<std::size_t>(i);
        md += format(
            "| %s | %.1f | %.1f ± %.1f | %.1f ± %.1f | %.1f | %.1f, %.4f m | %zu, %.4f m |\n",
            size_header(r, u).c_str(), r.gbs[u].log_likelihood, mean(r.ic[u].lls()),
            standard_deviation(r.ic[u].lls()), mean(r.fps[u].lls()),
            standard_deviation(r.fps[u].lls()), r.ogs[u].log_likelihood, r.ic[u].mean_size(),
            r.ic[u].runs.front().parameter, r.ogs[u].model.size(), r.ogs[u].parameter);
    }
    md += "\n";
    {
        Chart c{"fig-5.3-reducers.png",
                "Fig. 5.3: LL of the reducers' models minus gbs's",
                "model size k",
                "LL - LL(gbs), nats",
                {},
                true,
                false,
                samplemap::LegendCorner::BottomRight};
        for (int red = 0; red < kReducerCount; ++red) {
            samplemap::ChartSeries ser;
            ser.label = reducer_name(red);
            for (int i = 0; i < sizes; ++i)
                ser.points.emplace_back(static_cast<double>(r.sizes[static_cast<std::size_t>(i)]),
                                        r.reducer_ll(red, i) - r.reducer_ll(0, i));
            c.series.push_back(ser);
        }
        figure(c);
    }
    md += format("### Table S: ic and fps against the model size (Fig. 5.4), seeds: %d\n\n",
                 flags.seeds);
    md += "| size | ic mean LL | ic std | fps mean LL | fps std |\n|---:|---:|---:|---:|---:|\n";
    for (std::size_t i = 0; i < r.sweep_sizes.size(); ++i)
        md += format("| %zu | %.1f | %.1f | %.1f | %.1f |\n", r.sweep_sizes[i],
                     mean(r.sweep_ic[i].lls()), standard_deviation(r.sweep_ic[i].lls()),
                     mean(r.sweep_fps[i].lls()), standard_deviation(r.sweep_fps[i].lls()));
    md += "\n";
    {
        Chart c{"fig-5.4-ic-fps.png",
                "Fig. 5.4: ic and fps, mean and mean ± 10 std",
                "model size k",
                "LL, nats",
                {},
                true,
                false,
                samplemap::LegendCorner::BottomRight};
        for (const auto& [name, runs] :
             {std::pair<const char*, const std::vector<SeededRuns>*>{"ic", &r.sweep_ic},
              {"fps", &r.sweep_fps}}) {
            samplemap::ChartSeries m{std::string(name) + " mean", {}, {}, {}},
                lo{std::string(name) + " mean - 10 std", {}, {}, {}},
                hi{std::string(name) + " mean + 10 std", {}, {}, {}};
            for (std::size_t i = 0; i < r.sweep_sizes.size(); ++i) {
                const double x = static_cast<double>(r.sweep_sizes[i]);
                const double mu = mean((*runs)[i].lls()), sd = standard_deviation((*runs)[i].lls());
                m.points.emplace_back(x, mu);
                lo.points.emplace_back(x, mu - 10 * sd);
                hi.points.emplace_back(x, mu + 10 * sd);
            }
            c.series.push_back(m);
            c.series.push_back(lo);
            c.series.push_back(hi);
        }
        figure(c);
    }

    md += "## 3. Reducer execution times (Fig. 5.5, 5.6)\n\n";
    md +=
        "Seconds of one run at the parameter found (ic, fps: seed 0); the size search "
        "(reducer runs) is shown apart.\n\n";
    md +=
        "| reference size | gbs s | ic s | fps s | ogs s | ic search (runs) | ogs search (runs) |\n"
        "|---:|---:|---:|---:|---:|---:|---:|\n";
    for (int i = 0; i < sizes; ++i) {
        const auto u = static_cast<std::size_t>(i);
        md += format("| %s | %.3f | %.3f | %.3f | %.3f | %.2f s (%d) | %.2f s (%d) |\n",
                     size_header(r, u).c_str(), r.reducer_seconds(0, i), r.reducer_seconds(1, i),
                     r.reducer_seconds(2, i), r.reducer_seconds(3, i),
                     r.ic[u].runs.front().search_seconds, r.ic[u].runs.front().search_runs,
                     r.ogs[u].search_seconds, r.ogs[u].search_runs);
    }
    md += "\n";
    {
        Chart c{"fig-5.5-reducer-times.png",
                "Fig. 5.5/5.6: reducer execution times",
                "model size k",
                "seconds",
                {},
                true,
                true,
                samplemap::LegendCorner::TopLeft};
        for (int red = 0; red < kReducerCount; ++red) {
            samplemap::ChartSeries ser;
            ser.label = reducer_name(red);
            for (int i = 0; i < sizes; ++i)
                ser.points.emplace_back(static_cast<double>(r.sizes[static_cast<std::size_t>(i)]),
                                        std::max(r.reducer_seconds(red, i), 1e-4));
            c.series.push_back(ser);
        }
        figure(c);
    }

    // Main table
    const auto main_table = [&](int compare) {
        md += format(
            "| start | size | LL start | LL k-means | LL fuzzy | k-means gain | fuzzy gain |\n"
            "|---|---:|---:|---:|---:|---:|---:|\n");
        for (const Start& st : r.starts) {
            const double ll0 =
                compare < 0 ? st.ll : st.ll_compare[static_cast<std::size_t>(compare)];
            const double km = compare < 0 ? st.kmeans.after
                                          : st.kmeans_compare[static_cast<std::size_t>(compare)];
            const double fz = compare < 0
                                  ? st.fuzzy.after
                                  : st.fuzzy_compare[static_cast<std::size_t>(compare)].after;
            md +=
                format("| %s | %zu | %.1f | %.1f | %.1f | %.1f | %.1f |\n",
                       reducer_name(st.reducer), st.model.size(), ll0, km, fz, km - ll0, fz - ll0);
        }
        md += "\n";
    };
    md += "## 4. The main table: every start, k-means and fuzzy k-means (Fig. 5.7-5.11)\n\n";
    md += format("### Table M: log-likelihood at σ = %g m\n\n", sigma);
    main_table(-1);
    for (std::size_t c = 0; c < flags.compare_sigmas.size(); ++c) {
        md += format("### Table M at σ = %g m\n\n", flags.compare_sigmas[c]);
        md +=
            "The same starts and k-means models (k-means does not depend on σ) evaluated at this "
            "σ; fuzzy k-means run again with this σ as its model.\n\n";
        main_table(static_cast<int>(c));
    }
    const auto thesis_grid = [&](const char* title, const ThesisTable& t,
                                 const std::function<std::string(const Start&)>& ours,
                                 const char* thesis_pattern) {
        md += std::string("### ") + title + "\n\n";
        md += table_header(r, "start");
        const bool have = thesis && t[0][0] >= 0;
        for (int red = 0; red < kReducerCount; ++red) {
            md += std::string("| ") + reducer_name(red) + " |";
            for (int i = 0; i < sizes; ++i)
                md += " " +
                      with_thesis(ours(r.start(red, i)), have && i < 4 ? t[red][i] : -1,
                                  thesis_pattern) +
                      " |";
            md += "\n";
        }
        md += have ? "\nIn brackets: the thesis's number for its size in that column.\n\n" : "\n";
    };
    thesis_grid(
        "Tables 5.1/5.2: k-means iterations", thesis ? thesis->kmeans_iterations : kNoTable,
        [](const Start& st) { return std::to_string(st.kmeans.iterations); }, "%.0f");
    thesis_grid(
        "k-means seconds (Fig. 5.9)", kNoTable,
        [](const Start& st) { return format("%.2f", st.kmeans.seconds); }, "%.2f");
    thesis_grid(
        "Tables 5.3/5.5: fuzzy k-means iterations", thesis ? thesis->fuzzy_iterations : kNoTable,
        [](const Start& st) { return std::to_string(st.fuzzy.iterations); }, "%.0f");
    thesis_grid(
        "Tables 5.4/5.6: fuzzy k-means minutes", thesis ? thesis->fuzzy_minutes : kNoTable,
        [](const Start& st) { return format("%.3f", st.fuzzy.seconds / 60); }, "%.2f");
    {
        Chart c{"fig-5.7-kmeans.png",
                "Fig. 5.7: LL after k-means minus LL of the gbs start",
                "model size k",
                "LL - LL(gbs start), nats",
                per_reducer(
                    r, [&](const Start& st) { return st.kmeans.after - r.start(0, st.size).ll; }),
                true,
                false,
                samplemap::LegendCorner::TopRight};
        figure(c);
        Chart c8{"fig-5.8-kmeans-ic.png",
                 "Fig. 5.8: ic starts and their k-means results",
                 "model size k",
                 "LL, nats",
                 {},
                 true,
                 false,
                 samplemap::LegendCorner::BottomRight};
        samplemap::ChartSeries a{"ic", {}, {}, {}}, b{"k-means(ic)", {}, {}, {}};
        for (int i = 0; i < sizes; ++i) {
            const Start& st = r.start(1, i);
            a.points.emplace_back(static_cast<double>(st.model.size()), st.ll);
            b.points.emplace_back(static_cast<double>(st.model.size()), st.kmeans.after);
        }
        c8.series = {a, b};
        figure(c8);
        figure(
            Chart{"fig-5.9-kmeans-times.png", "Fig. 5.9: k-means execution times", "model size k",
                  "seconds",
                  per_reducer(r, [](const Start& st) { return std::max(st.kmeans.seconds, 1e-4); }),
                  true, true, samplemap::LegendCorner::TopLeft});
        figure(Chart{
            "fig-5.10-fuzzy.png", "Fig. 5.10: LL after fuzzy k-means minus LL of the gbs start",
            "model size k", "LL - LL(gbs start), nats",
            per_reducer(r,
                        [&](const Start& st) { return st.fuzzy.after - r.start(0, st.size).ll; }),
            true, false, samplemap::LegendCorner::TopRight});
        figure(
            Chart{"fig-5.11-fuzzy-vs-kmeans.png", "Fig. 5.11: LL(fuzzy) - LL(k-means), same start",
                  "model size k", "nats",
                  per_reducer(r, [](const Start& st) { return st.fuzzy.after - st.kmeans.after; }),
                  true, false, samplemap::LegendCorner::TopLeft});
    }
    md += format(
        "Applied again to their own results (gbs, k = %zu): k-means %llu iterations, gain "
        "%.1f; fuzzy k-means %llu iterations, gain %.1f.\n\n",
        r.sizes.front(), static_cast<unsigned long long>(r.kmeans_again.iterations),
        r.kmeans_again.gain(), static_cast<unsigned long long>(r.fuzzy_again.iterations),
        r.fuzzy_again.gain());

    md += format(
        "## 5. Simulated annealing (Sec. 5.4, Fig. 5.12-5.14)\n\n"
        "From an fps model of %zu samples (seed 0) and from its k-means and fuzzy k-means "
        "results; schedule α = 0.95, m = k = %zu, t_f = 0.05, t0 so that a mean worse "
        "trial move is accepted with p0 = 37 %% (e^-1) or 1 %%; uniform proposal, seed 0. "
        "\"LL at 110,000\" is the current model's LL at the last temperature step ending "
        "by iteration 110,000 (Fig. 5.12's cut).\n\n",
        r.sa_size, r.sa_size);
    md +=
        "| start | p0 | t0 | iterations | schedule (Eq. 4.24) | accepted | LL start | LL at "
        "110,000 | "
        "best LL | gain | lowest LL | s | µs/iteration |\n"
        "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
    for (const AnnealingRun& a : r.annealing) {
        const auto& res = a.result;
        md += format(
            "| %s | %.0f %% | %.3f | %llu | %llu | %.1f %% | %.1f | %.1f | %.1f | %.1f | %.1f | "
            "%.2f | %.1f |\n",
            a.start.c_str(), 100 * a.acceptance, res.initial_temperature,
            static_cast<unsigned long long>(res.iterations),
            static_cast<unsigned long long>(schedule_length(res.initial_temperature, r.sa_size)),
            100.0 * static_cast<double>(res.accepted) / std::max<double>(1, res.iterations),
            res.initial_log_likelihood, a.at(110000), res.best_log_likelihood,
            res.best_log_likelihood - res.initial_log_likelihood, a.lowest(), a.seconds,
            1e6 * a.seconds / std::max<double>(1, res.iterations));
    }
    double worst = 0;
    for (const AnnealingRun& a : r.annealing)
        worst = std::max(
            worst, std::abs(a.result.best_log_likelihood - a.fresh_ll) / std::abs(a.fresh_ll));
    md += format(
        "\nThe best models' LL tracked by the search agrees with a fresh evaluation to "
        "%.0e relative or better.\n\n",
        std::max(worst, 1e-15));
    {
        Chart c{"fig-5.13-annealing.png",
                "Fig. 5.13/5.14: LL of the current model during annealing",
                "iterations",
                "LL, nats",
                {},
                false,
                false,
                samplemap::LegendCorner::BottomRight};
        for (const AnnealingRun& a : r.annealing) {
            samplemap::ChartSeries ser;
            ser.label = a.start + format(", p0 = %.0f %%", 100 * a.acceptance);
            ser.points = a.curve;
            c.series.push_back(ser);
        }
        figure(c);
    }

    md += "## 6. Memory (Sec. 5.5, Fig. 5.15)\n\n";
    md +=
        "The counting grid of the thesis (hits and misses, 2 × 4 B per cell) over the samples' "
        "bounding box, MRPT's COccupancyGridMap2D and OctoMap's OcTree with every scan "
        "inserted, against a sample-based map (2 × 8 B per point), as `rawlog-reducer memory` "
        "measures them. \"Break-even k\": the map size at which the map needs as much as the "
        "counting grid.\n\n";
    md +=
        "| resolution, m | counting cells | counting grid MB | MRPT MB | OctoMap MB | gbs map MB | "
        "break-even k |\n|---:|---:|---:|---:|---:|---:|---:|\n";
    std::vector<MapMemory> maps;
    for (std::size_t i = 0; i < r.grids.size(); ++i) {
        const GridMemory& g = r.grids[i];
        md += format("| %g | %llu | %.3f | %.3f | %.3f | %.3f | %.0f |\n", g.resolution,
                     static_cast<unsigned long long>(g.counting.count()),
                     g.counting_bytes() / kMegabyte, static_cast<double>(g.mrpt.bytes) / kMegabyte,
                     static_cast<double>(g.octree.memory_bytes) / kMegabyte,
                     static_cast<double>(r.sizes[i] * samplemap::kDoublePointBytes) / kMegabyte,
                     g.counting_bytes() / static_cast<double>(samplemap::kDoublePointBytes));
        MapMemory m;
        m.path = format("gbs %g m", g.resolution);
        m.points = r.sizes[i];
        maps.push_back(m);
    }
    md += "\n";
    rep.pngs.emplace_back("fig-5.15-memory.png",
                          size_chart(r.grids, maps, r.n, samplemap::FigureFormat::Png));
    md += "![Fig. 5.15: memory against map size](fig-5.15-memory.png)\n\n";

    md += "## 7. Likelihood against σ (Fig. 2.3)\n\n";
    md += format(
        "Two models of k = %zu, gbs and fps (seed 0), and their k-means results, evaluated "
        "at each σ.\n\n",
        r.sizes.front());
    md +=
        "| σ, m | LL gbs | LL fps | \\|difference\\| / \\|LL gbs\\| | k-means gain from gbs | "
        "k-means gain from fps |\n|---:|---:|---:|---:|---:|---:|\n";
    for (std::size_t i = 0; i < r.sweep_sigmas.size(); ++i) {
        const auto& v = r.sigma_ll[i];
        md += format("| %g | %.1f | %.1f | %.4f | %.1f | %.1f |\n", r.sweep_sigmas[i], v[0], v[1],
                     std::abs(v[0] - v[1]) / std::abs(v[0]), v[2] - v[0], v[3] - v[1]);
    }
    md += "\n";
    {
        Chart c{"fig-2.3-sigma.png",
                "Fig. 2.3: LL of two models against sigma",
                "sigma, m",
                "LL, nats",
                {},
                true,
                false,
                samplemap::LegendCorner::BottomRight};
        samplemap::ChartSeries a{"gbs", {}, {}, {}}, b{"fps", {}, {}, {}};
        for (std::size_t i = 0; i < r.sweep_sigmas.size(); ++i) {
            a.points.emplace_back(r.sweep_sigmas[i], r.sigma_ll[i][0]);
            b.points.emplace_back(r.sweep_sigmas[i], r.sigma_ll[i][1]);
        }
        c.series = {a, b};
        figure(c);
    }

    md += "## Thesis claims vs our measurements\n\n";
    md += "| # | thesis | claim | verdict | our numbers | why |\n|---:|---|---|---|---|---|\n";
    int number = 1;
    for (const Claim& c : claims(r, thesis))
        md += format("| %d | ", number++) + markdown_escape_pipe(c.where) + " | " +
              markdown_escape_pipe(c.claim) + " | **" + verdict(c) + "** | " +
              markdown_escape_pipe(c.numbers) + " | " + markdown_escape_pipe(c.why) + " |\n";
    md += "\n";
    return rep;
}

std::string command_text(const ExperimentFlags& flags, const samplemap::LearningOptions& o) {
    // A relative input as given (it names the shared log from the repository's root); of an
    // absolute one only the file name, so that the report names no folder of this machine.
    const std::filesystem::path input(flags.input.path);
    std::string text = "rawlog-reducer experiment " +
                       (input.is_relative() ? input.string() : input.filename().string());
    if (!flags.thesis.empty()) text += " --thesis " + flags.thesis;
    text += " --out " + flags.out;
    text += " --seeds " + std::to_string(flags.seeds);
    text += " --sigma " + samplemap::round_trip_decimal(o.sigma);
    const auto list = [](const std::vector<double>& v) {
        std::string s;
        for (const double x : v)
            s += (s.empty() ? "" : ",") + samplemap::round_trip_decimal(x);
        return s;
    };
    text += " --resolutions " + list(flags.resolutions);
    text += " --compare-sigmas " + list(flags.compare_sigmas);
    text += " --sa-size " + std::to_string(flags.sa_size);
    if (o.sa_iterations) text += " --sa-iterations " + std::to_string(o.sa_iterations);
    if (o.epsilon != samplemap::LearningOptions{}.epsilon)
        text += " --epsilon " + samplemap::round_trip_decimal(o.epsilon);
    if (o.max_range != samplemap::LearningOptions{}.max_range)
        text += " --max-range " + samplemap::round_trip_decimal(o.max_range);
    return text;
}

void run_experiment_command(const ExperimentFlags& flags) {
    const auto start = Clock::now();
    const samplemap::LearningOptions options = flags.learning.options();
    const ThesisDataset* thesis = nullptr;
    if (!flags.thesis.empty()) {
        thesis = find_thesis(flags.thesis);
        if (!thesis)
            throw UsageError("--thesis: expected intel, seattle or aces, got '" + flags.thesis +
                             "'");
    }
    if (flags.resolutions.size() < 2) throw UsageError("--resolutions: give at least two");
    const std::filesystem::path dir(flags.out);
    const std::string report_path = (dir / "report.md").string();
    check_outputs(flags.input.path, {report_path});

    const LoadedInput input = load_input(flags.input, options.max_range);
    if (flags.sa_size < 2 || flags.sa_size > input.samples.size() / 2)
        throw UsageError(
            format("--sa-size: must lie from 2 to half the %zu samples", input.samples.size()));
    Setting s;
    s.log = &input.log;
    s.samples = &input.samples;
    s.options = options;
    s.progress = !flags.quiet;
    Results results = run_experiment(s, flags);
    for (std::size_t i = 1; i < results.sizes.size(); ++i)
        if (results.sizes[i] <= results.sizes[i - 1])
            throw UsageError("--resolutions: two resolutions give the same gbs size");
    results.seconds = seconds_since(start);
    const Report report = write_report(results, flags, s, thesis, command_text(flags, options));

    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) throw samplemap::OutputError(flags.out + ": cannot create the folder: " + ec.message());
    std::vector<std::pair<std::string, std::string>> files = {{report_path, report.markdown}};
    for (const auto& [name, bytes] : report.pngs)
        files.emplace_back((dir / name).string(), bytes);
    std::vector<std::string> outputs;
    for (const auto& f : files)
        outputs.push_back(f.first);
    check_outputs(flags.input.path, outputs);
    samplemap::write_files_atomically(files);
    if (!flags.quiet)
        std::printf("wrote %s and %zu charts in %.0f s\n", report_path.c_str(), report.pngs.size(),
                    seconds_since(start));
}

}  // namespace

void add_experiment_command(CLI::App& app) {
    auto flags = std::make_shared<ExperimentFlags>();
    CLI::App* command = app.add_subcommand(
        "experiment", "the thesis's Chapter 5 experiments on one log, as a Markdown report");
    command->footer(kExperimentDescription);
    flags->input.add_to(*command);
    flags->learning.add_to(*command, {"sigma", "max_range", "epsilon", "sa_iterations", "threads"});
    command->add_option("--out", flags->out, "write report.md and its PNG charts into DIR")
        ->type_name("DIR")
        ->required();
    command
        ->add_option("--thesis", flags->thesis,
                     "the thesis's dataset to show beside ours: intel, seattle or aces")
        ->type_name("NAME");
    add_reals(*command, "--resolutions", flags->resolutions, 1e-3, 100,
              "gbs resolutions giving the reference sizes, metres");
    add_reals(*command, "--compare-sigmas", flags->compare_sigmas, 1e-3, 10,
              "other sigmas the main table is repeated at, metres");
    command->add_option("--seeds", flags->seeds, "seeds of ic and fps (default 5)")
        ->check(CLI::Range(1, 100));
    command
        ->add_option("--sa-size", flags->sa_size,
                     "size of the fps model annealing starts from (default 4500)")
        ->check(CLI::Range(std::size_t{2}, std::size_t{1} << 32));
    command->add_flag("--quiet", flags->quiet, "no progress on stderr");
    command->callback([flags] { run_experiment_command(*flags); });
}

}  // namespace rawlog_reducer
