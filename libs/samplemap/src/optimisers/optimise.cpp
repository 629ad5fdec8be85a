#include "samplemap/optimisers/optimise.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <optional>

#include "enum_names.h"
#include "optimisers/snapping.h"

namespace samplemap {
namespace {

constexpr detail::EnumName<Optimiser> kOptimiserNames[] = {
    {Optimiser::KMeans, "kmeans"}, {Optimiser::Fuzzy, "fuzzy"}, {Optimiser::Annealing, "sa"}};

double model_log_likelihood(const std::vector<Eigen::Vector2d>& samples, const Model& model,
                            const LikelihoodOptions& options) {
    return log_likelihood(samples, model_points(samples, model), options).value;
}

}  // namespace

std::optional<Optimiser> parse_optimiser(const std::string& name) {
    return detail::enum_from_name(kOptimiserNames, name);
}

const char* optimiser_name(Optimiser optimiser) {
    return detail::name_of(kOptimiserNames, optimiser);
}

Model optimise(const std::vector<Eigen::Vector2d>& samples, const Model& model, Optimiser optimiser,
               const OptimiseOptions& options, OptimiseReport& report) {
    report.log_likelihood_before = model_log_likelihood(samples, model, options.likelihood);
    std::vector<Eigen::Vector2d> means;
    switch (optimiser) {
        case Optimiser::KMeans: {
            KMeansOptions k = options.kmeans;
            if (options.progress)
                k.progress = [&](int iteration, std::size_t changed) {
                    options.progress(static_cast<std::uint64_t>(iteration),
                                     std::to_string(changed) + " assignments changed");
                };
            KMeansResult r = kmeans(samples, model_points(samples, model), k);
            report.iterations = static_cast<std::uint64_t>(r.iterations);
            means = std::move(r.means);
            break;
        }
        case Optimiser::Fuzzy: {
            FuzzyKMeansOptions f = options.fuzzy;
            if (options.progress)
                f.progress = [&](int iteration, double ll, double shift) {
                    char status[96];
                    std::snprintf(status, sizeof(status),
                                  "log-likelihood %.1f, largest move %.3g m", ll, shift);
                    options.progress(static_cast<std::uint64_t>(iteration), status);
                };
            FuzzyKMeansResult r = fuzzy_kmeans(samples, model_points(samples, model), f);
            report.iterations = static_cast<std::uint64_t>(r.iterations);
            means = std::move(r.means);
            break;
        }
        case Optimiser::Annealing: {
            AnnealingOptions a = options.annealing;
            const auto start = std::chrono::steady_clock::now();
            std::optional<std::uint64_t> planned;  // the moves this run will make
            if (options.progress)
                a.progress = [&](std::uint64_t iteration, double temperature, double ll) {
                    // The first call follows the first temperature step, at t0.
                    if (!planned) {
                        planned = schedule_length(temperature, model.size(), a);
                        if (a.iterations > 0) planned = std::min(*planned, a.iterations);
                    }
                    const double elapsed =
                        std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
                            .count();
                    const double moves_left =
                        static_cast<double>(*planned > iteration ? *planned - iteration : 0);
                    const double eta = elapsed / static_cast<double>(iteration) * moves_left;
                    char status[128];
                    std::snprintf(status, sizeof(status),
                                  "temperature %.4g, log-likelihood %.1f, about %.0f s left",
                                  temperature, ll, eta);
                    options.progress(iteration, status);
                };
            const AnnealingResult r = simulated_annealing(samples, model, a);
            report.iterations = r.iterations;
            report.log_likelihood_after = r.best_log_likelihood;
            return r.best;
        }
    }
    Model snapped = snap_to_distinct_samples(samples, means);
    report.log_likelihood_after = model_log_likelihood(samples, snapped, options.likelihood);
    return snapped;
}

}  // namespace samplemap
