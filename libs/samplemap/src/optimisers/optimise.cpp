#include "samplemap/optimisers/optimise.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "enum_names.h"
#include "optimisers/fuzzy_kmeans.h"
#include "optimisers/kmeans.h"
#include "optimisers/snapping.h"
#include "samplemap/evaluation/likelihood.h"

namespace samplemap {
namespace {

constexpr detail::EnumName<Optimiser> kOptimiserNames[] = {
    {Optimiser::KMeans, "kmeans"}, {Optimiser::Fuzzy, "fuzzy"}, {Optimiser::Annealing, "sa"}};

double model_log_likelihood(const std::vector<Eigen::Vector2d>& samples, const Model& model,
                            double sigma, int threads) {
    LikelihoodOptions o;
    o.sigma = sigma;
    o.threads = threads;
    return log_likelihood(samples, model_points(samples, model), o).value;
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
    report.log_likelihood_before =
        model_log_likelihood(samples, model, options.sigma, options.threads);
    std::vector<Eigen::Vector2d> means;
    switch (optimiser) {
        case Optimiser::KMeans: {
            KMeansOptions k;
            k.threads = options.threads;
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
            FuzzyKMeansOptions f;
            f.sigma = options.sigma;
            f.epsilon = options.epsilon;
            f.max_iterations = options.fuzzy_iterations;
            f.threads = options.threads;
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
            a.sigma = options.sigma;
            const auto start = std::chrono::steady_clock::now();
            if (options.progress)
                a.progress = [&](std::uint64_t iteration, double temperature, double ll) {
                    // The schedule is geometric, so the temperature steps left are known:
                    // ⌈log_α(t_f / t)⌉ of m moves each (Eq. 4.24).
                    const double m = static_cast<double>(
                        a.steps_per_temperature > 0 ? a.steps_per_temperature : model.size());
                    const double steps_left =
                        std::max(0.0, std::ceil(std::log(a.final_temperature / temperature) /
                                                std::log(a.cooling)) -
                                          1.0);
                    const double elapsed =
                        std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
                            .count();
                    double moves_left = steps_left * m;
                    if (a.max_iterations > 0)
                        moves_left =
                            std::min(moves_left, static_cast<double>(a.max_iterations - iteration));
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
    report.log_likelihood_after =
        model_log_likelihood(samples, snapped, options.sigma, options.threads);
    return snapped;
}

}  // namespace samplemap
