// Reproduces the optimiser experiments of Sec. 5.2-5.3 (Tables 5.1-5.6, Fig. 5.7): for each
// reducer at the thesis's four reference sizes, the log-likelihood (σ = 5 cm) of the start and
// after each optimiser, with iterations and seconds.
// Usage: thesis_tables LOG SIZE... [--optimise kmeans,...]   e.g. the Sieg Hall sizes
//        thesis_tables seattle-corrected.log.gz 2539 4028 9278 21290
#include <chrono>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "samplemap/mrpt/log_reader.h"
#include "samplemap/optimise.h"
#include "samplemap/reduce.h"

int main(int argc, char** argv) {
    if (argc < 3) {
        std::fprintf(stderr, "usage: thesis_tables LOG SIZE... [--optimise kmeans,...]\n");
        return 2;
    }
    try {
        std::vector<std::size_t> sizes;
        std::vector<samplemap::Optimiser> chain = {samplemap::Optimiser::KMeans};
        for (int a = 2; a < argc; ++a) {
            const std::string arg = argv[a];
            if (arg == "--optimise" && a + 1 < argc) {
                chain.clear();
                std::string list = argv[++a];
                for (std::size_t start = 0; start <= list.size();) {
                    const std::size_t end = std::min(list.find(',', start), list.size());
                    const auto o = samplemap::parse_optimiser(list.substr(start, end - start));
                    if (!o) throw std::runtime_error("unknown optimiser in " + list);
                    chain.push_back(*o);
                    start = end + 1;
                }
            } else {
                sizes.push_back(std::stoul(arg));
            }
        }
        const auto log = samplemap::mrpt_adapter::read_log(argv[1]);
        const auto samples = samplemap::project(log);
        std::printf("%s: %zu samples; log-likelihood at sigma 0.05 m (2-D normaliser)\n", argv[1],
                    samples.size());
        std::printf("%-4s %7s %14s", "", "size", "start LL");
        for (const auto o : chain)
            std::printf("   %-8s %14s %5s %8s", samplemap::optimiser_name(o), "LL", "iter",
                        "seconds");
        std::printf("\n");
        for (const char* method : {"gbs", "ic", "fps", "ogs"}) {
            for (std::size_t size : sizes) {
                samplemap::ReduceOptions ro;
                ro.method = *samplemap::parse_reduce_method(method);
                ro.size = size;
                const auto reduction = samplemap::reduce(log, samples, ro);
                samplemap::Model model = reduction.model;
                std::vector<samplemap::OptimiseReport> reports;
                std::vector<double> seconds;
                for (const auto o : chain) {
                    samplemap::OptimiseReport report;
                    const auto start = std::chrono::steady_clock::now();
                    model = samplemap::optimise(samples.points, model, o, {}, report);
                    seconds.push_back(
                        std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
                            .count());
                    reports.push_back(report);
                }
                std::printf("%-4s %7zu %14.1f", method, reduction.model.size(),
                            reports.front().log_likelihood_before);
                for (std::size_t s = 0; s < chain.size(); ++s)
                    std::printf("   %-8s %14.1f %5d %8.2f", "", reports[s].log_likelihood_after,
                                reports[s].iterations, seconds[s]);
                std::printf("\n");
                std::fflush(stdout);
            }
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "thesis_tables: %s\n", e.what());
        return 1;
    }
    return 0;
}
