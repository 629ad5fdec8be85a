#include "samplemap/optimisers/fuzzy_kmeans.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <memory>
#include <stdexcept>

#include <lbfgs.h>

#include "evaluation/mixture_neighbourhood.h"
#include "geometry/bounding_box.h"
#include "geometry/cell_bucketing.h"
#include "geometry/point_grid.h"
#include "thread_count.h"

namespace samplemap {
namespace {

constexpr const char* kWho = "fuzzy k-means";

/// Samples per chunk of the E-step. The chunks are the unit of parallel work and fix the order
/// in which the sums are added, so the size must not depend on the thread count. Small enough
/// for dozens of chunks per thread on intel (balance), large enough that the components a chunk
/// touches, listed once per chunk, stay few against its samples' terms.
constexpr std::size_t kChunkSize = 2048;

/// The part of a mean or a sample that still iterates; a stopped part is named by its lowest
/// mean index.
constexpr std::uint32_t kRunning = std::numeric_limits<std::uint32_t>::max();
constexpr std::uint32_t kNoSlot = std::numeric_limits<std::uint32_t>::max();

/// Side of the tiles that order the samples (tile_order()), in units of the cutoff radius cσ:
/// a tile's samples share most of their candidate means.
constexpr double kTileSide = 0.5;

/// Relative widening of the distances that decide whether a sample of a stopped part may have
/// come to credit a running mean: rounding can only make it evaluate a sample it could skip.
constexpr double kLoosen = 1e-6;

/// Side of the tiles of means that take one SQUAREM step length each, in units of the cutoff
/// radius cσ: below the means' spacing, so that the tiles are mean_tiles()' finest, 1/1024 of
/// the means' larger extent, with one or a few means each (tiles of 2cσ and one step length
/// per mean stopped later on the logs of docs/results.md).
constexpr double kSquaremTileSide = 0.01;

/// One component's statistics over some samples (Eq. 4.21): (Σ_i P(ω_j|x_i), Σ_i P(ω_j|x_i)·x_i).
struct Moment {
    std::uint32_t component = 0;
    std::uint32_t linked =
        0;  ///< a component that shares samples with it, transitively, in the chunk
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
};

/// The E-step over one chunk of samples.
struct ChunkSums {
    double log_sum = 0.0;  ///< Σ_i ln Σ_j e^(−|x_i − μ_j|²/2σ²), without the normaliser
    std::vector<Moment> moments;  ///< the components its samples reach, in order of first reach
    /// Stopped parts that one of its samples credits together with a running mean or another
    /// stopped part: they are no longer independent of the rest.
    std::vector<std::uint32_t> woken;
    std::size_t evaluated = 0;  ///< samples whose terms it computed
};

/// The stopping rule per independent part. Two means share a sample if the sample credits both
/// (both lie within the cutoff of it); the parts are the classes of the transitive closure. As
/// the expected complete-data log-likelihood and the posteriors of one part depend on its own
/// samples and means only, EM on the union is EM on each part, and each part stops by Alg. 4.2's
/// rule on its own means. A stopped part's means stay, and its samples are skipped (their terms
/// kept for the log-likelihood) while no running mean can be within their cutoff radius.
struct PartState {
    PartState(std::size_t n, std::size_t k)
        : mean_part(k, kRunning),
          sample_part(n, kRunning),
          sample_mean(n, 0),
          evaluate(n, 1),
          term(n, 0.0),
          reach(n, 0.0),
          deadline(n, 0.0) {}

    std::vector<std::uint32_t> mean_part;  ///< per mean, kRunning or its stopped part
    std::vector<std::uint32_t>
        sample_part;  ///< per sample, kRunning or the stopped part it credits
    std::vector<std::uint32_t> sample_mean;  ///< per sample, a mean it credited when last evaluated
    std::vector<std::uint8_t> evaluate;      ///< per sample, whether this E-step computes its terms
    std::vector<double> term;                ///< per sample, its log-sum when last evaluated
    /// Per sample, √(d*² + (cσ)²) when last evaluated, widened: a mean beyond it got no credit,
    /// and none will while d* stays (a sample of a stopped part keeps its nearest mean).
    std::vector<double> reach;
    /// Per sample of a stopped part, the drift at which a running mean may have come within its
    /// reach (Hamerly-style bound, as in kmeans.cpp).
    std::vector<double> deadline;
    double drift = 0.0;  ///< Σ over the iterations of the largest move of a running mean
};

/// The root of s in a union-find forest of parent links, halving the path on the way.
std::uint32_t find_root(std::vector<std::uint32_t>& parent, std::uint32_t s) {
    while (parent[s] != s)
        s = parent[s] = parent[parent[s]];
    return s;
}

/// Joins the classes of a and b under the lower root, so that a class's root, its lowest
/// member, does not depend on the order of the unions.
void unite(std::vector<std::uint32_t>& parent, std::uint32_t a, std::uint32_t b) {
    a = find_root(parent, a);
    b = find_root(parent, b);
    parent[std::max(a, b)] = std::min(a, b);
}

/// One thread's working memory, sized for the whole model.
struct Scratch {
    explicit Scratch(std::size_t k) : slot(k, kNoSlot), parent(k) {}

    detail::BoxCandidates box;
    std::vector<std::uint32_t> slot;    ///< per component, its entry in the chunk's moments
    std::vector<std::uint32_t> parent;  ///< per entry, union-find over the chunk's moments
    /// Per box candidate, union-find over the candidates its samples credit together.
    std::vector<std::uint32_t> linked;
};

/// The samples of [begin, end), all in the box that scratch.box was gathered for: their
/// posteriors (Eq. 4.20) for those marked for evaluation, crediting the terms of at least
/// min_weight only, then the box's credits added to the chunk's moments. Returns the samples'
/// log-sums, the others' as last computed. Only the per-part rule (kParts) skips samples and
/// needs the links between means and the stopped parts' bookkeeping.
template <bool kParts>
double credit_box(const std::vector<Eigen::Vector2d>& data, std::size_t begin, std::size_t end,
                  const detail::MixtureNeighbourhood& mixture, double min_weight,
                  detail::BoxKernel kernel, PartState& parts, Scratch& scratch, ChunkSums& out) {
    detail::BoxCandidates& box = scratch.box;
    const double reach2 = mixture.reach() * mixture.reach();
    if constexpr (kParts) {
        scratch.linked.resize(box.count);
        for (std::size_t t = 0; t < box.count; ++t)
            scratch.linked[t] = static_cast<std::uint32_t>(t);
    }
    double log_sum = 0.0;
    for (std::size_t i = begin; i < end; ++i) {
        if (kParts && !parts.evaluate[i]) {
            log_sum += parts.term[i];
            continue;
        }
        ++out.evaluated;
        const auto sample = mixture.credit(data[i], min_weight, box, kernel);
        log_sum += sample.log_sum;
        if constexpr (!kParts) continue;
        parts.term[i] = sample.log_sum;
        parts.reach[i] = std::sqrt(sample.nearest + reach2) * (1 + kLoosen);
        std::uint32_t first = kNoSlot, stopped = kRunning;
        bool running = false, two_stopped = false;
        for (std::size_t t = 0; t < box.count; ++t) {
            if (!(box.weight[t] > 0.0)) continue;  // not credited
            const std::uint32_t j = box.index[t];
            if (first == kNoSlot) {
                first = static_cast<std::uint32_t>(t);
                parts.sample_mean[i] = j;
            } else {
                unite(scratch.linked, first, static_cast<std::uint32_t>(t));
            }
            const std::uint32_t part = parts.mean_part[j];
            if (part == kRunning)
                running = true;
            else if (stopped == kRunning)
                stopped = part;
            else if (part != stopped)
                two_stopped = true;
        }
        if (stopped != kRunning && (running || two_stopped)) {
            for (std::size_t t = 0; t < box.count; ++t)
                if (box.weight[t] > 0.0 && parts.mean_part[box.index[t]] != kRunning)
                    out.woken.push_back(parts.mean_part[box.index[t]]);
        }
        parts.sample_part[i] = running || two_stopped ? kRunning : stopped;
    }
    // Once per box, not per term: its credited candidates into the chunk's moments.
    for (std::size_t t = 0; t < box.count; ++t) {
        if (!(box.credit_w[t] > 0.0)) continue;
        const std::uint32_t j = box.index[t];
        if (scratch.slot[j] == kNoSlot) {
            const auto s = static_cast<std::uint32_t>(out.moments.size());
            scratch.slot[j] = s;
            scratch.parent[s] = s;
            out.moments.push_back({j, j, Eigen::Vector3d::Zero()});
        }
        out.moments[scratch.slot[j]].sum +=
            Eigen::Vector3d(box.credit_w[t], box.credit_x[t], box.credit_y[t]);
    }
    if constexpr (kParts)
        for (std::size_t t = 0; t < box.count; ++t)
            if (box.credit_w[t] > 0.0) {
                const std::uint32_t root =
                    box.index[find_root(scratch.linked, static_cast<std::uint32_t>(t))];
                unite(scratch.parent, scratch.slot[box.index[t]], scratch.slot[root]);
            }
    return log_sum;
}

/// The E-step over the samples of [begin, end), box by box: a box is a run of samples whose
/// bounding box stays within a tile's side (the samples come tile by tile, tile_order()), and
/// its candidate means are gathered once for all of them. Each component's sums follow the
/// samples' order, whichever thread runs the chunk.
template <bool kParts>
void expect_chunk(const std::vector<Eigen::Vector2d>& data, std::size_t begin, std::size_t end,
                  const detail::MixtureNeighbourhood& mixture, double min_weight,
                  detail::BoxKernel kernel, PartState& parts, Scratch& scratch, ChunkSums& out) {
    out.moments.clear();
    out.woken.clear();
    out.evaluated = 0;
    const double side = kTileSide * mixture.reach();
    double log_sum = 0.0;
    for (std::size_t a = begin; a < end;) {
        Eigen::Vector2d lo = data[a], hi = data[a];
        bool evaluate = !kParts || parts.evaluate[a];
        std::size_t b = a + 1;
        for (; b < end; ++b) {
            const Eigen::Vector2d l = lo.cwiseMin(data[b]), h = hi.cwiseMax(data[b]);
            if (!((h - l).maxCoeff() <= side)) break;
            lo = l;
            hi = h;
            evaluate = evaluate || parts.evaluate[b];
        }
        if (!evaluate) {  // a box of stopped samples only
            for (std::size_t i = a; i < b; ++i)
                log_sum += parts.term[i];
        } else if (mixture.gather(lo, hi, scratch.box)) {
            log_sum +=
                credit_box<kParts>(data, a, b, mixture, min_weight, kernel, parts, scratch, out);
        } else {  // far from the means: each sample its own box
            for (std::size_t i = a; i < b; ++i) {
                if (kParts && !parts.evaluate[i]) {
                    log_sum += parts.term[i];
                    continue;
                }
                mixture.gather(data[i], data[i], scratch.box);
                log_sum += credit_box<kParts>(data, i, i + 1, mixture, min_weight, kernel, parts,
                                              scratch, out);
            }
        }
        a = b;
    }
    if constexpr (kParts)
        for (Moment& m : out.moments)
            m.linked = out.moments[find_root(scratch.parent, scratch.slot[m.component])].component;
    for (const Moment& m : out.moments)
        scratch.slot[m.component] = kNoSlot;
    out.log_sum = log_sum;
}

/// The E-step: fills one ChunkSums per chunk and returns LL(D|Θ) of `means`, the fast
/// log-likelihood (Eq. 2.7 with the 2-D normaliser) from the same terms.
double expectation(const std::vector<Eigen::Vector2d>& data,
                   const detail::MixtureNeighbourhood& mixture, double sigma, double cutoff,
                   std::size_t k, int threads, bool per_part, PartState& parts,
                   std::vector<ChunkSums>& chunks) {
    // e^(−c²/2): the terms of the components within the cutoff, not those of the extra
    // candidates beyond it. At least 1e-300, above the e^−700 at which the fast exp clamps, so
    // that no term it could not resolve is credited even for a huge c.
    const double min_weight = std::max(std::exp(-0.5 * cutoff * cutoff), 1e-300);
    const std::size_t chunk_count = chunks.size();
    const detail::BoxKernel kernel = detail::chosen_box_kernel();
#pragma omp parallel num_threads(threads)
    {
        Scratch scratch(k);
#pragma omp for schedule(dynamic)
        for (std::size_t c = 0; c < chunk_count; ++c) {
            const std::size_t begin = c * kChunkSize,
                              end = std::min(data.size(), begin + kChunkSize);
            if (per_part)
                expect_chunk<true>(data, begin, end, mixture, min_weight, kernel, parts, scratch,
                                   chunks[c]);
            else
                expect_chunk<false>(data, begin, end, mixture, min_weight, kernel, parts, scratch,
                                    chunks[c]);
        }
    }
    double log_sum = 0.0;
    for (const ChunkSums& chunk : chunks)
        log_sum += chunk.log_sum;
    return log_sum + static_cast<double>(data.size()) * detail::log_normaliser(sigma, k);
}

/// Marks the samples of the next E-step: those of running parts, and those of stopped parts
/// that a running mean may have come within reach of (checked against a grid over the running
/// means once the drift since the last check could have closed the gap).
void mark_evaluations(const std::vector<Eigen::Vector2d>& data,
                      const std::vector<Eigen::Vector2d>& means, int threads, PartState& parts) {
    const std::size_t n = data.size();
    std::vector<Eigen::Vector2d> running;
    for (std::size_t j = 0; j < means.size(); ++j)
        if (parts.mean_part[j] == kRunning) running.push_back(means[j]);
    bool any_due = false;
    for (std::size_t i = 0; i < n && !any_due; ++i)
        any_due = parts.sample_part[i] != kRunning && !(parts.drift < parts.deadline[i]);
    const PointGrid grid(any_due ? running : std::vector<Eigen::Vector2d>{},
                         cell_size_for(running, 2.0));
    const double drift = parts.drift;
#pragma omp parallel for schedule(static) num_threads(threads)
    for (std::size_t i = 0; i < n; ++i) {
        parts.evaluate[i] = parts.sample_part[i] == kRunning;
        if (parts.evaluate[i] || drift < parts.deadline[i]) continue;
        const double d = grid.empty() ? std::numeric_limits<double>::infinity()
                                      : std::sqrt(grid.nearest(data[i]).squared_distance);
        if (d > parts.reach[i]) {
            parts.deadline[i] = drift + (d - parts.reach[i]) * (1 - kLoosen);
        } else {
            parts.evaluate[i] = 1;
            parts.deadline[i] = -std::numeric_limits<double>::infinity();
        }
    }
}

/// Wakes the stopped parts that the last E-step found linked to the rest: their means run
/// again, their samples are evaluated, and every bound of a stopped sample is checked afresh (it
/// did not count the woken means). Returns whether any part woke.
bool wake(const std::vector<ChunkSums>& chunks, PartState& parts) {
    std::vector<std::uint32_t> woken;
    for (const ChunkSums& chunk : chunks)
        woken.insert(woken.end(), chunk.woken.begin(), chunk.woken.end());
    if (woken.empty()) return false;
    std::sort(woken.begin(), woken.end());
    woken.erase(std::unique(woken.begin(), woken.end()), woken.end());
    const auto is_woken = [&](std::uint32_t part) {
        return part != kRunning && std::binary_search(woken.begin(), woken.end(), part);
    };
    for (std::uint32_t& part : parts.mean_part)
        if (is_woken(part)) part = kRunning;
    for (std::size_t i = 0; i < parts.sample_part.size(); ++i) {
        if (is_woken(parts.sample_part[i])) parts.sample_part[i] = kRunning;
        parts.deadline[i] = -std::numeric_limits<double>::infinity();
    }
    return true;
}

/// Alg. 4.2, line 17, per part: stops each running part none of whose means moved by epsilon
/// or more in the last M-step, with the parts as the last E-step's credits link them. Returns
/// whether any mean still runs.
bool stop_parts(const std::vector<ChunkSums>& chunks, const std::vector<double>& shift,
                double epsilon, int threads, PartState& parts) {
    const std::size_t k = shift.size();
    std::vector<std::uint32_t> parent(k);
    for (std::size_t j = 0; j < k; ++j)
        parent[j] = static_cast<std::uint32_t>(j);
    const auto root = [&](std::size_t j) {
        return find_root(parent, static_cast<std::uint32_t>(j));
    };
    for (const ChunkSums& chunk : chunks)
        for (const Moment& m : chunk.moments)
            if (parts.mean_part[m.component] == kRunning)  // not a stopped part's own
                unite(parent, m.component, m.linked);
    std::vector<double> part_shift(k, 0.0);
    for (std::size_t j = 0; j < k; ++j)
        if (parts.mean_part[j] == kRunning) {
            const std::uint32_t r = root(j);
            part_shift[r] = std::max(part_shift[r], shift[j]);
        }
    bool stopped_any = false, running = false;
    for (std::size_t j = 0; j < k; ++j) {
        if (parts.mean_part[j] != kRunning) continue;
        const std::uint32_t r = root(j);
        if (part_shift[r] < epsilon) {
            parts.mean_part[j] = r;
            stopped_any = true;
        } else {
            running = true;
        }
    }
    if (stopped_any) {
        const auto n = static_cast<std::ptrdiff_t>(parts.sample_part.size());
#pragma omp parallel for schedule(static) num_threads(threads)
        for (std::ptrdiff_t i = 0; i < n; ++i) {
            if (parts.sample_part[i] != kRunning) continue;
            const std::uint32_t part = parts.mean_part[parts.sample_mean[i]];
            if (part == kRunning) continue;
            parts.sample_part[i] = part;
            parts.deadline[i] = -std::numeric_limits<double>::infinity();
        }
    }
    return running;
}

/// Per component, (Σ_i P(ω_j|x_i), Σ_i P(ω_j|x_i)·x_i) over all samples, from the chunks' sums
/// added in chunk order.
std::vector<Eigen::Vector3d> component_totals(const std::vector<ChunkSums>& chunks, std::size_t k) {
    std::vector<Eigen::Vector3d> total(k, Eigen::Vector3d::Zero());
    for (const ChunkSums& chunk : chunks)
        for (const Moment& m : chunk.moments)
            total[m.component] += m.sum;
    return total;
}

/// The M-step, Eq. 4.21, for the running means, from the chunks' sums added in chunk order.
/// Sets each mean's shift, the distance of its update, and returns the largest. A mean whose
/// update is shorter than `withheld` keeps its place (Alg. 4.2, lines 17-18).
double maximisation(const std::vector<ChunkSums>& chunks, const PartState& parts, double withheld,
                    std::vector<Eigen::Vector2d>& means, std::vector<double>& shift) {
    const std::vector<Eigen::Vector3d> total = component_totals(chunks, means.size());
    double max_shift2 = 0.0;
    for (std::size_t j = 0; j < means.size(); ++j) {
        shift[j] = 0.0;
        const double weight = total[j].x();
        if (parts.mean_part[j] != kRunning || weight == 0.0) continue;  // stopped; no credit
        const Eigen::Vector2d updated = total[j].tail<2>() / weight;
        const double shift2 = (updated - means[j]).squaredNorm();
        shift[j] = std::sqrt(shift2);
        max_shift2 = std::max(max_shift2, shift2);
        if (!(shift[j] < withheld)) means[j] = updated;
    }
    return std::sqrt(max_shift2);
}

/// The samples in tiles of side kTileSide·cσ, in row-major tile order and by index within a
/// tile: neighbouring samples share their candidate means, which then stay in cache (a log's
/// order sweeps whole rooms scan by scan). At most 1025 tiles a side, whatever σ, so that the
/// tile table stays small. Only the order in which sums are added depends on it.
std::vector<Eigen::Vector2d> tile_order(const std::vector<Eigen::Vector2d>& data, double reach) {
    const BoundingBox box = bounding_box(data);
    const Eigen::Vector2d extent = box.extent();
    const double side = std::max({kTileSide * reach, extent.x() / 1024, extent.y() / 1024,
                                  std::numeric_limits<double>::min()});
    const CellGrid tiles(box.lo, side, static_cast<int>(CellGrid::cells_along(extent.x(), side)),
                         static_cast<int>(CellGrid::cells_along(extent.y(), side)));
    const BucketTable table = BucketTable::of_points(tiles, data);
    std::vector<Eigen::Vector2d> ordered(data.size());
    for (std::size_t a = 0; a < data.size(); ++a)
        ordered[a] = data[table.items[a]];
    return ordered;
}

/// How SQUAREM chooses its step length α: one for all means, or one per tile of means, each
/// tile's α fitted to its own means' steps, so that parts of the map that converge at different
/// rates extrapolate each at its own (Varadhan & Roland's α fits one rate only), within a cap
/// adapted as in Varadhan & Roland's reference code (step.max, mstep).
struct StepLengths {
    /// Side of the tiles, metres; infinite: one α for the whole map.
    double tile_side = std::numeric_limits<double>::infinity();
    /// The cap on |α| at the start; infinite: none.
    double initial_cap = std::numeric_limits<double>::infinity();
};

/// Per mean, the index of its tile of side `side` (all 0 for an infinite side), and the tiles'
/// count. At most 1024 tiles a side, as in tile_order().
std::size_t mean_tiles(const std::vector<Eigen::Vector2d>& means, double side,
                       std::vector<std::uint32_t>& tile) {
    tile.assign(means.size(), 0);
    if (!std::isfinite(side)) return 1;
    const BoundingBox box = bounding_box(means);
    const Eigen::Vector2d extent = box.extent();
    side =
        std::max({side, extent.x() / 1024, extent.y() / 1024, std::numeric_limits<double>::min()});
    const CellGrid tiles(box.lo, side, static_cast<int>(CellGrid::cells_along(extent.x(), side)),
                         static_cast<int>(CellGrid::cells_along(extent.y(), side)));
    for (std::size_t j = 0; j < means.size(); ++j)
        tile[j] = static_cast<std::uint32_t>(tiles.key_of(means[j]));
    return tiles.cell_count();
}

/// SQUAREM (Varadhan & Roland 2008, scheme S3) over EM's map F of the means, with a monotone
/// safeguard: from θ0, two plain steps θ1 = F(θ0), θ2 = F(θ1); with r = θ1 − θ0,
/// v = θ2 − θ1 − r and, per tile of `lengths`, α = −|r|/|v| over its means (at most −1, at
/// least −cap), the point θ0 − 2αr + α²v, kept if its log-likelihood is at least θ1's, else
/// θ2 (one E-step more); the next cycle starts there. The cap grows fourfold after a kept point
/// that some tile's α reached and shrinks fourfold (to 1 at least) after a rejected one. The
/// stop is judged on the plain steps only, each from a kept point: the first whose largest move
/// is below epsilon ends the run, its update taken. Every E-step is an iteration; a rejected
/// point's records the log-likelihood of θ1, where the run stays, so the recorded
/// log-likelihoods never fall.
template <class Expect, class Step>
void squarem(const FuzzyKMeansOptions& options, const StepLengths& lengths, PartState& parts,
             std::vector<ChunkSums>& chunks, std::vector<double>& shift, Expect& expect, Step& step,
             FuzzyKMeansResult& result) {
    std::vector<Eigen::Vector2d>& means = result.means;
    const std::size_t k = means.size();
    std::vector<Eigen::Vector2d> theta0, theta1, theta2;
    std::vector<std::uint32_t> tile;
    std::vector<double> rr, vv, alpha;
    double cap = lengths.initial_cap;
    while (result.iterations < options.iterations) {
        theta0 = means;
        double max_shift = maximisation(chunks, parts, 0.0, means, shift);
        expect();
        step(max_shift);
        if (max_shift < options.epsilon) {
            result.converged = true;
            return;
        }
        if (result.iterations >= options.iterations) return;
        theta1 = means;
        const double ll1 = result.log_likelihood.back();
        max_shift = maximisation(chunks, parts, 0.0, means, shift);
        if (max_shift < options.epsilon || result.iterations + 1 >= options.iterations) {
            expect();
            step(max_shift);
            result.converged = max_shift < options.epsilon;
            return;
        }
        theta2 = means;
        const std::size_t tiles = mean_tiles(theta0, lengths.tile_side, tile);
        rr.assign(tiles, 0.0);
        vv.assign(tiles, 0.0);
        for (std::size_t j = 0; j < k; ++j) {
            rr[tile[j]] += (theta1[j] - theta0[j]).squaredNorm();
            vv[tile[j]] += (theta2[j] - 2 * theta1[j] + theta0[j]).squaredNorm();
        }
        alpha.assign(tiles, -1.0);
        bool capped = false;
        for (std::size_t t = 0; t < tiles; ++t) {
            if (!(vv[t] > 0.0)) continue;
            alpha[t] = std::min(-std::sqrt(rr[t] / vv[t]), -1.0);
            if (alpha[t] <= -cap) {
                alpha[t] = -cap;
                capped = true;
            }
        }
        for (std::size_t j = 0; j < k; ++j) {
            const double a = alpha[tile[j]];
            const Eigen::Vector2d r = theta1[j] - theta0[j];
            const Eigen::Vector2d v = theta2[j] - 2 * theta1[j] + theta0[j];
            means[j] = theta0[j] - 2 * a * r + a * a * v;
        }
        expect();
        if (result.log_likelihood.back() >= ll1) {
            if (capped) cap *= 4;
            step(max_shift);
            continue;
        }
        cap = std::max(cap / 4, 1.0);
        result.log_likelihood.back() = ll1;
        step(max_shift);
        if (result.iterations >= options.iterations) {
            means = theta1;
            return;
        }
        means = theta2;
        expect();
        step(max_shift);
    }
}

/// Quasi-Newton EM (in the sense of Jamshidian & Jennrich 1997): L-BFGS (libLBFGS) on −LL(μ).
/// With S_j, N_j the sums of Eq. 4.21, ∂LL/∂μ_j = (S_j − N_j·μ_j)/σ², so EM's step of mean j,
/// S_j/N_j − μ_j, is that gradient times σ²/N_j: EM is gradient ascent preconditioned by
/// σ²/N_j, and it creeps where the components overlap. L-BFGS runs in the variables
/// y_j = μ_j·√N⁰_j/σ (N⁰ at the start), in which that step is about the gradient step, and
/// learns the coupling between overlapping means that EM ignores. Each evaluation is one E-step
/// (one iteration of the result), which also gives the EM step from the evaluated point. The
/// global rule judges that step at each point L-BFGS accepts: the first from which no mean's EM
/// step is epsilon or more ends the run, that step taken, as plain iteration ends. L-BFGS hands
/// over to plain EM, which then goes on to the rule's stop, once its gain per E-step since the
/// last accepted point is below the gain an EM step from there guarantees, Σ_j N_j·|Δ_j|²/2σ²
/// (the rise of the expected complete-data log-likelihood, a lower bound on LL's): L-BFGS
/// neglects the means of little weight, whose EM steps the rule still counts. It hands over as
/// well if its line search fails (on the truncated sum's rounding). Then `means` and the chunks
/// hold the last point it accepted. Returns whether the run ended.
template <class Expect, class Step>
class QuasiNewtonEm {
  public:
    QuasiNewtonEm(const FuzzyKMeansOptions& options, std::vector<ChunkSums>& chunks, Expect& expect,
                  Step& step, FuzzyKMeansResult& result)
        : options_(options),
          chunks_(chunks),
          expect_(expect),
          step_(step),
          result_(result),
          k_(result.means.size()),
          scale_(k_),
          update_(k_),
          evaluated_(2 * k_) {
        const std::vector<Eigen::Vector3d> total = component_totals(chunks_, k_);
        for (std::size_t j = 0; j < k_; ++j)  // a mean without credit: N⁰ taken as 1
            scale_[j] = options_.sigma / std::sqrt(total[j].x() > 0.0 ? total[j].x() : 1.0);
    }

    bool run() {
        const auto n = static_cast<int>(2 * k_);
        const std::unique_ptr<lbfgsfloatval_t, void (*)(lbfgsfloatval_t*)> y(lbfgs_malloc(n),
                                                                             lbfgs_free);
        if (!y) throw std::bad_alloc();
        accepted_log_likelihood_ = result_.log_likelihood.back();
        accepted_iterations_ = result_.iterations;
        for (std::size_t j = 0; j < k_; ++j)
            for (int d = 0; d < 2; ++d)
                y.get()[2 * j + d] = result_.means[j][d] / scale_[j];
        lbfgs_parameter_t parameters;
        lbfgs_parameter_init(&parameters);
        parameters.m = kCorrections;
        parameters.epsilon = 0.0;  // the rule ends the run, not the gradient's norm
        lbfgsfloatval_t value = 0.0;
        lbfgs(n, y.get(), &value, &QuasiNewtonEm::evaluate, &QuasiNewtonEm::progress, this,
              &parameters);
        if (ended_) {
            if (converged_) {  // the EM step that met the rule, taken
                result_.means = update_;
                expect_();
                step_(shift_);
                result_.converged = true;
            }
            return true;
        }
        // Back at the last accepted point, whose E-step may not be the last one run.
        if (std::memcmp(y.get(), evaluated_.data(), sizeof(double) * evaluated_.size()) != 0) {
            set_means(y.get());
            expect_();
            step_(em_shift());
        }
        return result_.iterations >= options_.iterations;
    }

    /// LL's rise per E-step from the last accepted point but one to the last.
    double gain_per_e_step() const { return gain_per_e_step_; }

  private:
    /// Pairs (s, y) of L-BFGS's inverse-Hessian estimate.
    static constexpr int kCorrections = 10;

    void set_means(const lbfgsfloatval_t* y) {
        for (std::size_t j = 0; j < k_; ++j)
            result_.means[j] = Eigen::Vector2d(y[2 * j], y[2 * j + 1]) * scale_[j];
    }

    /// From the chunks of the E-step at result_.means: the EM update into update_, the EM
    /// step's guaranteed gain into em_gain_, and the largest distance it moves a mean (a mean
    /// without credit keeps its place, as in maximisation()).
    double em_shift() {
        const std::vector<Eigen::Vector3d> total = component_totals(chunks_, k_);
        double max_shift2 = 0.0, gain = 0.0;
        for (std::size_t j = 0; j < k_; ++j) {
            update_[j] = result_.means[j];
            if (total[j].x() == 0.0) continue;
            update_[j] = total[j].tail<2>() / total[j].x();
            const double shift2 = (update_[j] - result_.means[j]).squaredNorm();
            max_shift2 = std::max(max_shift2, shift2);
            gain += total[j].x() * shift2;
        }
        em_gain_ = gain / (2 * options_.sigma * options_.sigma);
        return std::sqrt(max_shift2);
    }

    static lbfgsfloatval_t evaluate(void* instance, const lbfgsfloatval_t* y, lbfgsfloatval_t* g,
                                    const int n, const lbfgsfloatval_t) {
        auto& self = *static_cast<QuasiNewtonEm*>(instance);
        // The first evaluation is at the start, whose E-step the caller ran.
        if (self.started_) {
            self.set_means(y);
            self.expect_();
        }
        const std::vector<Eigen::Vector3d> total = component_totals(self.chunks_, self.k_);
        const double inverse_variance = 1.0 / (self.options_.sigma * self.options_.sigma);
        for (std::size_t j = 0; j < self.k_; ++j) {
            const Eigen::Vector2d gradient =
                (total[j].tail<2>() - total[j].x() * self.result_.means[j]) * inverse_variance;
            g[2 * j] = -gradient.x() * self.scale_[j];
            g[2 * j + 1] = -gradient.y() * self.scale_[j];
        }
        std::copy(y, y + n, self.evaluated_.begin());
        self.shift_ = self.em_shift();
        if (self.started_) self.step_(self.shift_);
        self.started_ = true;
        return -self.result_.log_likelihood.back();
    }

    static int progress(void* instance, const lbfgsfloatval_t* y, const lbfgsfloatval_t*,
                        const lbfgsfloatval_t, const lbfgsfloatval_t, const lbfgsfloatval_t,
                        const lbfgsfloatval_t, int n, int iteration, int) {
        auto& self = *static_cast<QuasiNewtonEm*>(instance);
        // The line search ends on the point it accepts; should it not, the rule waits.
        if (std::memcmp(y, self.evaluated_.data(), sizeof(double) * n) != 0) return 0;
        const double log_likelihood = self.result_.log_likelihood.back();
        const double gain_per_e_step = (log_likelihood - self.accepted_log_likelihood_) /
                                       (self.result_.iterations - self.accepted_iterations_);
        self.gain_per_e_step_ = gain_per_e_step;
        self.accepted_log_likelihood_ = log_likelihood;
        self.accepted_iterations_ = self.result_.iterations;
        self.converged_ = self.shift_ < self.options_.epsilon;
        self.ended_ = self.converged_ || self.result_.iterations >= self.options_.iterations;
        // The first iteration is a short steepest-descent step, before any curvature pair.
        const bool hand_over = iteration > 1 && self.gain_per_e_step_ < self.em_gain_;
        return self.ended_ || hand_over ? 1 : 0;
    }

    const FuzzyKMeansOptions& options_;
    std::vector<ChunkSums>& chunks_;
    Expect& expect_;
    Step& step_;
    FuzzyKMeansResult& result_;
    std::size_t k_;
    std::vector<double> scale_;            ///< σ/√N⁰_j: μ_j = scale_j·y_j
    std::vector<Eigen::Vector2d> update_;  ///< EM's update from the last evaluated point
    std::vector<double> evaluated_;        ///< the last evaluated point, y
    double shift_ = 0.0;                   ///< the largest move of update_
    double em_gain_ = 0.0;  ///< the rise of the expected log-likelihood that update_ gives
    double accepted_log_likelihood_ = 0.0;  ///< LL at the last accepted point
    int accepted_iterations_ = 0;           ///< iterations when it was accepted
    double gain_per_e_step_ = 0.0;
    bool started_ = false, ended_ = false, converged_ = false;
};

}  // namespace

FuzzyKMeansResult fuzzy_kmeans(const std::vector<Eigen::Vector2d>& data,
                               std::vector<Eigen::Vector2d> initial_means,
                               const FuzzyKMeansOptions& options) {
    detail::inverse_two_variance(options.sigma, kWho);
    detail::check_points(data, initial_means, kWho);
    const double cutoff = detail::resolve_cutoff(options.cutoff, initial_means.size(), kWho);
    if (!(std::isfinite(options.epsilon) && options.epsilon >= 0.0))
        throw std::invalid_argument("fuzzy k-means: epsilon must be finite and non-negative");
    if (options.iterations < 0)
        throw std::invalid_argument("fuzzy k-means: iterations must not be negative");
    if (options.threads < 0)
        throw std::invalid_argument("fuzzy k-means: threads must not be negative");
    const int threads = thread_count(options.threads);
    const std::size_t k = initial_means.size();

    FuzzyKMeansResult result;
    result.means = std::move(initial_means);
    result.cutoff = cutoff;
    const std::vector<Eigen::Vector2d> ordered = tile_order(data, cutoff * options.sigma);
    std::vector<ChunkSums> chunks((data.size() + kChunkSize - 1) / kChunkSize);
    PartState parts(data.size(), k);
    std::vector<double> shift(k, 0.0);
    const bool per_part = options.rule == FuzzyRule::PerPart;
    // Again while the E-step finds a stopped part linked to the rest (rare): the woken part's
    // samples must be credited before the next M-step.
    const auto expect = [&] {
        for (;;) {
            // Rebuilt each time: the means moved.
            const detail::MixtureNeighbourhood mixture(result.means, options.sigma, cutoff);
            const double log_likelihood = expectation(ordered, mixture, options.sigma, cutoff, k,
                                                      threads, per_part, parts, chunks);
            for (const ChunkSums& chunk : chunks)
                result.sample_evaluations += chunk.evaluated;
            if (!wake(chunks, parts)) {
                result.log_likelihood.push_back(log_likelihood);
                return;
            }
            mark_evaluations(ordered, result.means, threads, parts);
        }
    };
    expect();
    const auto step = [&](double max_shift) {
        ++result.iterations;
        if (options.progress)
            options.progress(result.iterations, result.log_likelihood.back(), max_shift);
    };
    if (options.rule == FuzzyRule::Global && options.acceleration == FuzzyAcceleration::Squarem) {
        squarem(options, StepLengths{}, parts, chunks, shift, expect, step, result);
        return result;
    }
    if (options.rule == FuzzyRule::Global &&
        options.acceleration == FuzzyAcceleration::LocalSquarem) {
        squarem(options, StepLengths{kSquaremTileSide * cutoff * options.sigma, 1.0}, parts, chunks,
                shift, expect, step, result);
        return result;
    }
    const double withheld = options.rule == FuzzyRule::Alg42 ? options.epsilon : 0.0;
    // One plain iteration; returns whether the rule ended the run.
    const auto em_iteration = [&] {
        const double max_shift = maximisation(chunks, parts, withheld, result.means, shift);
        parts.drift += max_shift;
        ++result.iterations;
        if (per_part) mark_evaluations(ordered, result.means, threads, parts);
        expect();
        if (options.progress)
            options.progress(result.iterations, result.log_likelihood.back(), max_shift);
        // Alg. 4.2, line 17: a mean "changes" if its update is epsilon or more, globally (line
        // 22) or for each part.
        const bool running = options.rule == FuzzyRule::PerPart
                                 ? stop_parts(chunks, shift, options.epsilon, threads, parts)
                                 : !(max_shift < options.epsilon);
        result.converged = !running;
        return !running;
    };
    if (options.rule == FuzzyRule::Global &&
        options.acceleration == FuzzyAcceleration::QuasiNewton) {
        // L-BFGS and plain EM in turn, each while it gains more per E-step than the other: EM
        // while its steps gain at least what L-BFGS last gained per E-step.
        while (result.iterations < options.iterations) {
            QuasiNewtonEm quasi_newton(options, chunks, expect, step, result);
            if (quasi_newton.run()) return result;
            double gain = std::numeric_limits<double>::infinity();
            while (gain >= quasi_newton.gain_per_e_step() &&
                   result.iterations < options.iterations) {
                const double before = result.log_likelihood.back();
                if (em_iteration()) return result;
                gain = result.log_likelihood.back() - before;
            }
        }
        return result;
    }
    while (result.iterations < options.iterations)
        if (em_iteration()) break;
    return result;
}

}  // namespace samplemap
