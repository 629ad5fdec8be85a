// Reading a log into samples: samplemap's reader against MRPT's own CARMEN tools, same file;
// and the cost of decoding an MRPT archive in a child process (the reader's default) against
// decoding it in this one, on intel written as an MRPT simplemap (the largest MRPT file here).
//
// MRPT's path is carmen_log_parse_line (which, without PARAM lines, assumes 0.5° beams and so
// loads a 180-beam log as a 90° scan: its points are wrong, but the work is comparable) and
// CSimplePointsMap::insertObservation. Both start from the gzipped log on disk.
#include <benchmark/benchmark.h>

#include <mrpt/io/CFileGZInputStream.h>
#include <mrpt/maps/CSimplePointsMap.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/obs/carmen_log_tools.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "bench_data.h"
#include "samplemap/evaluation/dataset_stats.h"
#include "samplemap/geometry/projection.h"
#include "samplemap/io/file_reader.h"
#include "samplemap/learning/stage_options.h"
#include "samplemap/mrpt/log_reader.h"
#include "samplemap/mrpt/scan_alignment.h"

namespace {

void BM_samplemap_read_project_stats(benchmark::State& state) {
    const std::string path = samplemap::bench::carmen_log_path("intel");
    std::size_t samples = 0;
    for (auto _ : state) {
        const auto log = samplemap::mrpt_adapter::read_log(path);
        const auto set =
            samplemap::project(log, samplemap::projection_options(samplemap::LearningOptions{}));
        const auto stats = samplemap::dataset_stats(log, set);
        samples = stats.samples;
        benchmark::DoNotOptimize(stats);
    }
    state.counters["samples"] = static_cast<double>(samples);
}

void BM_mrpt_carmen_to_points_map(benchmark::State& state) {
    const std::string path = samplemap::bench::carmen_log_path("intel");
    std::size_t points = 0;
    for (auto _ : state) {
        std::istringstream text(samplemap::read_input_file(path));
        mrpt::maps::CSimplePointsMap map;
        map.insertionOptions.minDistBetweenLaserPoints = 0;
        std::vector<mrpt::obs::CObservation::Ptr> observations;
        while (mrpt::obs::carmen_log_parse_line(text, observations, mrpt::system::now())) {
            for (const auto& o : observations)
                if (auto scan = std::dynamic_pointer_cast<mrpt::obs::CObservation2DRangeScan>(o))
                    map.insertObservation(*scan);
        }
        points = map.size();
        benchmark::DoNotOptimize(points);
    }
    state.counters["samples"] = static_cast<double>(points);
}

// Argument 1: in a child process (ReadOptions::isolate_mrpt_decoding), 0: in this one.
void BM_mrpt_simplemap_decoding(benchmark::State& state) {
    static const std::string bytes = [] {  // gunzipped, as parse_log takes it
        const auto path = std::filesystem::temp_directory_path() / "reading_bench.simplemap.gz";
        std::ofstream(path, std::ios::binary)
            << samplemap::mrpt_adapter::simplemap_file_bytes(samplemap::bench::intel_log());
        std::string gunzipped = samplemap::read_input_file(path.string());
        std::filesystem::remove(path);
        return gunzipped;
    }();
    samplemap::mrpt_adapter::ReadOptions options;
    options.isolate_mrpt_decoding = state.range(0) != 0;
    std::size_t scans = 0;
    for (auto _ : state) {
        const auto log = samplemap::mrpt_adapter::parse_log(bytes, "intel.simplemap", options);
        scans = log.scans.size();
        benchmark::DoNotOptimize(scans);
    }
    state.counters["scans"] = static_cast<double>(scans);
    state.counters["MiB"] = static_cast<double>(bytes.size()) / (1 << 20);
}

}  // namespace

BENCHMARK(BM_mrpt_simplemap_decoding)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_samplemap_read_project_stats)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_mrpt_carmen_to_points_map)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
