// rawlog-reducer size: how many samples a map should have (thesis Sec. 2.2, Fig. 2.7).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <utility>

#include "app_options.h"
#include "commands.h"
#include "io/number_text.h"
#include "io/output_files.h"
#include "reducers/size_targeting.h"
#include "samplemap/evaluation/model_size.h"
#include "samplemap/evaluation/squared_error.h"
#include "samplemap/output/figure.h"
#include "samplemap/output/line_chart.h"

namespace rawlog_reducer {
namespace {

const char* const kSizeDescription =
    R"(Estimates the size of the model (thesis Sec. 2.2, Fig. 2.7): one farthest-point run gives
the squared error E(k) (Eq. 2.8, m^2) of the incremental models for every k up to --max-size,
and for each alpha the k* minimising BIC_E(k) = alpha E(k) + k ln n.)";

struct SizeFlags {
    InputFlags input;
    LearningFlags learning;  // --max-range, --seed
    std::vector<double> alphas = {50, 100, 200};
    std::string max_size = "50%";
    std::string csv;
    std::map<samplemap::FigureFormat, std::string> charts;  // format -> file
    bool json = false;
    ProgressFlags progress;
};

/// Fig. 2.7: BIC_E(k) per alpha, shown from k = 1 to four times the largest k* and from just
/// below the lowest minimum to 1.6 times the highest, where the curves' basins are.
std::string bic_chart(const samplemap::ErrorCurve& curve, const std::vector<double>& alphas,
                      const std::vector<std::size_t>& best, std::size_t n,
                      samplemap::FigureFormat format) {
    std::vector<samplemap::ChartSeries> series;
    double lowest = std::numeric_limits<double>::infinity(), highest = 0;
    std::size_t largest_k = 1;
    for (std::size_t a = 0; a < alphas.size(); ++a) {
        samplemap::ChartSeries s;
        s.label = "α = " + samplemap::round_trip_decimal(alphas[a]);
        s.marker_label = "k* = " + std::to_string(best[a]);
        for (std::size_t m = 0; m < curve.squared_error.size(); ++m)
            s.points.emplace_back(static_cast<double>(m + 1),
                                  samplemap::bic_e(curve.squared_error[m], m + 1, n, alphas[a]));
        const double minimum = s.points[best[a] - 1].y();
        s.marker = s.points[best[a] - 1];
        lowest = std::min(lowest, minimum);
        highest = std::max(highest, minimum);
        largest_k = std::max(largest_k, best[a]);
        series.push_back(std::move(s));
    }
    samplemap::ChartOptions options;
    options.format = format;
    options.title = "BIC_E(k) = α E(k) + k ln n, n = " + std::to_string(n);
    options.x_label = "k (map size)";
    options.y_label = "BIC_E";
    options.x_range = Eigen::Vector2d(
        1, static_cast<double>(std::min(curve.squared_error.size(), 4 * largest_k)));
    options.y_range = Eigen::Vector2d(0.95 * lowest, 1.6 * highest);
    return samplemap::line_chart(series, options);
}

void run_size(const SizeFlags& flags) {
    const samplemap::LearningOptions options = flags.learning.options();
    std::vector<std::string> outputs;
    if (!flags.csv.empty()) outputs.push_back(flags.csv);
    for (const auto& [format, path] : flags.charts)
        if (!path.empty()) outputs.push_back(path);
    const bool charted = std::any_of(flags.charts.begin(), flags.charts.end(),
                                     [](const auto& chart) { return !chart.second.empty(); });
    if (charted && flags.alphas.size() > samplemap::kMaxChartSeries)
        throw UsageError("--alpha: a chart draws at most " +
                         std::to_string(samplemap::kMaxChartSeries) + " alphas, one line each");
    check_outputs(flags.input.path, outputs);

    const LoadedInput input = load_input(flags.input, options, flags.progress.printer());
    const std::size_t n = input.samples.size();
    const auto max_size = samplemap::parse_map_size(flags.max_size, n);
    if (!max_size)
        throw UsageError(
            "--max-size: expected a count from 1 to 2^53 or a percentage in (0, 100], "
            "got '" +
            flags.max_size + "'");
    if (*max_size > n)
        throw UsageError("--max-size: asks for " + std::to_string(*max_size) +
                         " samples but the data has only " + std::to_string(n));
    const samplemap::ErrorCurve curve =
        samplemap::farthest_point_error_curve(input.samples.points, *max_size, options.seed);
    std::vector<std::size_t> best;
    for (const double alpha : flags.alphas)
        best.push_back(samplemap::bic_optimal_size(curve, alpha, n));

    std::vector<std::pair<std::string, std::string>> files;
    if (!flags.csv.empty()) {
        std::string text = "k,squared_error_m2";
        for (const double alpha : flags.alphas)
            text += ",bic_alpha_" + samplemap::round_trip_decimal(alpha);
        text += "\n";
        for (std::size_t m = 0; m < curve.squared_error.size(); ++m) {
            text +=
                std::to_string(m + 1) + "," + samplemap::round_trip_decimal(curve.squared_error[m]);
            for (const double alpha : flags.alphas)
                text += "," + samplemap::round_trip_decimal(
                                  samplemap::bic_e(curve.squared_error[m], m + 1, n, alpha));
            text += "\n";
        }
        files.push_back({flags.csv, text});
    }
    for (const auto& [format, path] : flags.charts)
        if (!path.empty()) files.push_back({path, bic_chart(curve, flags.alphas, best, n, format)});
    samplemap::write_files_atomically(files);
    if (flags.json) {
        Json sizes = Json::array();
        for (std::size_t a = 0; a < flags.alphas.size(); ++a)
            sizes.push_back({{"alpha", flags.alphas[a]},
                             {"size", best[a]},
                             {"squared_error_m2", curve.squared_error[best[a] - 1]}});
        print_json({{"input", flags.input.path},
                    {"samples", n},
                    {"max_size", *max_size},
                    {"optimal_sizes", sizes},
                    {"outputs", outputs}});
        return;
    }
    std::printf("%s: %zu samples, farthest-point curve up to k = %zu\n", flags.input.path.c_str(),
                n, *max_size);
    for (std::size_t a = 0; a < flags.alphas.size(); ++a)
        std::printf("  alpha %-8g k* = %-7zu (%.2f %% of the samples, E = %.4g m^2)\n",
                    flags.alphas[a], best[a],
                    100.0 * static_cast<double>(best[a]) / static_cast<double>(n),
                    curve.squared_error[best[a] - 1]);
    for (const std::string& path : outputs)
        std::printf("  wrote %s\n", path.c_str());
}

}  // namespace

void add_size_command(CLI::App& app) {
    auto flags = std::make_shared<SizeFlags>();
    CLI::App* command =
        app.add_subcommand("size", "how many samples a map should have (BIC, Sec. 2.2)");
    command->footer(kSizeDescription);
    flags->input.add_to(*command);
    flags->learning.add_to(*command, {"max_range", "seed", "memory_budget_mb"});
    add_reals(*command, "--alpha", flags->alphas, 1e-6, 1e9, "scaling factors of E, 1/m^2");
    command
        ->add_option("--max-size", flags->max_size,
                     "largest model on the curve, a count or a percentage of the samples "
                     "(default 50%)")
        ->type_name("K|P%");
    command->add_option("--csv", flags->csv, "write the curve: k, E, and BIC_E for each alpha")
        ->type_name("FILE");
    for (const samplemap::FigureFormat format :
         {samplemap::FigureFormat::Png, samplemap::FigureFormat::Svg, samplemap::FigureFormat::Pdf})
        command
            ->add_option(std::string("--") + samplemap::figure_format_name(format),
                         flags->charts[format],
                         "draw BIC_E(k) for each alpha, k* marked (as Fig. 2.7), around the minima")
            ->type_name("FILE");
    command->add_flag("--json", flags->json, "print a JSON summary instead of text");
    flags->progress.add_to(*command);
    command->callback([flags] { run_size(*flags); });
}

}  // namespace rawlog_reducer
