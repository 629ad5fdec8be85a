#include "reducers/farthest_point_sampling.h"

#include "geometry/bounding_box.h"
#include "geometry/cell_bucketing.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

namespace samplemap {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kSelected = -1.0;  // squared distance marking a selected sample

// A candidate for "farthest": larger squared distance wins, then the lower sample index.
struct Candidate {
    double d2 = -kInf;
    SampleIndex index = std::numeric_limits<SampleIndex>::max();

    bool beats(const Candidate& o) const { return d2 > o.d2 || (d2 == o.d2 && index < o.index); }
};

// Neumaier's compensated sum: E starts as a sum of squared distances to one sample (large)
// and then falls by millions of small steps, which plain summation would blur.
class CompensatedSum {
  public:
    void add(double x) {
        const double t = sum_ + x;
        compensation_ += std::abs(sum_) >= std::abs(x) ? (sum_ - t) + x : (x - t) + sum_;
        sum_ = t;
    }
    double value() const { return sum_ + compensation_; }

  private:
    double sum_ = 0.0, compensation_ = 0.0;
};

// Max-tournament over the buckets: root() is the overall farthest sample.
class Tournament {
  public:
    explicit Tournament(std::size_t leaves) {
        while (width_ < leaves)
            width_ *= 2;
        nodes_.assign(2 * width_, Candidate{});
    }
    void set(std::size_t leaf, const Candidate& c) {
        std::size_t i = leaf + width_;
        nodes_[i] = c;
        for (i /= 2; i >= 1; i /= 2) {
            const Candidate& a = nodes_[2 * i];
            const Candidate& b = nodes_[2 * i + 1];
            nodes_[i] = a.beats(b) ? a : b;
        }
    }
    const Candidate& root() const { return nodes_[1]; }

  private:
    std::size_t width_ = 1;
    std::vector<Candidate> nodes_;
};

// The samples bucketed on a grid, stored contiguously bucket by bucket for cache locality.
struct Buckets {
    CellGrid grid;
    std::vector<std::uint32_t> start;     // bucket b holds slots start[b] .. start[b+1]
    std::vector<Eigen::Vector2d> xy;      // per slot
    std::vector<SampleIndex> index;       // per slot: the sample's index
    std::vector<double> d2;               // per slot: squared distance to the model
    std::vector<Eigen::Vector2d> lo, hi;  // per bucket: bounding box of its samples
};

Buckets make_buckets(const std::vector<Eigen::Vector2d>& points, double cell_size, std::size_t k) {
    Buckets b;
    const BoundingBox box = bounding_box(points);
    const Eigen::Vector2d extent = box.extent();
    const double n = static_cast<double>(points.size());
    // Measured on the Radish logs: the best bucket holds about four samples if they spread
    // evenly, times 0.6·√(n/k) within [1, 4], as the final model spacing shrinks with √k.
    // Never more than ~4n buckets, whatever the caller asked for.
    const double spread = std::clamp(0.6 * std::sqrt(n / static_cast<double>(k)), 1.0, 4.0);
    double cell = cell_size > 0 ? cell_size : spread * cell_size_for(points, 4.0);
    const auto grid_size = [&](double extent_axis) {
        return static_cast<int>(std::min(std::floor(extent_axis / cell), 4.0 * n + 16.0)) + 1;
    };
    while (static_cast<double>(grid_size(extent.x())) * grid_size(extent.y()) > 4.0 * n + 16.0)
        cell *= 2.0;
    b.grid = CellGrid(box.lo, cell, grid_size(extent.x()), grid_size(extent.y()));

    BucketTable table = BucketTable::of_points(b.grid, points);
    b.start = std::move(table.start);
    b.index = std::move(table.items);
    b.xy.resize(points.size());
    for (std::size_t slot = 0; slot < points.size(); ++slot)
        b.xy[slot] = points[b.index[slot]];
    b.d2.assign(points.size(), kInf);
    const std::size_t buckets = b.grid.cell_count();
    b.lo.assign(buckets, Eigen::Vector2d::Constant(kInf));
    b.hi.assign(buckets, Eigen::Vector2d::Constant(-kInf));
    for (std::size_t c = 0; c < buckets; ++c)
        for (std::uint32_t s = b.start[c]; s < b.start[c + 1]; ++s) {
            b.lo[c] = b.lo[c].cwiseMin(b.xy[s]);
            b.hi[c] = b.hi[c].cwiseMax(b.xy[s]);
        }
    return b;
}

// The bucket's first slot: before any update every sample is at infinite distance, and slots
// are in index order.
Candidate initial_best(const Buckets& b, std::size_t bucket) {
    if (b.start[bucket] == b.start[bucket + 1]) return {};
    return {b.d2[b.start[bucket]], b.index[b.start[bucket]]};
}

}  // namespace

FarthestPointResult farthest_point_sampling(const std::vector<Eigen::Vector2d>& points,
                                            const FarthestPointOptions& options) {
    const std::size_t n = points.size();
    if (options.size > n)
        throw std::invalid_argument("farthest-point sampling: size exceeds the number of samples");
    if (options.first >= static_cast<std::int64_t>(n))
        throw std::invalid_argument("farthest-point sampling: first sample out of range");
    FarthestPointResult result;
    if (options.size == 0) return result;

    Buckets b = make_buckets(points, options.cell_size, options.size);
    const std::size_t buckets = b.start.size() - 1;
    std::vector<Candidate> bucket_best(buckets);
    std::vector<std::uint32_t> slot_of(n);  // sample index -> slot
    for (std::uint32_t s = 0; s < n; ++s)
        slot_of[b.index[s]] = s;
    Tournament tournament(buckets);
    for (std::size_t k = 0; k < buckets; ++k) {
        bucket_best[k] = initial_best(b, k);
        tournament.set(k, bucket_best[k]);
    }

    SampleIndex next = options.first >= 0
                           ? static_cast<SampleIndex>(options.first)
                           : static_cast<SampleIndex>(std::mt19937_64(options.seed)() % n);
    double radius2 = kInf;
    result.order.reserve(options.size);
    result.squared_radius.reserve(options.size);
    if (options.record_squared_error) result.squared_error.reserve(options.size);
    CompensatedSum error;  // E (Eq. 2.8) of the model so far, when recorded
    while (true) {
        result.order.push_back(next);
        result.squared_radius.push_back(radius2);
        const bool complete = result.order.size() == options.size;
        if (complete && !options.record_squared_error) break;

        const Eigen::Vector2d p = points[next];
        b.d2[slot_of[next]] = kSelected;
        // E changes by every distance that shrinks; the first step starts it from scratch.
        const bool accumulate = options.record_squared_error && result.order.size() > 1;
        if (accumulate) error.add(-radius2);
        // Only samples closer to p than to the model change, and none is farther than radius2
        // from the model, so only buckets within that radius of p are visited.
        const double r = std::sqrt(radius2);
        const CellBox near = std::isfinite(r) ? b.grid.cells_within(p, r)
                                              : CellBox{0, b.grid.nx() - 1, 0, b.grid.ny() - 1};
        for (int y = near.y0; y <= near.y1; ++y) {
            for (int x = near.x0; x <= near.x1; ++x) {
                const std::size_t bucket = b.grid.key(x, y);
                const std::uint32_t first = b.start[bucket], last = b.start[bucket + 1];
                if (first == last) continue;
                // |x − p|² over the bucket is at least the squared distance to the bucket's
                // bounding box; rounding is monotonic, so the bound holds in floating point too.
                const Eigen::Vector2d gap =
                    (b.lo[bucket] - p).cwiseMax(p - b.hi[bucket]).cwiseMax(0.0);
                const double gap2 = gap.squaredNorm();
                const bool holds_next = slot_of[next] >= first && slot_of[next] < last;
                if (!holds_next && gap2 >= bucket_best[bucket].d2) continue;
                // Update and re-find the bucket's farthest in one pass; slots are in index
                // order, so a strict '>' keeps the lowest index among equal distances.
                bool changed = holds_next;
                Candidate best;
                for (std::uint32_t s = first; s < last; ++s) {
                    const double d2 = (b.xy[s] - p).squaredNorm();
                    if (d2 < b.d2[s]) {
                        if (accumulate) error.add(d2 - b.d2[s]);
                        b.d2[s] = d2;
                        changed = true;
                    }
                    if (b.d2[s] > best.d2) best = {b.d2[s], b.index[s]};
                }
                if (changed) {
                    bucket_best[bucket] = best;
                    tournament.set(bucket, best);
                }
            }
        }
        if (options.record_squared_error) {
            if (!accumulate)
                for (double d2 : b.d2)
                    error.add(std::max(d2, 0.0));
            result.squared_error.push_back(error.value());
            if (options.stop && options.stop(result.squared_error)) break;
        }
        if (complete) break;
        const Candidate& farthest = tournament.root();
        next = farthest.index;
        radius2 = farthest.d2;
    }
    return result;
}

}  // namespace samplemap
