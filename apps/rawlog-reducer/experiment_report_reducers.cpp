#include "experiment_report_sections.h"

#include <algorithm>
#include <cmath>

#include "experiment_charts.h"
#include "experiment_statistics.h"
#include "memory_figures.h"
#include "printf_text.h"

namespace rawlog_reducer {

void ReportWriter::write_reducer_sections() {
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
                false};
        c.series = per_reducer_at_sizes(
            r, [this](int red, int i) { return r.reducer_ll(red, i) - r.reducer_ll(0, i); });
        figure(c);
    }
    md += format("### Table S: ic and fps against the model size (Fig. 5.4), seeds: %d\n\n",
                 plan.seeds);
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
                false};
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
                true};
        c.series = per_reducer_at_sizes(
            r, [this](int red, int i) { return std::max(r.reducer_seconds(red, i), 1e-4); });
        figure(c);
    }

    // Main table
}

}  // namespace rawlog_reducer
