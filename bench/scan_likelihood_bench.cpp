// The cost of one particle's weight: ln p(scan | pose) from CSampleBasedMap next to MRPT's own
// maps, on MRPT's localization_demo simplemap (the map pf-localization's demo uses).
//
// Each map is built from the simplemap the way pf-localization builds it (every scan inserted
// at its pose); the sample-based map then learns with its default pipeline (grid sampling at
// 5 cm). Every benchmark evaluates the same scans at the same 64 poses per scan, perturbed by
// up to ±0.5 m and ±10° from the scan's own pose (seed 1). Settings: CSampleBasedMap and
// CSimplePointsMap their defaults (both use every 10th beam); the 5 cm grid MRPT's likelihood
// field (Thrun) with every 10th beam and σ_hit 0.2 m. Reported: time per evaluation.
#include <benchmark/benchmark.h>
#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt/maps/CSimpleMap.h>
#include <mrpt/maps/CSimplePointsMap.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/obs/CSensoryFrame.h>

#include <cstdio>
#include <random>
#include <vector>

#include "samplemap/mrpt/CSampleBasedMap.h"

namespace {

const char* const kSimplemap = "/usr/share/mrpt/datasets/localization_demo.simplemap.gz";

struct Query {
    mrpt::obs::CObservation2DRangeScan::Ptr scan;
    mrpt::poses::CPose3D pose;
};

struct Problem {
    mrpt::maps::CSimpleMap simplemap;
    std::vector<Query> queries;
    samplemap::mrpt_adapter::CSampleBasedMap samples;
    mrpt::maps::CSimplePointsMap points;
    mrpt::maps::COccupancyGridMap2D grid{-1, 1, -1, 1, 0.05f};
};

Problem& problem() {
    static Problem p = [] {
        Problem q;
        q.simplemap.loadFromFile(kSimplemap);
        std::mt19937 rng(1);
        std::uniform_real_distribution<double> shift(-0.5, 0.5), turn(-0.1745, 0.1745);
        for (std::size_t i = 0; i < q.simplemap.size(); ++i) {
            const auto& [pose, frame] = q.simplemap.get(i);
            const auto scan = frame->getObservationByClass<mrpt::obs::CObservation2DRangeScan>();
            if (!scan) continue;
            for (int j = 0; j < 64; ++j)
                q.queries.push_back(
                    {scan, pose->getMeanVal() +
                               mrpt::poses::CPose3D(shift(rng), shift(rng), 0, turn(rng), 0, 0)});
        }
        q.samples.loadFromProbabilisticPosesAndObservations(q.simplemap);
        q.samples.learn();
        q.points.loadFromProbabilisticPosesAndObservations(q.simplemap);
        q.grid.likelihoodOptions.likelihoodMethod =
            mrpt::maps::COccupancyGridMap2D::lmLikelihoodField_Thrun;
        q.grid.likelihoodOptions.LF_decimation = 10;
        q.grid.likelihoodOptions.LF_stdHit = 0.2f;
        q.grid.loadFromProbabilisticPosesAndObservations(q.simplemap);
        std::printf("maps: %zu samples in CSampleBasedMap (of %zu points), grid %u x %u cells\n",
                    q.samples.points().size(), q.points.size(), q.grid.getSizeX(),
                    q.grid.getSizeY());
        return q;
    }();
    return p;
}

void evaluate(benchmark::State& state, const mrpt::maps::CMetricMap& map) {
    const Problem& p = problem();
    double sum = 0;
    for (auto _ : state)
        for (const Query& q : p.queries)
            sum += map.computeObservationLikelihood(*q.scan, q.pose);
    benchmark::DoNotOptimize(sum);
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * p.queries.size()));
}

void BM_CSampleBasedMap(benchmark::State& state) {
    evaluate(state, problem().samples);
}
void BM_CSimplePointsMap(benchmark::State& state) {
    evaluate(state, problem().points);
}
void BM_COccupancyGridMap2D(benchmark::State& state) {
    evaluate(state, problem().grid);
}

BENCHMARK(BM_CSampleBasedMap)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CSimplePointsMap)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_COccupancyGridMap2D)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
