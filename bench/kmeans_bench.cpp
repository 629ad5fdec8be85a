// k-means on intel (n = 155,648) from a grid-sampling model of the thesis's size k = 6,970:
// 50 iterations, on one thread and on all. bench/peers runs faiss and scikit-learn from the
// same initial means.
#include <benchmark/benchmark.h>

#include <cstdlib>

#include "samplemap/kmeans.h"
#include "samplemap/mrpt/log_reader.h"
#include "samplemap/reduce.h"
#include "samplemap/snapping.h"
#include "samplemap/squared_error.h"

namespace {

struct Problem {
    samplemap::SampleSet samples;
    std::vector<Eigen::Vector2d> initial;
};

const Problem& intel() {
    static const Problem problem = [] {
        const char* dir = std::getenv("SAMPLEMAP_DATA_DIR");
        const auto log = samplemap::mrpt_adapter::read_log(
            std::string(dir ? dir : "../shared/datasets") + "/carmen/intel-corrected.log.gz");
        Problem p;
        p.samples = samplemap::project(log);
        samplemap::ReduceOptions o;
        o.size = 6970;
        p.initial =
            samplemap::model_points(p.samples.points, samplemap::reduce(log, p.samples, o).model);
        return p;
    }();
    return problem;
}

void BM_kmeans_6970_50_iterations(benchmark::State& state) {
    samplemap::KMeansOptions options;
    options.max_iterations = 50;
    options.threads = static_cast<int>(state.range(0));
    samplemap::KMeansResult r;
    for (auto _ : state)
        r = samplemap::kmeans(intel().samples.points, intel().initial, options);
    state.counters["iterations"] = r.iterations;
    state.counters["k"] = static_cast<double>(intel().initial.size());
    state.counters["sse"] = samplemap::squared_error(intel().samples.points, r.means);
}

}  // namespace

BENCHMARK(BM_kmeans_6970_50_iterations)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
