// Reproduces the optimiser experiments of Sec. 5.2-5.4 (Tables 5.1-5.6, Fig. 5.7, 5.12): for
// each reducer at the thesis's four reference sizes, the log-likelihood (the default σ) of the
// start and after each column's optimisers, with iterations and seconds, all with the
// pipeline's default options. Every column starts from the
// reducer's model; "kmeans>fuzzy" chains optimisers within a column.
// Usage: thesis_tables LOG SIZE... [--columns kmeans,fuzzy,...]   e.g. the Sieg Hall sizes
//        thesis_tables seattle-corrected.log.gz 2539 4028 9278 21290 --columns kmeans,fuzzy
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "samplemap/learning/stage_options.h"
#include "samplemap/mrpt/log_reader.h"
#include "samplemap/optimisers/optimise.h"
#include "samplemap/reducers/reduce.h"
#include "text_lists.h"

using samplemap::bench::split;

int main(int argc, char** argv) {
    if (argc < 3) {
        std::fprintf(stderr, "usage: thesis_tables LOG SIZE... [--columns kmeans,fuzzy,...]\n");
        return 2;
    }
    try {
        std::vector<std::size_t> sizes;
        std::vector<std::string> columns = {"kmeans"};
        for (int a = 2; a < argc; ++a) {
            const std::string arg = argv[a];
            if (arg == "--columns" && a + 1 < argc)
                columns = split(argv[++a], ',');
            else
                sizes.push_back(std::stoul(arg));
        }
        std::vector<std::vector<samplemap::Optimiser>> chains;
        for (const std::string& column : columns) {
            chains.emplace_back();
            for (const std::string& name : split(column, '>')) {
                const auto o = samplemap::parse_optimiser(name);
                if (!o) throw std::runtime_error("unknown optimiser " + name);
                chains.back().push_back(*o);
            }
        }
        samplemap::LearningOptions learning;
        const samplemap::OptimiseOptions optimise = samplemap::optimise_options(learning);
        const auto log = samplemap::mrpt_adapter::read_log(argv[1]);
        const auto samples = samplemap::project(log, samplemap::projection_options(learning));
        std::printf("%s: %zu samples; log-likelihood at sigma %g m (2-D normaliser)\n", argv[1],
                    samples.size(), learning.sigma);
        std::printf("%-4s %7s %14s", "", "size", "start LL");
        for (const std::string& column : columns)
            std::printf("   %-12s %12s %5s %7s", column.c_str(), "LL", "iter", "seconds");
        std::printf("\n");
        for (const char* method : {"gbs", "ic", "fps", "ogs"}) {
            for (std::size_t size : sizes) {
                samplemap::set_learning_option(learning, "reducer", method);
                learning.size = std::to_string(size);
                const auto start_model =
                    samplemap::reduce(log, samples,
                                      samplemap::reduce_options(learning, samples.points))
                        .model;
                std::printf("%-4s %7zu", method, start_model.size());
                bool first = true;
                for (const auto& chain : chains) {
                    samplemap::Model model = start_model;
                    samplemap::OptimiseReport report;
                    std::uint64_t iterations = 0;
                    double start_ll = 0.0;
                    const auto start = std::chrono::steady_clock::now();
                    for (const auto o : chain) {
                        model = samplemap::optimise(samples.points, model, o, optimise, report);
                        if (iterations == 0) start_ll = report.log_likelihood_before;
                        iterations += report.iterations;
                    }
                    const double seconds =
                        std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
                            .count();
                    if (first) std::printf(" %14.1f", start_ll);
                    first = false;
                    std::printf("   %-12s %12.1f %5llu %7.2f", "", report.log_likelihood_after,
                                static_cast<unsigned long long>(iterations), seconds);
                }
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
