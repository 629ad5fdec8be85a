#include "experiment/report_sections.h"

#include <algorithm>
#include <cmath>

#include "experiment/charts.h"
#include "experiment/verdict.h"
#include "memory_figures.h"
#include "printf_text.h"

namespace rawlog_reducer {

using samplemap::ReduceMethod;

void ReportWriter::write_optimiser_section() {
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
            md += format("| %s | %zu | %.1f | %.1f | %.1f | %.1f | %.1f |\n",
                         samplemap::reduce_method_name(st.reducer), st.model.size(), ll0, km, fz,
                         km - ll0, fz - ll0);
        }
        md += "\n";
    };
    md += "## 4. The main table: every start, k-means and fuzzy k-means (Fig. 5.7-5.11)\n\n";
    md += format("### Table M: log-likelihood at σ = %g m\n\n", sigma);
    main_table(-1);
    for (std::size_t c = 0; c < plan.compare_sigmas.size(); ++c) {
        md += format("### Table M at σ = %g m\n\n", plan.compare_sigmas[c]);
        md += format(
            "The same starts and k-means models (k-means does not depend on σ) evaluated at this "
            "σ; fuzzy k-means run again with this σ as its model and its ε scaled with σ, "
            "%g m (the header's ε × %g / %g), so that it stops at the same fraction of the "
            "Gaussians' width.\n\n",
            r.compare_epsilons[c], plan.compare_sigmas[c], sigma);
        main_table(static_cast<int>(c));
    }
    md += "### Fuzzy k-means by stopping rule\n\n";
    md += "The rule of the header (" + samplemap::learning_option_text(s.options, "fuzzy_rule") +
          ") beside the part rule, each independent part of the model stopping on its own "
          "means (the rule of earlier reports).\n\n";
    md +=
        "| start | size | LL fuzzy | iterations | LL fuzzy, part | iterations, part | "
        "part - rule |\n|---|---:|---:|---:|---:|---:|---:|\n";
    for (const Start& st : r.starts)
        md += format("| %s | %zu | %.1f | %llu | %.1f | %llu | %.1f |\n",
                     samplemap::reduce_method_name(st.reducer), st.model.size(), st.fuzzy.after,
                     static_cast<unsigned long long>(st.fuzzy.iterations), st.fuzzy_part.after,
                     static_cast<unsigned long long>(st.fuzzy_part.iterations),
                     st.fuzzy_part.after - st.fuzzy.after);
    md += "\n";
    const auto thesis_grid = [&](const char* title, const ThesisTable& t,
                                 const std::function<std::string(const Start&)>& ours,
                                 const char* thesis_pattern) {
        md += std::string("### ") + title + "\n\n";
        md += table_header(r, "start");
        const bool have = thesis && !t.empty();
        for (const ReducerResults& red : r.reducers) {
            md += std::string("| ") + samplemap::reduce_method_name(red.reducer) + " |";
            for (std::size_t i = 0; i < r.sizes.size(); ++i)
                md += " " +
                      with_thesis(ours(r.start(red.reducer, i)),
                                  have ? thesis_number(t, red.reducer, i) : -1, thesis_pattern) +
                      " |";
            md += "\n";
        }
        md += have ? "\nIn brackets: the thesis's number for its size in that column.\n\n" : "\n";
    };
    thesis_grid(
        "Tables 5.1/5.2: k-means iterations", thesis ? thesis->kmeans_iterations : ThesisTable{},
        [](const Start& st) { return std::to_string(st.kmeans.iterations); }, "%.0f");
    thesis_grid(
        "k-means seconds (Fig. 5.9)", ThesisTable{},
        [](const Start& st) { return format("%.2f", st.kmeans.seconds); }, "%.2f");
    thesis_grid(
        "Tables 5.3/5.5: fuzzy k-means iterations",
        thesis ? thesis->fuzzy_iterations : ThesisTable{},
        [](const Start& st) { return std::to_string(st.fuzzy.iterations); }, "%.0f");
    thesis_grid(
        "Tables 5.4/5.6: fuzzy k-means minutes", thesis ? thesis->fuzzy_minutes : ThesisTable{},
        [](const Start& st) { return format("%.3f", st.fuzzy.seconds / 60); }, "%.2f");
    md += format(
        "k-means's times are the least of %d runs from every start; fuzzy k-means's from the "
        "%s starts, one run from the others.\n\n",
        kTimingRepetitions, samplemap::reduce_method_name(kFuzzyTimedReducer));
    {
        Chart c{"fig-5.7-kmeans.png",
                "Fig. 5.7: LL after k-means minus LL of the gbs start",
                "model size k",
                "LL - LL(gbs start), nats",
                per_reducer(r,
                            [&](const Start& st) {
                                return st.kmeans.after -
                                       r.start(ReduceMethod::GridSampling, st.size).ll;
                            }),
                true,
                false};
        figure(c);
        Chart c8{"fig-5.8-kmeans-ic.png",
                 "Fig. 5.8: ic starts and their k-means results",
                 "model size k",
                 "LL, nats",
                 {},
                 true,
                 false};
        samplemap::ChartSeries a{"ic", {}, {}, {}}, b{"k-means(ic)", {}, {}, {}};
        for (std::size_t i = 0; i < r.sizes.size(); ++i) {
            const Start& st = r.start(ReduceMethod::IncrementalClustering, i);
            a.points.emplace_back(static_cast<double>(st.model.size()), st.ll);
            b.points.emplace_back(static_cast<double>(st.model.size()), st.kmeans.after);
        }
        c8.series = {a, b};
        figure(c8);
        figure(
            Chart{"fig-5.9-kmeans-times.png", "Fig. 5.9: k-means execution times", "model size k",
                  "seconds",
                  per_reducer(r, [](const Start& st) { return std::max(st.kmeans.seconds, 1e-4); }),
                  true, true});
        figure(Chart{
            "fig-5.10-fuzzy.png", "Fig. 5.10: LL after fuzzy k-means minus LL of the gbs start",
            "model size k", "LL - LL(gbs start), nats",
            per_reducer(r,
                        [&](const Start& st) {
                            return st.fuzzy.after - r.start(ReduceMethod::GridSampling, st.size).ll;
                        }),
            true, false});
        figure(
            Chart{"fig-5.11-fuzzy-vs-kmeans.png", "Fig. 5.11: LL(fuzzy) - LL(k-means), same start",
                  "model size k", "nats",
                  per_reducer(r, [](const Start& st) { return st.fuzzy.after - st.kmeans.after; }),
                  true, false});
    }
    md += format(
        "Applied again to their own results (gbs, k = %zu): k-means %llu iterations, gain "
        "%.1f; fuzzy k-means %llu iterations, gain %.1f.\n\n",
        r.sizes.front(), static_cast<unsigned long long>(r.kmeans_again.iterations),
        r.kmeans_again.gain(), static_cast<unsigned long long>(r.fuzzy_again.iterations),
        r.fuzzy_again.gain());
    md += format(
        "### Fig. 4.2: likelihood per iteration\n\n"
        "From the gbs start of k = %zu: the LL of the means after each iteration (the start "
        "first), and last the LL once the means are snapped to distinct samples, the drop the "
        "thesis describes. k-means %zu iterations, fuzzy k-means %zu.\n\n",
        r.sizes.front(), r.traces.kmeans.size() - 2, r.traces.fuzzy.size() - 2);
    {
        const auto series = [](const char* label, const std::vector<double>& trace) {
            samplemap::ChartSeries ser{label, {}, {}, {}};
            for (std::size_t i = 0; i < trace.size(); ++i)
                ser.points.emplace_back(static_cast<double>(i), trace[i]);
            return ser;
        };
        figure(Chart{"fig-4.2-iterations.png",
                     "Fig. 4.2: LL per iteration (last point: snapped to samples)",
                     "iteration",
                     "LL, nats",
                     {series("k-means", r.traces.kmeans), series("fuzzy k-means", r.traces.fuzzy)},
                     false,
                     false});
    }
}

}  // namespace rawlog_reducer
