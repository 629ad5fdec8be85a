// The cost of one particle's weight, ln p(scan | pose), and the memory it takes: CSampleBasedMap
// next to MRPT's CSimplePointsMap and 5 cm COccupancyGridMap2D, each called as MRPT's particle
// filter calls it (computeObservationLikelihood), on two datasets at three likelihood widths σ.
//
// Datasets: MRPT's localization_demo simplemap (the map pf-localization's demo uses; every scan
// builds the maps and is queried), and intel as bench/localisation_experiment splits it (the
// even scans build the maps, the odd ones are queried; beams that are not samples are invalid;
// the grid gets its scans laid out for its insertion). Every case evaluates the same scans at
// the same 64 poses per scan, the scan's own pose moved by up to ±0.5 m and ±10° (seed 1).
//
// Settings, as in the experiment: CSampleBasedMap learns 5 % of the samples (ic, then fuzzy
// k-means, σ = 0.05 m, seed 0) and scores every 10th beam by its mixture at σ with 5 %
// outliers, from its lattice (the default) and exactly (`/exact`); CSimplePointsMap keeps every
// sample and scores every 10th beam with sigma_dist = 2σ²/18 (a Gaussian of σ per beam, as its
// score is a mean over the 18 beams) capped at 0.6 m; the grid is MRPT's likelihood field
// (likelihoodMethod=4) with every 10th beam, σ_hit = σ, z_hit 0.95, z_random 0.05 over 10 m,
// cache on.
//
// Counters: time_per_particle (one computeObservationLikelihood call) and bytes, the map with
// every cache it builds for the likelihood. For CSampleBasedMap that is its points and
// localisationModelBytes() (what rawlog-reducer memory reports); for MRPT's maps it is what the
// allocator holds for the map after it was built and every query evaluated once (the grid's
// likelihood cache, the points map's k-d tree), measured by mallinfo2(). The observations'
// own caches (MRPT keeps a points map in each scan) are built beforehand and not counted.
//
// Nothing is printed but the benchmark's report, so --benchmark_format=json is plain JSON.
#include <benchmark/benchmark.h>
#include <malloc.h>
#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt/maps/CSimpleMap.h>
#include <mrpt/maps/CSimplePointsMap.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/obs/CSensoryFrame.h>
#include <mrpt/poses/CPose3DPDFGaussian.h>

#include <cstdio>
#include <functional>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "bench_data.h"
#include "localisation_scans.h"
#include "mrpt/odometry_rawlog.h"
#include "samplemap/learning/stage_options.h"
#include "samplemap/mrpt/CSampleBasedMap.h"

namespace {

using samplemap::mrpt_adapter::CSampleBasedMap;
using Observation = mrpt::obs::CObservation2DRangeScan;

constexpr double kSigmas[] = {0.05, 0.10, 0.20};
constexpr unsigned kDecimation = 10;
constexpr int kBeamsScored = 18;  // of 180 (both datasets), for CSimplePointsMap's sigma_dist

struct Query {
    Observation::Ptr scan;
    mrpt::poses::CPose3D pose;
};

struct Dataset {
    mrpt::maps::CSimpleMap points_map;  ///< what the points maps and our map are built from
    mrpt::maps::CSimpleMap grid_map;    ///< the same scans laid out for the grid's insertion
    std::vector<Query> queries;
    std::vector<Eigen::Vector2d> samples;  ///< our learned map
};

void add_queries(Dataset& d, const Observation::Ptr& scan, const mrpt::poses::CPose3D& pose,
                 std::mt19937& rng) {
    std::uniform_real_distribution<double> shift(-0.5, 0.5), turn(-0.1745, 0.1745);
    for (int j = 0; j < 64; ++j)
        d.queries.push_back(
            {scan, pose + mrpt::poses::CPose3D(shift(rng), shift(rng), 0, turn(rng), 0, 0)});
}

samplemap::LearningOptions learning_options() {
    samplemap::LearningOptions o;
    o.reducer = samplemap::ReduceMethod::IncrementalClustering;
    o.size = "5%";
    o.optimisers = {samplemap::Optimiser::Fuzzy};
    o.seed = 0;
    return o;
}

Dataset localization_demo() {
    Dataset d;
    d.points_map.loadFromFile("/usr/share/mrpt/datasets/localization_demo.simplemap.gz");
    d.grid_map = d.points_map;
    std::mt19937 rng(1);
    CSampleBasedMap learner;
    learner.learningOptions = learning_options();
    for (std::size_t i = 0; i < d.points_map.size(); ++i) {
        const auto& [pose, frame] = d.points_map.get(i);
        const auto scan = frame->getObservationByClass<Observation>();
        if (!scan) continue;
        learner.insertObservation(*scan, pose->getMeanVal());
        add_queries(d, Observation::Create(*scan), pose->getMeanVal(), rng);
    }
    learner.learn();
    d.samples = learner.points();
    return d;
}

Dataset intel() {
    Dataset d;
    const samplemap::ScanLog& log = samplemap::bench::intel_log();
    samplemap::ScanLog map_scans;
    map_scans.source = log.source;
    std::mt19937 rng(1);
    const samplemap::ProjectionOptions range =
        samplemap::projection_options(samplemap::LearningOptions{});
    for (std::size_t i = 0; i < log.scans.size(); ++i) {
        const samplemap::Scan& scan = log.scans[i];
        const Observation::Ptr obs = samplemap::mrpt_adapter::sample_observation(scan, range, 0.0);
        const mrpt::poses::CPose3D pose(scan.robot_pose.x, scan.robot_pose.y, 0,
                                        scan.robot_pose.theta, 0, 0);
        if (i % 2 == 1) {
            add_queries(d, obs, pose, rng);
            continue;
        }
        map_scans.scans.push_back(scan);
        const auto pdf = mrpt::poses::CPose3DPDFGaussian::Create(pose);
        auto frame = mrpt::obs::CSensoryFrame::Create();
        frame->insert(obs);
        d.points_map.insert(pdf, frame);
        auto grid_obs = Observation::Create(*obs);
        samplemap::bench::lay_out_for_grid(*grid_obs);
        auto grid_frame = mrpt::obs::CSensoryFrame::Create();
        grid_frame->insert(grid_obs);
        d.grid_map.insert(pdf, grid_frame);
    }
    d.samples = samplemap::learn(map_scans, learning_options()).points();
    return d;
}

const Dataset& dataset(const std::string& name) {
    static std::map<std::string, Dataset> cache;
    auto it = cache.find(name);
    if (it == cache.end())
        it = cache.emplace(name, name == "intel" ? intel() : localization_demo()).first;
    return it->second;
}

/// Bytes the allocator has handed out and not got back, in every arena and mapping.
std::size_t heap_in_use() {
    const struct mallinfo2 info = mallinfo2();
    return info.uordblks + info.hblkhd;
}

/// Each map is queried with its own copies of the scans: MRPT caches, in each observation, the
/// points map built by the first map that scores it, with that map's options.
std::vector<Query> own_queries(const std::vector<Query>& queries) {
    std::map<const Observation*, Observation::Ptr> copies;
    std::vector<Query> own;
    for (const Query& q : queries) {
        auto& copy = copies[q.scan.get()];
        if (!copy) copy = Observation::Create(*q.scan);
        own.push_back({copy, q.pose});
    }
    return own;
}

struct Case {
    std::unique_ptr<mrpt::maps::CMetricMap> map;
    std::vector<Query> queries;
    double bytes = 0;
};

/// Builds the map with `make` and measures its bytes around the build and one evaluation of
/// every query, with the observations' own caches built before (`prepare`).
Case measured(const std::vector<Query>& queries,
              const std::function<std::unique_ptr<mrpt::maps::CMetricMap>()>& make,
              const std::function<void(const Observation&)>& prepare) {
    Case c;
    c.queries = own_queries(queries);
    for (const Query& q : c.queries)
        prepare(*q.scan);
    const std::size_t before = heap_in_use();
    c.map = make();
    for (const Query& q : c.queries)
        c.map->computeObservationLikelihood(*q.scan, q.pose);
    c.bytes = static_cast<double>(heap_in_use() - before);
    return c;
}

Case sample_based_case(const Dataset& d, double sigma, double lattice_step) {
    Case c;
    c.queries = own_queries(d.queries);
    auto map = std::make_unique<CSampleBasedMap>();
    map->setPoints(d.samples, {"bench", 0});
    map->likelihoodOptions.mixture.sigma = sigma;
    map->likelihoodOptions.mixture.lattice_step = lattice_step;
    map->likelihoodOptions.mixture.outlier_weight = 0.05;
    map->likelihoodOptions.decimation = kDecimation;
    c.bytes = static_cast<double>(map->points().size() * 2 * sizeof(double) +
                                  map->localisationModelBytes());
    c.map = std::move(map);
    return c;
}

Case points_case(const Dataset& d, double sigma) {
    mrpt::maps::CPointsMap::TInsertionOptions insertion;
    insertion.minDistBetweenLaserPoints = 0;
    insertion.isPlanarMap = true;
    return measured(
        d.queries,
        [&] {
            auto map = std::make_unique<mrpt::maps::CSimplePointsMap>();
            map->insertionOptions = insertion;
            map->likelihoodOptions.sigma_dist = 2 * sigma * sigma / kBeamsScored;
            map->likelihoodOptions.max_corr_distance = 0.6;
            map->likelihoodOptions.decimation = kDecimation;
            map->loadFromProbabilisticPosesAndObservations(d.points_map);
            return map;
        },
        [&](const Observation& scan) {
            scan.buildAuxPointsMap<mrpt::maps::CPointsMap>(&insertion);
        });
}

Case grid_case(const Dataset& d, double sigma) {
    constexpr float kResolution = 0.05f;
    return measured(
        d.queries,
        [&] {
            auto map = std::make_unique<mrpt::maps::COccupancyGridMap2D>(-1, 1, -1, 1, kResolution);
            map->insertionOptions.maxDistanceInsertion = 15;
            map->insertionOptions.considerInvalidRangesAsFreeSpace = true;
            auto& o = map->likelihoodOptions;
            o.likelihoodMethod = mrpt::maps::COccupancyGridMap2D::lmLikelihoodField_Thrun;
            o.LF_decimation = kDecimation;
            o.LF_stdHit = static_cast<float>(sigma);
            o.LF_zHit = 0.95f;
            o.LF_zRandom = 0.05f;
            o.LF_maxRange = 10;
            o.LF_maxCorrsDistance = 0.6f;
            o.enableLikelihoodCache = true;
            map->loadFromProbabilisticPosesAndObservations(d.grid_map);
            return map;
        },
        [&](const Observation& scan) {
            // The points map the grid's likelihood field builds for itself, with its options.
            mrpt::maps::CPointsMap::TInsertionOptions opts;
            opts.minDistBetweenLaserPoints = kResolution * 0.5f;
            opts.isPlanarMap = true;
            scan.buildAuxPointsMap<mrpt::maps::CPointsMap>(&opts);
        });
}

void evaluate(benchmark::State& state, const std::function<Case()>& make) {
    const Case c = make();
    double sum = 0;
    for (const Query& q : c.queries)  // warm up: every cache is built before timing
        sum += c.map->computeObservationLikelihood(*q.scan, q.pose);
    for (auto _ : state)
        for (const Query& q : c.queries)
            sum += c.map->computeObservationLikelihood(*q.scan, q.pose);
    benchmark::DoNotOptimize(sum);
    const double particles = static_cast<double>(c.queries.size());
    state.counters["time_per_particle"] = benchmark::Counter(
        particles, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
    state.counters["bytes"] =
        benchmark::Counter(c.bytes, benchmark::Counter::kDefaults, benchmark::Counter::kIs1024);
}

void register_cases() {
    for (const std::string name : {"localization_demo", "intel"})
        for (const double sigma : kSigmas) {
            char tail[64];
            std::snprintf(tail, sizeof tail, "/%s/sigma=%.2f", name.c_str(), sigma);
            const std::string t = tail;
            const auto add = [&](const std::string& label, std::function<Case()> make) {
                benchmark::RegisterBenchmark(label.c_str(), [make](benchmark::State& state) {
                    evaluate(state, make);
                })->Unit(benchmark::kMillisecond);
            };
            add("BM_CSampleBasedMap" + t, [=] {
                return sample_based_case(dataset(name), sigma,
                                         samplemap::ScanLikelihoodOptions().lattice_step);
            });
            add("BM_CSampleBasedMap" + t + "/exact",
                [=] { return sample_based_case(dataset(name), sigma, 0); });
            add("BM_CSimplePointsMap" + t, [=] { return points_case(dataset(name), sigma); });
            add("BM_COccupancyGridMap2D" + t, [=] { return grid_case(dataset(name), sigma); });
        }
}

}  // namespace

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    register_cases();
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
