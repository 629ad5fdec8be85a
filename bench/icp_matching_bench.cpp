// The cost of one ICP matching step, determineMatching2D() and determineMatching3D():
// CSampleBasedMap (the two nearest map points from its PointGrid, and the virtual point between
// them) next to MRPT's CSimplePointsMap (the nearest point from its k-d tree) over the same
// points, and the brute-force loop the tests use as reference, on MRPT's Malaga simplemap; and
// squareDistanceToClosestCorrespondence(), which Levenberg-Marquardt ICP asks three times per
// pair, for every scan point.
//
// The map is the simplemap's samples reduced by grid sampling at 10 cm; every scan is matched
// at its own pose moved by up to ±0.3 m and ±10° (seed 1), with CICP's first-iteration
// thresholds (0.75 m, 0.15°) and every point of the scan. Reported: time per scan matched.
#include <benchmark/benchmark.h>
#include <mrpt/maps/CSimpleMap.h>
#include <mrpt/maps/CSimplePointsMap.h>
#include <mrpt/poses/CPose2D.h>
#include <mrpt/poses/CPose3D.h>

#include <random>
#include <vector>

#include "samplemap/geometry/projection.h"
#include "samplemap/learning/learn.h"
#include "samplemap/mrpt/CSampleBasedMap.h"
#include "samplemap/mrpt/log_reader.h"

namespace {

const char* const kSimplemap = "/usr/share/mrpt/datasets/malaga-cs-fac-building.simplemap.gz";

struct Query {
    mrpt::maps::CSimplePointsMap points;  ///< the scan, in the robot's frame
    mrpt::poses::CPose2D pose;
};

struct Problem {
    samplemap::mrpt_adapter::CSampleBasedMap samples;
    mrpt::maps::CSimplePointsMap points;  ///< the same points in MRPT's points map
    /// Another copy for the 3-D matching: MRPT 2.5's CPointsMap keeps one up-to-date flag for
    /// its 2-D and 3-D k-d trees, so once the 2-D one is built the 3-D one is never built.
    mrpt::maps::CSimplePointsMap points_3d;
    std::vector<Query> queries;
    mrpt::maps::TMatchingParams params;
};

Problem& problem() {
    static Problem p = [] {
        Problem q;
        const samplemap::ScanLog log = samplemap::mrpt_adapter::read_log(kSimplemap);
        samplemap::LearningOptions options;
        options.reducer = samplemap::ReduceMethod::GridSampling;
        options.resolution = 0.1;
        q.samples.setLearnedMap(samplemap::learn(log, options), options, "malaga");
        for (const Eigen::Vector2d& x : q.samples.points())
            q.points.insertPointFast(static_cast<float>(x.x()), static_cast<float>(x.y()), 0);
        q.points.mark_as_modified();
        q.points_3d = q.points;
        std::mt19937 rng(1);
        std::uniform_real_distribution<double> shift(-0.3, 0.3), turn(-0.1745, 0.1745);
        for (const samplemap::Scan& scan : log.scans) {
            Query query;
            for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
                if (!samplemap::is_sample_range(scan.ranges[i], {})) continue;
                const Eigen::Vector2d e =
                    samplemap::beam_end(scan.sensor_pose, scan.angles[i], scan.ranges[i]);
                query.points.insertPointFast(static_cast<float>(e.x()), static_cast<float>(e.y()),
                                             0);
            }
            query.points.mark_as_modified();
            query.pose = {scan.robot_pose.x + shift(rng), scan.robot_pose.y + shift(rng),
                          scan.robot_pose.theta + turn(rng)};
            q.queries.push_back(std::move(query));
        }
        q.params.maxDistForCorrespondence = 0.75;
        q.params.maxAngularDistForCorrespondence = 0.15 * M_PI / 180;
        q.params.onlyKeepTheClosest = true;
        // The k-d tree is built on first use: build it before timing, as the grid is.
        mrpt::tfest::TMatchingPairList pairs;
        mrpt::maps::TMatchingExtraResults extra;
        q.samples.determineMatching2D(&q.queries[0].points, q.queries[0].pose, pairs, q.params,
                                      extra);
        q.points.determineMatching2D(&q.queries[0].points, q.queries[0].pose, pairs, q.params,
                                     extra);
        q.points_3d.determineMatching3D(
            &q.queries[0].points, mrpt::poses::CPose3D(q.queries[0].pose), pairs, q.params, extra);
        return q;
    }();
    return p;
}

template <class Map>
void match_all(benchmark::State& state, const Map& map, bool in_space = false) {
    Problem& p = problem();
    mrpt::tfest::TMatchingPairList pairs;
    mrpt::maps::TMatchingExtraResults extra;
    std::size_t matched = 0;
    for (auto _ : state) {
        for (Query& q : p.queries) {
            p.params.angularDistPivotPoint = {q.pose.x(), q.pose.y(), 0};
            if (in_space)
                map.determineMatching3D(&q.points, mrpt::poses::CPose3D(q.pose), pairs, p.params,
                                        extra);
            else
                map.determineMatching2D(&q.points, q.pose, pairs, p.params, extra);
            matched += pairs.size();
        }
    }
    benchmark::DoNotOptimize(matched);
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(p.queries.size()));
    state.counters["map_points"] = static_cast<double>(p.samples.size());
}

void BM_SampleBasedMap(benchmark::State& state) {
    match_all(state, problem().samples);
}

void BM_CSimplePointsMap(benchmark::State& state) {
    match_all(state, problem().points);
}

void BM_SampleBasedMap3D(benchmark::State& state) {
    match_all(state, problem().samples, true);
}

void BM_CSimplePointsMap3D(benchmark::State& state) {
    match_all(state, problem().points_3d, true);
}

template <class Map>
void closest_distances(benchmark::State& state, const Map& map) {
    Problem& p = problem();
    double sum = 0;
    for (auto _ : state) {
        for (const Query& q : p.queries) {
            const double c = std::cos(q.pose.phi()), s = std::sin(q.pose.phi());
            const auto& xs = q.points.getPointsBufferRef_x();
            const auto& ys = q.points.getPointsBufferRef_y();
            for (std::size_t i = 0; i < q.points.size(); ++i)
                sum += map.squareDistanceToClosestCorrespondence(
                    static_cast<float>(q.pose.x() + c * xs[i] - s * ys[i]),
                    static_cast<float>(q.pose.y() + s * xs[i] + c * ys[i]));
        }
    }
    benchmark::DoNotOptimize(sum);
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(p.queries.size()));
}

void BM_SampleBasedMapClosestDistance(benchmark::State& state) {
    closest_distances(state, problem().samples);
}

void BM_CSimplePointsMapClosestDistance(benchmark::State& state) {
    closest_distances(state, problem().points);
}

/// Every scan point against every map point for its two nearest, as the tests' reference
/// reads them off (the virtual point between them costs the same in every variant).
void BM_BruteForce(benchmark::State& state) {
    Problem& p = problem();
    const std::vector<Eigen::Vector2d>& map = p.samples.points();
    std::size_t matched = 0;
    for (auto _ : state) {
        for (const Query& q : p.queries) {
            const double c = std::cos(q.pose.phi()), s = std::sin(q.pose.phi());
            const auto& xs = q.points.getPointsBufferRef_x();
            const auto& ys = q.points.getPointsBufferRef_y();
            for (std::size_t i = 0; i < q.points.size(); ++i) {
                const Eigen::Vector2d x(q.pose.x() + c * xs[i] - s * ys[i],
                                        q.pose.y() + s * xs[i] + c * ys[i]);
                double best = std::numeric_limits<double>::infinity(), second = best;
                for (const Eigen::Vector2d& m : map) {
                    const double d2 = (m - x).squaredNorm();
                    if (d2 < best)
                        second = best, best = d2;
                    else if (d2 < second)
                        second = d2;
                }
                const double reach = p.params.maxAngularDistForCorrespondence *
                                         std::hypot(x.x() - q.pose.x(), x.y() - q.pose.y()) +
                                     p.params.maxDistForCorrespondence;
                matched += best < reach * reach;
                benchmark::DoNotOptimize(second);
            }
        }
    }
    benchmark::DoNotOptimize(matched);
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(p.queries.size()));
}

BENCHMARK(BM_SampleBasedMap)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CSimplePointsMap)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BruteForce)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SampleBasedMap3D)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CSimplePointsMap3D)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SampleBasedMapClosestDistance)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CSimplePointsMapClosestDistance)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
