// rawlog-reducer evaluate: how well any map, ours or another tool's, explains the data
// (thesis Ch. 2: Eq. 2.7, Eq. 2.8, BIC_E of Sec. 2.2).
#include <cstdio>
#include <filesystem>

#include "app_options.h"
#include "commands.h"
#include "geometry/bounding_box.h"
#include "geometry/point_grid.h"
#include "samplemap/evaluation/likelihood.h"
#include "samplemap/evaluation/squared_error.h"
#include "samplemap/io/input_error.h"
#include "samplemap/io/map_file.h"
#include "samplemap/io/point_file_reader.h"
#include "samplemap/learning/stage_options.h"
#include "samplemap/mrpt/CSampleBasedMap.h"

namespace rawlog_reducer {
namespace {

const char* const kEvaluateDescription =
    R"(Evaluates a map against the data of a log, as Chapter 2 does: the log-likelihood of
the samples under the map's mixture of Gaussians (Eq. 2.7 with the 2-D normaliser 1/(2 pi
sigma^2); for each --sigma, as Fig. 2.3 shows it), the squared error E (Eq. 2.8, each sample
to its nearest map point), BIC_E = alpha E + k ln n (Sec. 2.2) for each --alpha, and the share
of map points that are real samples (within 1e-9 m of one). MAP is a .samplemap, or the points
of another tool's map: .ply (ASCII or binary little-endian, float or double x and y), .pcd
(PCL, ASCII or binary) or .txt (x y per line, blanks or commas, '#' comments). The default
sigma is the one a .samplemap was learned with, else 0.05 m. A .samplemap learned from other
data (its recorded log name and sample count) gets a warning.)";

/// A map point within this distance of a sample is that sample: far below a laser's
/// resolution, far above the rounding of a coordinate written in decimal and read back.
constexpr double kSameSample = 1e-9;

struct EvaluateFlags {
    InputFlags input;
    LearningFlags learning;  // --max-range
    std::string map;
    std::vector<double> sigmas;
    std::vector<double> alphas = {50, 100, 200};
    bool json = false;
    ProgressFlags progress;
};

struct LoadedMap {
    std::vector<Eigen::Vector2d> points;
    std::string format;
    /// The learning σ of a .samplemap, else the default options'.
    double sigma = samplemap::LearningOptions{}.sigma;
};

LoadedMap load_map(const std::string& path, const InputFlags& flags, const LoadedInput& input) {
    LoadedMap map;
    const std::string bytes = flags.read(path);
    if (samplemap::is_map_file(bytes, path)) {
        samplemap::mrpt_adapter::CSampleBasedMap sample_map;
        sample_map.loadFromData(bytes, path);
        warn_if_other_data(path, sample_map.input().name, sample_map.input().samples,
                           input.log.source, input.samples.size());
        map.points = sample_map.points();
        map.format = "samplemap";
        map.sigma = sample_map.learningOptions.sigma;
        if (map.points.empty()) throw samplemap::InputError::at(path, "the map has no points");
        return map;
    }
    map.points = samplemap::parse_point_file(bytes, path);
    map.format = std::filesystem::path(path).extension().string().substr(1);
    return map;
}

/// Map points that are samples: within kSameSample of one.
std::size_t real_samples(const std::vector<Eigen::Vector2d>& map,
                         const std::vector<Eigen::Vector2d>& samples) {
    const samplemap::PointGrid grid(samples, samplemap::cell_size_for(samples, 4));
    std::size_t count = 0;
    for (const Eigen::Vector2d& p : map)
        if (grid.nearest(p).squared_distance <= kSameSample * kSameSample) ++count;
    return count;
}

void run_evaluate(const EvaluateFlags& flags) {
    const samplemap::LearningOptions options = flags.learning.options();
    const LoadedInput input = load_input(flags.input, options, flags.progress.printer());
    const LoadedMap map = load_map(flags.map, flags.input, input);
    const std::vector<double> sigmas = flags.sigmas.empty() ? std::vector{map.sigma} : flags.sigmas;
    const std::vector<Eigen::Vector2d>& data = input.samples.points;
    const std::size_t n = data.size(), k = map.points.size();

    std::vector<samplemap::LogLikelihood> likelihoods;
    for (const double sigma : sigmas) {
        samplemap::LearningOptions at_sigma = options;
        at_sigma.sigma = sigma;
        likelihoods.push_back(
            samplemap::log_likelihood(data, map.points, samplemap::likelihood_options(at_sigma)));
    }
    const double error = samplemap::squared_error(data, map.points);
    const std::size_t real = real_samples(map.points, data);
    const double real_share = static_cast<double>(real) / static_cast<double>(k);

    if (flags.json) {
        Json ll = Json::array();
        for (std::size_t s = 0; s < sigmas.size(); ++s)
            ll.push_back({{"sigma_m", sigmas[s]},
                          {"log_likelihood", likelihoods[s].value},
                          {"error_bound", likelihoods[s].error_bound}});
        Json bic = Json::array();
        for (const double alpha : flags.alphas)
            bic.push_back({{"alpha", alpha}, {"bic_e", samplemap::bic_e(error, k, n, alpha)}});
        print_json({{"input", flags.input.path},
                    {"map", flags.map},
                    {"format", map.format},
                    {"samples", n},
                    {"points", k},
                    {"log_likelihood", ll},
                    {"squared_error_m2", error},
                    {"bic_e", bic},
                    {"real_samples", real},
                    {"real_sample_share", real_share}});
        return;
    }
    std::printf("%s (%s): %zu points against the %zu samples of %s\n", flags.map.c_str(),
                map.format.c_str(), k, n, flags.input.path.c_str());
    for (std::size_t s = 0; s < sigmas.size(); ++s)
        std::printf("  log-likelihood  %.1f (sigma %g m; Eq. 2.7, 2-D normaliser)\n",
                    likelihoods[s].value, sigmas[s]);
    std::printf("  squared error   %.4f m^2 (Eq. 2.8)\n", error);
    for (const double alpha : flags.alphas)
        std::printf("  BIC_E           %.1f (alpha %g)\n", samplemap::bic_e(error, k, n, alpha),
                    alpha);
    std::printf("  real samples    %zu of %zu map points (%.2f %%)\n", real, k, 100 * real_share);
}

}  // namespace

void add_evaluate_command(CLI::App& app) {
    auto flags = std::make_shared<EvaluateFlags>();
    CLI::App* command = app.add_subcommand(
        "evaluate", "log-likelihood, squared error and BIC of any map against a log (Ch. 2)");
    command->footer(kEvaluateDescription);
    flags->input.add_to(*command);
    command->add_option("MAP", flags->map, "the map: .samplemap, .ply, .pcd or .txt")->required();
    flags->learning.add_to(*command, {"max_range", "memory_budget_mb"});
    add_reals(*command, "--sigma", flags->sigmas, 1e-4, 1e3,
              "standard deviations of the mixture, metres (a .samplemap's own by default)");
    add_reals(*command, "--alpha", flags->alphas, 1e-6, 1e9,
              "scaling factors of E in BIC_E, 1/m^2");
    command->add_flag("--json", flags->json, "print one JSON object instead of text");
    flags->progress.add_to(*command);
    command->callback([flags] { run_evaluate(*flags); });
}

}  // namespace rawlog_reducer
