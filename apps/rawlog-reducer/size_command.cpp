// rawlog-reducer size: how many samples a map should have (thesis Sec. 2.2, Fig. 2.7).
#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>
#include <utility>

#include "command_line.h"
#include "commands.h"
#include "input_options.h"
#include "json.h"
#include "samplemap/evaluation/model_size.h"
#include "samplemap/evaluation/squared_error.h"
#include "samplemap/io/output_files.h"
#include "samplemap/output/line_chart.h"

namespace rawlog_reducer {
namespace {

const char* const kSizeHelp = R"(usage: rawlog-reducer size INPUT [options]

Estimates the size of the model (thesis Sec. 2.2, Fig. 2.7): one farthest-point run gives
the squared error E(k) (Eq. 2.8, m^2) of the incremental models for every k up to
--max-size, and for each alpha the k* minimising BIC_E(k) = alpha E(k) + k ln n.

options:
  --alpha LIST       scaling factors of E (default 50,100,200, the thesis's)
  --max-size K | P%  largest model on the curve (default 50%)
  --seed N           seed of the random first sample (default 0)
  --csv FILE         write the curve: k, E, and BIC_E for each alpha
  --png FILE         draw BIC_E(k) for each alpha, k* marked (as Fig. 2.7), around the minima
  --svg FILE         the same chart as SVG
  --pdf FILE         the same chart as PDF
  --json             print a JSON summary instead of text
)";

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
        s.label = "α = " + round_trip_decimal(alphas[a]);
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

int run_size(const std::vector<std::string>& args) {
    const CommandLine cli(args, with_input_options({{"--json", "--help", "-h"},
                                                    {"--alpha", "--max-size", "--seed", "--csv",
                                                     "--png", "--svg", "--pdf"}}));
    if (cli.flag("--help") || cli.flag("-h")) {
        std::fputs(kSizeHelp, stdout);
        std::fputs(kInputOptionsHelp, stdout);
        return 0;
    }
    if (cli.positional().size() != 1) throw UsageError("size needs exactly one INPUT");
    std::vector<double> alphas;
    for (const std::string& a : split(cli.value("--alpha").value_or("50,100,200"), ',')) {
        alphas.push_back(parse_number(a, "--alpha"));
        if (!(alphas.back() > 0)) throw UsageError("--alpha values must be positive");
    }
    const double seed = cli.number("--seed", 0);
    if (seed < 0 || seed != std::floor(seed) || seed > 1.8e19)
        throw UsageError("--seed must be a non-negative integer");

    const LoadedInput input = load_input(cli.positional()[0], cli);
    const std::size_t n = input.samples.size();
    const std::size_t max_size =
        parse_size(cli.value("--max-size").value_or("50%"), n, "--max-size");
    if (max_size > n) throw UsageError("--max-size exceeds the " + std::to_string(n) + " samples");
    const samplemap::ErrorCurve curve = samplemap::farthest_point_error_curve(
        input.samples.points, max_size, static_cast<std::uint64_t>(seed));
    std::vector<std::size_t> best;
    for (double alpha : alphas)
        best.push_back(samplemap::bic_optimal_size(curve, alpha, n));

    std::vector<std::pair<std::string, std::string>> files;
    if (const auto csv = cli.value("--csv")) {
        std::string text = "k,squared_error_m2";
        for (double alpha : alphas)
            text += ",bic_alpha_" + round_trip_decimal(alpha);
        text += "\n";
        for (std::size_t m = 0; m < curve.squared_error.size(); ++m) {
            text += std::to_string(m + 1) + "," + round_trip_decimal(curve.squared_error[m]);
            for (double alpha : alphas)
                text += "," + round_trip_decimal(
                                  samplemap::bic_e(curve.squared_error[m], m + 1, n, alpha));
            text += "\n";
        }
        files.push_back({*csv, text});
    }
    for (const samplemap::FigureFormat format :
         {samplemap::FigureFormat::Png, samplemap::FigureFormat::Svg, samplemap::FigureFormat::Pdf})
        if (const auto path = cli.value(std::string("--") + samplemap::figure_format_name(format)))
            files.push_back({*path, bic_chart(curve, alphas, best, n, format)});
    samplemap::write_files_atomically(files);
    if (cli.flag("--json")) {
        std::cout << "{\"input\": " << json_string(cli.positional()[0]) << ", \"samples\": " << n
                  << ", \"max_size\": " << max_size << ", \"optimal_sizes\": [";
        for (std::size_t a = 0; a < alphas.size(); ++a)
            std::cout << (a ? ", " : "") << "{\"alpha\": " << json_number(alphas[a])
                      << ", \"size\": " << best[a]
                      << ", \"squared_error_m2\": " << json_number(curve.squared_error[best[a] - 1])
                      << "}";
        std::cout << "]}\n";
    } else {
        std::printf("%s: %zu samples, farthest-point curve up to k = %zu\n",
                    cli.positional()[0].c_str(), n, max_size);
        for (std::size_t a = 0; a < alphas.size(); ++a)
            std::printf("  alpha %-8g k* = %-7zu (%.2f %% of the samples, E = %.4g m^2)\n",
                        alphas[a], best[a],
                        100.0 * static_cast<double>(best[a]) / static_cast<double>(n),
                        curve.squared_error[best[a] - 1]);
        for (const auto& file : files)
            std::printf("  wrote %s\n", file.first.c_str());
    }
    return 0;
}

}  // namespace

const Command kSizeCommand{"size", "how many samples a map should have (BIC, Sec. 2.2)", run_size};

}  // namespace rawlog_reducer
