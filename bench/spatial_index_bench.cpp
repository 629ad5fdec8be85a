// samplemap's PointGrid (a uniform bucket grid, geometry/cell_bucketing.h) next to the two k-d
// trees a C++ user would reach for: nanoflann (what MRPT uses) and FLANN (what PCL uses), on the
// queries the library makes, over intel's 155,648 samples:
//   - building the index over the ~7k points of a 5 cm grid-sampling model and over all samples;
//   - the exact nearest model point of every sample (the squared error, Eq. 2.8, k-means'
//     assignment step, the likelihood's anchor);
//   - the exact nearest sample and the nearest other sample of every sample (dataset statistics);
//   - the number of samples within 5 cm and 20 cm of every sample (the annealer's and the local
//     proposal's neighbourhoods).
// Before timing, every query is answered by all three and compared: equal squared distances for
// nearest neighbours (indices may differ only between exactly equidistant points), equal counts
// for radii. A mismatch aborts: a benchmark of wrong answers is worthless. The peers run exact:
// nanoflann with eps = 0, FLANN's single k-d tree (KDTreeSingleIndexParams) with unlimited checks.
// FLANN's randomized forest (KDTreeIndexParams(4)) has no exact search: with unlimited checks it
// searches its first tree only, and with any budget it prunes by a distance that overestimates
// (FLANN 1.9.2, kdtree_index.h: the cut distance is added whatever the parent cuts). Measured
// here it misses true neighbours, so it is checked and its misses reported, but not timed.
// The peers are benchmark-only dependencies; the library links neither.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <flann/flann.hpp>
#include <memory>
#include <nanoflann.hpp>
#include <string>
#include <vector>

#include "bench_data.h"
#include "geometry/bounding_box.h"
#include "geometry/point_grid.h"

namespace {

using Points = std::vector<Eigen::Vector2d>;

const Points& samples() {
    return samplemap::bench::intel_samples().points;
}
const Points& model() {
    return samplemap::bench::intel_grid_model(6970);
}

/// The library's own choices of cell size: about one point per cell for nearest-neighbour
/// queries (as the squared error does), the radius itself for radius queries.
double nearest_cell(const Points& points) {
    return samplemap::cell_size_for(points, 1.0);
}

// ---- nanoflann -------------------------------------------------------------------------------

struct Cloud {
    const Points& points;
    std::size_t kdtree_get_point_count() const { return points.size(); }
    double kdtree_get_pt(std::size_t i, std::size_t dim) const { return points[i][dim]; }
    template <class Box>
    bool kdtree_get_bbox(Box&) const {
        return false;
    }
};
using NanoTree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, Cloud>,
                                                     Cloud, 2, std::uint32_t>;

std::unique_ptr<NanoTree> nano_tree(const Cloud& cloud) {
    auto tree = std::make_unique<NanoTree>(2, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(10));
    tree->buildIndex();
    return tree;
}

// ---- FLANN -----------------------------------------------------------------------------------

using FlannIndex = flann::Index<flann::L2<double>>;

/// FLANN reads a row-major matrix; Eigen::Vector2d is two packed doubles, so the vector is one.
flann::Matrix<double> flann_matrix(const Points& points) {
    return flann::Matrix<double>(const_cast<double*>(points.front().data()), points.size(), 2);
}

std::unique_ptr<FlannIndex> flann_index(const Points& points, bool forest) {
    std::unique_ptr<FlannIndex> index;
    if (forest)
        index = std::make_unique<FlannIndex>(flann_matrix(points), flann::KDTreeIndexParams(4));
    else
        index =
            std::make_unique<FlannIndex>(flann_matrix(points), flann::KDTreeSingleIndexParams(10));
    index->buildIndex();
    return index;
}

/// Exact search for the single tree; as good as the forest gets (see the top): eps = 0 and a
/// budget of as many checks as there are points. Sorted, so that the k-th result is the k-th
/// nearest.
flann::SearchParams search_params(const FlannIndex& index) {
    const bool forest = index.getType() == flann::FLANN_INDEX_KDTREE;
    flann::SearchParams params(
        forest ? static_cast<int>(index.size()) : flann::FLANN_CHECKS_UNLIMITED, 0.0f, true);
    params.cores = 1;
    return params;
}

// ---- The queries, one function per index and task --------------------------------------------

/// k nearest (k = 1 or 2) of every query: the squared distances, query-major.
std::vector<double> grid_knn(const samplemap::PointGrid& grid, const Points& queries, int k) {
    std::vector<double> d2(queries.size() * k);
    for (std::size_t q = 0; q < queries.size(); ++q) {
        if (k == 1) {
            d2[q] = grid.nearest(queries[q]).squared_distance;
        } else {
            const auto two = grid.nearest_two(queries[q]);
            d2[2 * q] = two.first.squared_distance;
            d2[2 * q + 1] = two.second.squared_distance;
        }
    }
    return d2;
}

std::vector<double> nano_knn(const NanoTree& tree, const Points& queries, int k) {
    std::vector<double> d2(queries.size() * k);
    std::uint32_t index[2];
    for (std::size_t q = 0; q < queries.size(); ++q)
        tree.knnSearch(queries[q].data(), k, index, &d2[k * q]);
    return d2;
}

std::vector<double> flann_knn(const FlannIndex& index, const Points& queries, int k) {
    std::vector<std::size_t> ids(queries.size() * k);
    std::vector<double> d2(queries.size() * k);
    flann::Matrix<std::size_t> id_matrix(ids.data(), queries.size(), k);
    flann::Matrix<double> d2_matrix(d2.data(), queries.size(), k);
    index.knnSearch(flann_matrix(queries), id_matrix, d2_matrix, k, search_params(index));
    return d2;
}

/// Points within r of every query, counted.
std::size_t grid_within(const samplemap::PointGrid& grid, const Points& queries, double r) {
    std::size_t count = 0;
    for (const Eigen::Vector2d& q : queries)
        grid.for_each_within(q, r, [&](std::size_t, double) { ++count; });
    return count;
}

/// Counts without storing the matches: what the grid's callback does, so that the peers are not
/// charged for filling vectors the grid never fills.
struct Counter {
    double radius2;
    std::size_t count = 0;
    std::size_t size() const { return count; }
    bool full() const { return true; }
    bool addPoint(double d2, std::uint32_t) {
        if (d2 < radius2) ++count;
        return true;
    }
    double worstDist() const { return radius2; }
};

std::size_t nano_within(const NanoTree& tree, const Points& queries, double r) {
    std::size_t count = 0;
    // nanoflann keeps d² < worstDist(); the grid keeps d² <= r². The next double above r² makes
    // the two agree.
    const double r2 = std::nextafter(r * r, 2 * r * r);
    for (const Eigen::Vector2d& q : queries) {
        Counter counter{r2};
        tree.findNeighbors(counter, q.data(), nanoflann::SearchParams(32, 0.0f, false));
        count += counter.count;
    }
    return count;
}

std::size_t flann_within(const FlannIndex& index, const Points& queries, double r) {
    std::vector<std::vector<std::size_t>> ids;
    std::vector<std::vector<double>> d2;
    // FLANN takes the squared radius as a float and keeps d² below it: ask for the next float
    // above r², then keep d² <= r² as the grid does.
    const double r2 = r * r;
    const float radius = std::nextafter(static_cast<float>(r2), 2.0f * static_cast<float>(r2));
    flann::SearchParams params = search_params(index);
    params.sorted = false;  // only counted
    index.radiusSearch(flann_matrix(queries), ids, d2, radius, params);
    std::size_t count = 0;
    for (const auto& row : d2)
        for (const double d : row)
            count += d <= r2;
    return count;
}

// ---- Agreement, checked once before any timing ------------------------------------------------

[[noreturn]] void disagree(const char* what) {
    std::fprintf(stderr, "spatial_index_bench: %s: the indices disagree; no timing is valid\n",
                 what);
    std::abort();
}

/// How many of the peer's answers differ from ours.
std::size_t misses(const std::vector<double>& ours, const std::vector<double>& peer) {
    std::size_t wrong = 0;
    for (std::size_t i = 0; i < ours.size(); ++i)
        wrong += ours[i] != peer[i];
    return wrong;
}

void check_same(const std::vector<double>& ours, const std::vector<double>& peer,
                const char* what) {
    if (const std::size_t wrong = misses(ours, peer)) {
        std::fprintf(stderr, "%zu of %zu answers differ\n", wrong, ours.size());
        disagree(what);
    }
}

/// Aborts unless the grid, nanoflann and FLANN's single tree agree on every query of the
/// benchmarks; reports how often FLANN's forest misses.
void check_agreement() {
    const Points& all = samples();
    const Points& m = model();
    const Cloud model_cloud{m}, all_cloud{all};
    const samplemap::PointGrid model_grid(m, nearest_cell(m)), all_grid(all, nearest_cell(all));
    const auto nano_model = nano_tree(model_cloud), nano_all = nano_tree(all_cloud);
    const auto flann_model = flann_index(m, false), flann_all = flann_index(all, false);
    const auto forest_model = flann_index(m, true), forest_all = flann_index(all, true);

    const std::vector<double> model_nn = grid_knn(model_grid, all, 1);
    check_same(model_nn, nano_knn(*nano_model, all, 1), "nanoflann, nearest model point");
    check_same(model_nn, flann_knn(*flann_model, all, 1), "FLANN, nearest model point");
    std::fprintf(stderr, "FLANN forest: %zu of %zu nearest model points wrong\n",
                 misses(model_nn, flann_knn(*forest_model, all, 1)), all.size());
    for (const int k : {1, 2}) {
        const std::vector<double> all_nn = grid_knn(all_grid, all, k);
        check_same(all_nn, nano_knn(*nano_all, all, k), "nanoflann, nearest samples");
        check_same(all_nn, flann_knn(*flann_all, all, k), "FLANN, nearest samples");
        std::fprintf(stderr, "FLANN forest: %zu of %zu %d-nearest samples wrong\n",
                     misses(all_nn, flann_knn(*forest_all, all, k)), all_nn.size(), k);
    }
    for (const double r : {0.05, 0.20}) {
        const samplemap::PointGrid grid(all, r);
        const std::size_t ours = grid_within(grid, all, r);
        if (ours != nano_within(*nano_all, all, r)) disagree("nanoflann, radius count");
        if (ours != flann_within(*flann_all, all, r)) disagree("FLANN, radius count");
        std::fprintf(stderr, "FLANN forest: %zu of %zu neighbours within %.0f cm found\n",
                     flann_within(*forest_all, all, r), ours, r * 100);
    }
    std::fprintf(stderr, "spatial_index_bench: grid, nanoflann and FLANN agree on every query\n");
}

// ---- Benchmarks -------------------------------------------------------------------------------

enum class Peer { Grid, Nanoflann, Flann };

const Points& of(int which) {
    return which == 0 ? model() : samples();
}

void BM_build(benchmark::State& state, Peer peer) {
    const Points& points = of(static_cast<int>(state.range(0)));
    const Cloud cloud{points};
    for (auto _ : state) {
        switch (peer) {
            case Peer::Grid: {
                const samplemap::PointGrid grid(points, nearest_cell(points));
                benchmark::DoNotOptimize(grid.cell_count());
                break;
            }
            case Peer::Nanoflann:
                benchmark::DoNotOptimize(nano_tree(cloud));
                break;
            case Peer::Flann:
                benchmark::DoNotOptimize(flann_index(points, false));
                break;
        }
    }
    state.counters["n"] = static_cast<double>(points.size());
}

/// The k = range(1) nearest points of every sample, among the model (range(0) = 0) or all
/// samples (range(0) = 1).
void BM_knn(benchmark::State& state, Peer peer) {
    const Points& points = of(static_cast<int>(state.range(0)));
    const int k = static_cast<int>(state.range(1));
    const Cloud cloud{points};
    const samplemap::PointGrid grid(points, nearest_cell(points));
    const auto nano = nano_tree(cloud);
    const auto flann = flann_index(points, false);
    for (auto _ : state) {
        switch (peer) {
            case Peer::Grid:
                benchmark::DoNotOptimize(grid_knn(grid, samples(), k));
                break;
            case Peer::Nanoflann:
                benchmark::DoNotOptimize(nano_knn(*nano, samples(), k));
                break;
            case Peer::Flann:
                benchmark::DoNotOptimize(flann_knn(*flann, samples(), k));
                break;
        }
    }
    state.counters["queries"] = static_cast<double>(samples().size());
}

/// Samples within range(0) cm of every sample, counted.
void BM_within(benchmark::State& state, Peer peer) {
    const double r = static_cast<double>(state.range(0)) / 100.0;
    const Points& all = samples();
    const Cloud cloud{all};
    const samplemap::PointGrid grid(all, r);
    const auto nano = nano_tree(cloud);
    const auto flann = flann_index(all, false);
    std::size_t count = 0;
    for (auto _ : state) {
        switch (peer) {
            case Peer::Grid:
                count = grid_within(grid, all, r);
                break;
            case Peer::Nanoflann:
                count = nano_within(*nano, all, r);
                break;
            case Peer::Flann:
                count = flann_within(*flann, all, r);
                break;
        }
        benchmark::DoNotOptimize(count);
    }
    state.counters["neighbours_per_query"] =
        static_cast<double>(count) / static_cast<double>(all.size());
}

void register_all() {
    const struct {
        const char* name;
        Peer peer;
    } peers[] = {{"grid", Peer::Grid}, {"nanoflann", Peer::Nanoflann}, {"flann", Peer::Flann}};
    for (const auto& p : peers) {
        const std::string name = p.name;
        const Peer peer = p.peer;
        // Arg 0: over the model; 1: over all samples.
        benchmark::RegisterBenchmark(("build/" + name).c_str(),
                                     [peer](benchmark::State& s) { BM_build(s, peer); })
            ->ArgName("all_samples")
            ->Arg(0)
            ->Arg(1)
            ->Unit(benchmark::kMillisecond);
        benchmark::RegisterBenchmark(("nearest/" + name).c_str(),
                                     [peer](benchmark::State& s) { BM_knn(s, peer); })
            ->ArgNames({"all_samples", "k"})
            ->Args({0, 1})
            ->Args({1, 1})
            ->Args({1, 2})
            ->Unit(benchmark::kMillisecond);
        benchmark::RegisterBenchmark(("within/" + name).c_str(),
                                     [peer](benchmark::State& s) { BM_within(s, peer); })
            ->ArgName("cm")
            ->Arg(5)
            ->Arg(20)
            ->Unit(benchmark::kMillisecond);
    }
}

}  // namespace

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    check_agreement();
    register_all();
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
