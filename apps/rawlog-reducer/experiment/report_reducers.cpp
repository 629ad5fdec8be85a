#include <algorithm>
#include <cmath>

#include "experiment/charts.h"
#include "experiment/report_sections.h"
#include "experiment/verdict.h"
#include "memory_figures.h"
#include "printf_text.h"

namespace rawlog_reducer {

using samplemap::ReduceMethod;

void ReportWriter::write_reducer_sections() {
    md += "## 1. Reference sizes (Sec. 5.1)\n\n";
    md +=
        "Grid-based sampling at four resolutions gives the reference sizes every other method "
        "is compared at. The thesis does not give its resolutions; ours are chosen to give "
        "Sieg Hall's sizes";
    if (thesis) {
        double worst = 0;
        for (std::size_t i = 0; i < r.sizes.size() && i < 4; ++i)
            worst = std::max(worst, std::abs(static_cast<double>(r.sizes[i]) /
                                                 static_cast<double>(thesis->sizes[i]) -
                                             1));
        md += format("; here they give %s's sizes within %.1f %%", thesis->name, 100 * worst);
    }
    md += " (below).\n\n";
    md +=
        "| resolution, m | gbs size | % of n | thesis size | ours / thesis "
        "|\n|---:|---:|---:|---:|---:|\n";
    for (std::size_t i = 0; i < r.sizes.size(); ++i) {
        const std::size_t t = thesis && i < 4 ? thesis->sizes[i] : 0;
        md += format(
            "| %g | %zu | %.1f | %s | %s |\n", r.resolutions[i], r.sizes[i],
            100.0 * static_cast<double>(r.sizes[i]) / r.n, t ? std::to_string(t).c_str() : "-",
            t ? format("%.3f", static_cast<double>(r.sizes[i]) / static_cast<double>(t)).c_str()
              : "-");
    }
    md += "\n";

    const ReducerResults& ic = r.reducer(ReduceMethod::IncrementalClustering);
    const ReducerResults& ogs = r.reducer(ReduceMethod::OccupancyGridSampling);
    md += "## 2. Reducers (Fig. 5.3, 5.4)\n\n";
    md += format("### Table R: log-likelihood of the reducers' models (σ = %g m)\n\n", sigma);
    md +=
        "ic and fps: mean ± standard deviation over the seeds; ic and ogs: the size the size "
        "search reached (nearest to the target) and the radius or resolution it found. ogs is "
        "tuned in both its parameters, as the thesis tuned them (Sec. 5.1): its resolution "
        "is searched for each threshold ψ in {";
    for (std::size_t i = 0; i < plan.ogs_thresholds.size(); ++i)
        md += format("%s%g", i ? ", " : "", plan.ogs_thresholds[i]);
    md +=
        "}, and of the models within 1 % of the size the one of highest LL is kept (the "
        "nearest in size when none is within 1 %).\n\n";
    md += "| reference size |" + reducer_cells(r, "") +
          " ic size (mean), r_max | ogs size, resolution, ψ |\n|---:|" +
          right_aligned_cells(r.reducers.size() + 2) + "\n";
    for (std::size_t i = 0; i < r.sizes.size(); ++i) {
        md += "| " + size_header(r, i) + " |";
        for (const ReducerResults& red : r.reducers)
            md += is_seeded(red.reducer) ? format(" %.1f ± %.1f |", red.log_likelihood(i),
                                                  standard_deviation(red.at_size[i].lls()))
                                         : format(" %.1f |", red.log_likelihood(i));
        md += format(" %.1f, %.4f m | %zu, %.4f m, %g |\n", ic.at_size[i].mean_size(),
                     ic.first(i).parameter, ogs.first(i).model.size(), ogs.first(i).parameter,
                     ogs.first(i).options.threshold);
    }
    md += "\n";
    {
        Chart c{"fig-5.3-reducers.png",
                "Fig. 5.3: LL of the reducers' models minus gbs's",
                "model size k",
                "LL - LL(gbs), nats",
                {},
                true,
                false};
        const ReducerResults& gbs = r.reducer(ReduceMethod::GridSampling);
        c.series = per_reducer_at_sizes(r, [&](const ReducerResults& red, std::size_t i) {
            return red.log_likelihood(i) - gbs.log_likelihood(i);
        });
        figure(c);
    }
    md += format("### Table S: ic and fps against the model size (Fig. 5.4), seeds: %d\n\n",
                 plan.seeds);
    md += "| size |";
    for (const ReducerResults& swept : r.sweep) {
        const char* name = samplemap::reduce_method_name(swept.reducer);
        md += format(" %s mean LL | %s std |", name, name);
    }
    md += "\n|---:|" + right_aligned_cells(2 * r.sweep.size()) + "\n";
    for (std::size_t i = 0; i < r.sweep_sizes.size(); ++i) {
        md += format("| %zu |", r.sweep_sizes[i]);
        for (const ReducerResults& swept : r.sweep)
            md += format(" %.1f | %.1f |", swept.log_likelihood(i),
                         standard_deviation(swept.at_size[i].lls()));
        md += "\n";
    }
    md += "\n";
    {
        Chart c{"fig-5.4-ic-fps.png",
                "Fig. 5.4: ic and fps, mean and mean ± 10 std",
                "model size k",
                "LL, nats",
                {},
                true,
                false};
        for (const ReducerResults& swept : r.sweep) {
            const std::string name = samplemap::reduce_method_name(swept.reducer);
            samplemap::ChartSeries m{name + " mean", {}, {}, {}},
                lo{name + " mean - 10 std", {}, {}, {}}, hi{name + " mean + 10 std", {}, {}, {}};
            for (std::size_t i = 0; i < r.sweep_sizes.size(); ++i) {
                const double x = static_cast<double>(r.sweep_sizes[i]);
                const double mu = swept.log_likelihood(i),
                             sd = standard_deviation(swept.at_size[i].lls());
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

    md += format(
        "### Fig. 3.5: farthest-point sampling against the greedy strategy\n\n"
        "On the log's first %zu samples (the greedy strategy of Sec. 3.3 costs O(k·n²)): the "
        "greedy model adds, one sample at a time, the sample that lowers the squared error "
        "(Eq. 2.8) most; fps (seed %llu) adds the farthest sample. Both LLs at σ = %g m over "
        "those samples.\n\n",
        r.greedy.n, static_cast<unsigned long long>(s.options.seed), sigma);
    figure(Chart{"fig-3.5-fps-greedy.png",
                 "Fig. 3.5: LL of fps and of the greedy strategy against the size",
                 "model size k",
                 "LL, nats",
                 {{"fps", r.greedy.fps, {}, {}}, {"greedy (min E)", r.greedy.greedy, {}, {}}},
                 true,
                 false});

    md += "## 3. Reducer execution times (Fig. 5.5, 5.6)\n\n";
    md += format(
        "Seconds of a run at the parameter found (ic, fps: seed %llu), the least of %d "
        "repetitions (the claims compare their min-max spreads); the size search (reducer "
        "runs) is shown apart.\n\n",
        static_cast<unsigned long long>(s.options.seed), kTimingRepetitions);
    md += "| reference size |" + reducer_cells(r, " s") +
          " ic search (runs) | ogs search (runs) |\n|---:|" +
          right_aligned_cells(r.reducers.size() + 2) + "\n";
    for (std::size_t i = 0; i < r.sizes.size(); ++i) {
        md += "| " + size_header(r, i) + " |";
        for (const ReducerResults& red : r.reducers)
            md += format(" %.3f |", red.seconds(i));
        md +=
            format(" %.2f s (%d) | %.2f s (%d) |\n", ic.first(i).search_seconds,
                   ic.first(i).search_runs, ogs.first(i).search_seconds, ogs.first(i).search_runs);
    }
    md += "\n";
    {
        Chart c{"fig-5.5-reducer-times.png",
                "Fig. 5.5/5.6: reducer execution times",
                "model size k",
                "seconds",
                {},
                true,
                true};
        c.series = per_reducer_at_sizes(r, [](const ReducerResults& red, std::size_t i) {
            return std::max(red.seconds(i), 1e-4);
        });
        figure(c);
    }
}

}  // namespace rawlog_reducer
