#include "experiment/report_sections.h"

#include <algorithm>
#include <cmath>

#include "experiment/charts.h"
#include "printf_text.h"

namespace rawlog_reducer {

void ReportWriter::write_annealing_section() {
    const auto seed = static_cast<unsigned long long>(s.options.seed);
    md += format(
        "## 5. Simulated annealing (Sec. 5.4, Fig. 5.12-5.14)\n\n"
        "From an fps model of %zu samples (seed %llu) and from its k-means and fuzzy k-means "
        "results; schedule α = %g, m = %s, t_f = %g, t0 so that a mean worse "
        "trial move is accepted with p0 = 37 %% (e^-1) or 1 %%; %s proposal, seed %llu. "
        "Each run goes to %s, so the p0 = 1 %% runs are the completed runs of Fig. 5.14(a); "
        "\"LL at 110,000\" is the current model's LL at the last temperature step ending "
        "by iteration 110,000, the view of Fig. 5.12-5.13 and 5.14(b). The thesis's 382,500 "
        "iterations (its best case, Eq. 4.24) imply t0 in (%.2f, %.2f] at its α, m = 4500 "
        "and t_f, beside ours in the t0 column.\n\n",
        r.sa_size, seed, s.options.sa_cooling,
        s.options.sa_steps ? std::to_string(s.options.sa_steps).c_str()
                           : format("k = %zu", r.sa_size).c_str(),
        s.options.sa_final_temperature,
        samplemap::learning_option_text(s.options, "sa_proposal").c_str(), seed,
        s.options.sa_iterations ? format("at most %llu iterations",
                                         static_cast<unsigned long long>(s.options.sa_iterations))
                                      .c_str()
                                : "the end of its schedule",
        implied_initial_temperature(kThesisSchedule).low,
        implied_initial_temperature(kThesisSchedule).high);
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
            static_cast<unsigned long long>(a.schedule_length),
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
                false};
        for (const AnnealingRun& a : r.annealing) {
            samplemap::ChartSeries ser;
            ser.label = a.start + format(", p0 = %.0f %%", 100 * a.acceptance);
            ser.points = a.curve;
            c.series.push_back(ser);
        }
        figure(c);
    }
}

}  // namespace rawlog_reducer
