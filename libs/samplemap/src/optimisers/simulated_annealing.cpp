#include "samplemap/optimisers/simulated_annealing.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <tuple>

#include "evaluation/mixture_neighbourhood.h"
#include "geometry/bounding_box.h"
#include "geometry/cell_bucketing.h"
#include "geometry/cell_groups.h"
#include "geometry/point_grid.h"
#include "optimisers/snapping.h"
#include "random_draws.h"

namespace samplemap {
namespace {

constexpr const char* kWho = "simulated annealing";

// Geometry, in units of the cutoff radius cσ: it affects speed, and the order in which terms are
// summed (so results in the last bits), nothing else. Varied by ±50% on the problem of
// bench/annealing_bench.cpp, the work per move changed by less than 3%.
/// Cell size of the grid over the model.
constexpr double kModelCell = 0.5;
/// Radius of the first look around a sample whose sum is recomputed (as in the fast likelihood).
constexpr double kFirstLook = 1.1;
/// Cell size of the grid over the samples.
constexpr double kSampleCell = 0.5;
/// Q: a move looks for the samples it affects within Q of a and of b. A sample whose sum
/// reaches farther (its nearest model point lies farther than √(Q² − 1)·cσ) is kept on a list
/// that every move checks.
constexpr double kListedReach = 1.2;

/// Sums W_i multiplied before a logarithm is taken: each lies in [1, k] (it holds the anchor's
/// term 1 and at most k terms <= 1), so a product of 16 stays finite for any k < 1e19.
constexpr std::size_t kRatiosPerLog = 16;
/// Default search radius of the local proposal, in σ.
constexpr double kLocalRadius = 4.0;
/// Least number of trial moves by default.
constexpr std::size_t kMinTrialMoves = 100;
/// The wall clock is read every this many iterations.
constexpr std::uint64_t kClockInterval = 64;
constexpr SampleIndex kNone = std::numeric_limits<SampleIndex>::max();
constexpr double kRelativeSlack = 1e-12;

std::invalid_argument bad_input(const char* what) {
    return std::invalid_argument(std::string(kWho) + ": " + what);
}

double squared_distance(const Eigen::Vector2d& p, const Eigen::Vector2d& q) {
    const double dx = p.x() - q.x(), dy = p.y() - q.y();
    return dx * dx + dy * dy;
}

/// The model's points in a grid of cells over the samples' bounding box (model points are
/// samples, so they never leave it); each cell an unordered list that an insertion appends to
/// and a removal fills from its end. The dynamic counterpart of PointGrid, for the moves: the
/// cells and their walk are the shared ones (cell_bucketing.h), only the lists are its own.
class ModelGrid {
  public:
    ModelGrid(const std::vector<Eigen::Vector2d>& samples, double cell_size) : samples_(samples) {
        const BoundingBox box = bounding_box(samples);
        const Eigen::Vector2d &lo = box.lo, &hi = box.hi;
        const Eigen::Vector2d extent = hi - lo;
        // At most about three times PointGrid's cap on cells, so that a few far samples cost
        // no memory.
        const double cap = static_cast<double>(
            std::max(PointGrid::kMinCellCap, PointGrid::kCellsPerPoint * samples.size()));
        const double s = std::max({cell_size, std::sqrt(extent.x() * extent.y() / cap),
                                   extent.maxCoeff() / cap, std::numeric_limits<double>::min()});
        const double inv = 1.0 / s;
        grid_ = CellGrid(lo, s, static_cast<int>(extent.x() * inv) + 1,
                         static_cast<int>(extent.y() * inv) + 1);
        slack_ = kRelativeSlack * (lo.cwiseAbs().maxCoeff() + hi.cwiseAbs().maxCoeff() + s);
        cells_.resize(grid_.cell_count());
        cell_of_.resize(samples.size());
        member_at_.resize(samples.size());
        for (std::size_t i = 0; i < samples.size(); ++i)
            cell_of_[i] = static_cast<std::uint32_t>(grid_.key_of(samples[i]));
    }

    void insert(SampleIndex s) {
        cells_[cell_of_[s]].push_back({samples_[s].x(), samples_[s].y(), s});
        member_at_[s] = static_cast<SampleIndex>(members_.size());
        members_.push_back(s);
    }

    /// s must be in the grid.
    void remove(SampleIndex s) {
        std::vector<Entry>& cell = cells_[cell_of_[s]];
        *std::find_if(cell.begin(), cell.end(), [s](const Entry& e) { return e.index == s; }) =
            cell.back();
        cell.pop_back();
        members_[member_at_[s]] = members_.back();
        member_at_[members_.back()] = member_at_[s];
        members_.pop_back();
    }

    /// Calls f(index, squared distance) for every model point in the cells that can hold
    /// points within radius of q, a sample; or for every model point when those cells
    /// outnumber them (a small model's wide search would walk mostly empty cells).
    template <class F>
    void for_each_candidate(const Eigen::Vector2d& q, double radius, F&& f) const {
        const CellBox box = grid_.cells_within(q, radius + slack_ + kRelativeSlack * radius);
        if (static_cast<double>(box.x1 - box.x0 + 1) * static_cast<double>(box.y1 - box.y0 + 1) >
            static_cast<double>(members_.size())) {
            for (const SampleIndex m : members_)
                f(m, squared_distance(samples_[m], q));
            return;
        }
        for (int y = box.y0; y <= box.y1; ++y)
            for (int x = box.x0; x <= box.x1; ++x)
                for (const Entry& e : cells_[grid_.key(x, y)])
                    f(e.index, squared_distance({e.x, e.y}, q));
    }

    /// The model point nearest to q, exact, and its squared distance; the model must not be
    /// empty and q must lie in the samples' bounding box. Rings of cells around q's cell until
    /// no unvisited cell can hold a nearer point, or, once the rings have visited more cells
    /// than the model has points, every model point: a small model among many samples (k = 1)
    /// would otherwise cost a walk over the whole grid per sample.
    std::pair<SampleIndex, double> nearest(const Eigen::Vector2d& q) const {
        const Eigen::Vector2i c = grid_.cell_of(q);
        const int nx = grid_.nx(), ny = grid_.ny();
        std::pair<SampleIndex, double> best{kNone, std::numeric_limits<double>::infinity()};
        const auto scan = [&](int y, int x0, int x1) {
            for (int x = x0; x <= x1; ++x)
                for (const Entry& e : cells_[grid_.key(x, y)]) {
                    const double d2 = squared_distance({e.x, e.y}, q);
                    if (d2 < best.second) best = {e.index, d2};
                }
        };
        const OutsideBound outside(grid_, q, slack_);
        for (int r = 0;; ++r) {
            for_each_ring_run(c.x(), c.y(), r, nx, ny, scan);
            const double bound = outside.squared(ring_box(c.x(), c.y(), r, nx, ny));
            if (std::isinf(bound) || best.second <= bound) return best;
            const double visited = (2.0 * r + 1) * (2.0 * r + 1);
            if (visited > static_cast<double>(members_.size())) break;
        }
        for (const SampleIndex m : members_) {
            const double d2 = squared_distance(samples_[m], q);
            if (d2 < best.second) best = {m, d2};
        }
        return best;
    }

  private:
    struct Entry {
        double x, y;
        SampleIndex index;
    };

    const std::vector<Eigen::Vector2d>& samples_;
    CellGrid grid_;
    double slack_;
    std::vector<std::vector<Entry>> cells_;
    std::vector<std::uint32_t> cell_of_;  ///< per sample, the key of the cell it falls in
    std::vector<SampleIndex> members_;    ///< the model points, in no order
    std::vector<SampleIndex> member_at_;  ///< per model point, its position in members_
};

/// The samples sorted by the rows and columns of a grid of `cell_size`, so that samples near
/// each other lie near each other in memory: what a move touches are the samples around two
/// points. `original[p]` is the index in the input of the sample at position p.
struct SpatialOrder {
    std::vector<Eigen::Vector2d> points;
    std::vector<SampleIndex> original;
};

SpatialOrder spatial_order(const std::vector<Eigen::Vector2d>& samples, double cell_size,
                           const MemoryBudget& memory) {
    SpatialOrder order;
    if (samples.empty()) return order;
    // Row-major cells from the bounding box's corner, each by increasing index.
    const CellGroups groups =
        group_by_cell(samples, GridFrame{cell_size, bounding_box(samples).lo}, memory);
    order.original = groups.members;
    order.points.reserve(samples.size());
    for (const SampleIndex s : order.original)
        order.points.push_back(samples[s]);
    return order;
}

/// The search's state: the current model and, per sample x_i, its log-sum
/// S_i = ln Σ_j e^(−|x_i − μ_j|²/2σ²) over exactly the model points within ρ_i of x_i, where
/// ρ_i² = d*² + (cσ)² with d* the distance to the nearest model point when S_i was last
/// computed from scratch. S_i is kept anchored at its largest term, the nearest model point
/// μ_n at distance d_n: S_i = −d_n²/2σ² + ln W_i, W_i = Σ_j e^(−(d_j² − d_n²)/2σ²) >= 1.
/// LL = Σ_i S_i + n·ln[1/(2πσ² k)] (Eq. 2.7).
///
/// Why S_i is as good as a sample's sum in samplemap::log_likelihood: a from-scratch sum misses
/// only terms below e^(−c²/2) of its largest. Until the next one the largest term can only
/// grow, since a removal of the nearest model point always recomputes; and a term within ρ_i
/// is added or removed exactly. So every missing term stays below e^(−c²/2) of the largest,
/// fewer than k of them: S_i is within ln(1 + k·e^(−c²/2)) of the exact log-sum.
///
/// Why subtracting a term from W_i in place is safe: the only term ever subtracted is one other
/// than the anchor's, and the anchor's term 1, which stays, is at least as large. So the share
/// removed is at most 1/2 and the subtraction's condition number W/(W − w) at most 2 — not the
/// unbounded one of removing the dominant term, which is why losing the anchor recomputes.
/// Between two from-scratch sums each operation on W_i rounds by a few ulps of a value that is
/// at most its term count, and W_i stays >= 1: after N operations the relative error of W_i is
/// about N·count·ε at most (tens of operations and about 25 terms on Sieg Hall: ~1e-13).
/// Subtracting only tiny shares and recomputing the rest would recompute eight times as many
/// sums per move there (154 instead of 19) and miss the time budget.
///
/// Samples are numbered internally in spatial order (SpatialOrder); the model's slots hold
/// internal numbers.
class Annealer {
  public:
    Annealer(const Annealer&) = delete;
    Annealer& operator=(const Annealer&) = delete;
    Annealer(const std::vector<Eigen::Vector2d>& samples, const Model& initial, double sigma,
             double cutoff, const MemoryBudget& memory)
        : order_(spatial_order(samples, sample_cell(sigma, cutoff), memory)),
          points_(order_.points),
          inv_two_variance_(1.0 / (2.0 * sigma * sigma)),
          reach2_(cutoff * sigma * cutoff * sigma),
          first_look_(kFirstLook * cutoff * sigma),
          listed_reach_(kListedReach * cutoff * sigma),
          normaliser_(detail::log_normaliser(sigma, initial.size())),
          model_grid_(points_, kModelCell * cutoff * sigma),
          sample_grid_(points_, sample_cell(sigma, cutoff)),
          in_model_(samples.size(), 0),
          marked_(samples.size(), 0),
          state_(samples.size()),
          terms_(initial.size()) {
        std::vector<SampleIndex> internal(samples.size());
        for (std::size_t p = 0; p < samples.size(); ++p)
            internal[order_.original[p]] = static_cast<SampleIndex>(p);
        model_.reserve(initial.size());
        for (const SampleIndex s : initial) {
            model_.push_back(internal[s]);
            in_model_[internal[s]] = 1;
            model_grid_.insert(internal[s]);
        }
        for (std::size_t i = 0; i < samples.size(); ++i)
            store({static_cast<SampleIndex>(i), from_scratch(static_cast<SampleIndex>(i))});
        resum();
    }

    /// The model's slots, in internal numbers.
    const Model& slots() const { return model_; }
    /// A model in internal numbers, in the input's.
    Model original(const Model& slots) const {
        Model model(slots.size());
        for (std::size_t j = 0; j < slots.size(); ++j)
            model[j] = order_.original[slots[j]];
        return model;
    }
    double log_likelihood() const { return log_likelihood_; }

    /// Sets the log-likelihood to Σ_i S_i afresh, dropping the rounding that the accumulated
    /// ΔLL of many moves carry.
    void resum() {
        double total = 0.0;
        for (const SampleState& s : state_)
            total += std::log(s.weight_sum) - s.nearest_d2 * inv_two_variance_;
        log_likelihood_ = total + static_cast<double>(points_.size()) * normaliser_;
    }

    /// A sample outside the model, uniformly.
    SampleIndex random_outside(Random& random) const {
        for (;;) {
            const auto b = static_cast<SampleIndex>(random.below(points_.size()));
            if (!in_model_[b]) return b;
        }
    }

    /// A sample outside the model within `radius` of the sample in `slot`, uniformly; else
    /// random_outside().
    SampleIndex nearby_outside(std::size_t slot, double radius, Random& random) {
        candidates_.clear();
        sample_grid_.for_each_within(points_[model_[slot]], radius, [&](std::size_t i, double) {
            if (!in_model_[i]) candidates_.push_back(static_cast<SampleIndex>(i));
        });
        if (candidates_.empty()) return random_outside(random);
        return candidates_[random.below(candidates_.size())];
    }

    /// ΔLL (Eq. 4.22) of replacing the model sample in `slot` by sample b, outside the model.
    /// The move stays pending until accept() or reject().
    double evaluate(std::size_t slot, SampleIndex b) {
        slot_ = slot;
        a_ = model_[slot];
        b_ = b;
        model_grid_.remove(a_);
        model_grid_.insert(b_);
        changes_.clear();
        // ΔS_i = ln(W_i'/W_i) − (d_n'² − d_n²)/2σ², summed. The logarithms are taken of
        // products of kRatiosPerLog sums, before and after: a division per change would cost
        // more than the logarithms.
        double after = 1.0, before = 1.0, log_ratio = 0.0, anchor_shift = 0.0;
        const auto push = [&](SampleIndex i, const SampleState& next) {
            const SampleState& old = state_[i];
            after *= next.weight_sum;
            before *= old.weight_sum;
            anchor_shift += next.nearest_d2 - old.nearest_d2;
            changes_.push_back({i, next});
            if (changes_.size() % kRatiosPerLog == 0) {
                log_ratio += std::log(after) - std::log(before);
                after = before = 1.0;
            }
        };
        const Eigen::Vector2d pa = points_[a_], pb = points_[b_];
        const double listed2 = listed_reach_ * listed_reach_;
        // Whether a sample with ρ_i <= Q can lie within ρ_i of both a and b (|a − b| <= 2Q, with
        // a margin for rounding); if not, the two passes below meet disjoint samples.
        const bool overlap = squared_distance(pa, pb) <= 4.0 * listed2 * (1.0 + 1e-6);
        // First the sums that hold a's term, then those that gain b's term only. A sample with
        // ρ_i <= Q is affected only if it lies within Q of a or b; the listed ones (ρ_i > Q)
        // are skipped here and checked one by one below.
        sample_grid_.for_each_candidate(pa, listed_reach_, [&](std::size_t i, double d2a) {
            if (d2a > listed2) return;
            const SampleState& s = state_[i];
            if (s.sum_reach2 > listed2 || !(d2a <= s.sum_reach2)) return;
            if (overlap) marked_[i] = 1;
            const auto sample = static_cast<SampleIndex>(i);
            if (s.nearest == a_) return push(sample, from_scratch(sample));
            SampleState next = without_a(s, d2a);
            if (overlap) {
                const double d2b = squared_distance(points_[i], pb);
                if (d2b <= s.sum_reach2) next = with_b(next, d2b);
            }
            push(sample, next);
        });
        const std::size_t losing = overlap ? changes_.size() : 0;
        sample_grid_.for_each_candidate(pb, listed_reach_, [&](std::size_t i, double d2b) {
            if (d2b > listed2) return;
            const SampleState& s = state_[i];
            if (s.sum_reach2 > listed2 || !(d2b <= s.sum_reach2) || (overlap && marked_[i])) return;
            push(static_cast<SampleIndex>(i), with_b(s, d2b));
        });
        for (std::size_t t = 0; t < losing; ++t)
            marked_[changes_[t].sample] = 0;
        for (const SampleIndex i : listed_) {
            SampleState next;
            if (change_listed(i, pa, pb, next)) push(i, next);
        }
        delta_ =
            log_ratio + (std::log(after) - std::log(before)) - anchor_shift * inv_two_variance_;
        return delta_;
    }

    void accept() {
        for (const Change& c : changes_)
            store(c);
        model_[slot_] = b_;
        in_model_[a_] = 0;
        in_model_[b_] = 1;
        log_likelihood_ += delta_;
    }

    void reject() {
        model_grid_.remove(b_);
        model_grid_.insert(a_);
    }

  private:
    /// Cell size of the grid over the samples, positive even if cσ underflows.
    static double sample_cell(double sigma, double cutoff) {
        return std::max(kSampleCell * cutoff * sigma, std::numeric_limits<double>::min());
    }

    /// What the search keeps per sample.
    struct SampleState {
        double weight_sum = 0.0;            ///< W_i
        double sum_reach2 = 0.0;            ///< ρ_i²
        double nearest_d2 = 0.0;            ///< d_n²
        SampleIndex nearest = kNone;        ///< the anchor μ_n
        SampleIndex list_position = kNone;  ///< in listed_, or kNone
    };

    /// A sample's state under the pending move.
    struct Change {
        SampleIndex sample;
        SampleState state;
    };

    /// W_i from scratch over the model points (after the pending move, if any) within
    /// ρ_i = √(d*² + (cσ)²), d* found by a growing search if no model point is near.
    SampleState from_scratch(SampleIndex i) {
        const Eigen::Vector2d& x = points_[i];
        double* const d2s = terms_.data();  // sized for the whole model
        std::size_t count = 0;
        SampleState s;
        s.nearest_d2 = std::numeric_limits<double>::infinity();
        model_grid_.for_each_candidate(x, first_look_, [&](SampleIndex j, double d2) {
            d2s[count++] = d2;
            if (d2 < s.nearest_d2) {
                s.nearest_d2 = d2;
                s.nearest = j;
            }
        });
        // All model points within first_look are candidates: if the nearest of them lies that
        // close, it is the nearest; if its whole disc fits too, all terms are here.
        if (!(s.nearest_d2 + reach2_ <= first_look_ * first_look_)) {
            if (!(s.nearest_d2 <= first_look_ * first_look_))
                std::tie(s.nearest, s.nearest_d2) = model_grid_.nearest(x);
            count = 0;
            model_grid_.for_each_candidate(x, std::sqrt(s.nearest_d2 + reach2_),
                                           [&](SampleIndex, double d2) { d2s[count++] = d2; });
        }
        s.sum_reach2 = s.nearest_d2 + reach2_;
        for (std::size_t t = 0; t < count; ++t)
            if (d2s[t] <= s.sum_reach2)
                s.weight_sum += exp_of_((s.nearest_d2 - d2s[t]) * inv_two_variance_);
        return s;
    }

    /// The state after a's term, at squared distance d2a, leaves the sum; a is not the anchor.
    SampleState without_a(SampleState s, double d2a) const {
        s.weight_sum -= exp_of_((s.nearest_d2 - d2a) * inv_two_variance_);
        return s;
    }

    /// The state after b's term, at squared distance d2b <= ρ_i², enters the sum.
    SampleState with_b(SampleState s, double d2b) const {
        if (d2b >= s.nearest_d2) {
            s.weight_sum += exp_of_((s.nearest_d2 - d2b) * inv_two_variance_);
        } else {  // b becomes the anchor
            s.weight_sum = s.weight_sum * exp_of_((d2b - s.nearest_d2) * inv_two_variance_) + 1.0;
            s.nearest_d2 = d2b;
            s.nearest = b_;
        }
        return s;
    }

    /// The state of a listed sample (ρ_i > Q) under the pending move, in `next`; false if the
    /// move leaves it alone. One whose nearest point becomes b is recomputed, so that its
    /// radius shrinks around b and it likely leaves the list.
    bool change_listed(SampleIndex i, const Eigen::Vector2d& pa, const Eigen::Vector2d& pb,
                       SampleState& next) {
        const SampleState& s = state_[i];
        const double d2a = squared_distance(points_[i], pa);
        const double d2b = squared_distance(points_[i], pb);
        const bool loses_a = d2a <= s.sum_reach2, gains_b = d2b <= s.sum_reach2;
        if ((loses_a && s.nearest == a_) || (gains_b && d2b < s.nearest_d2)) {
            next = from_scratch(i);
            return true;
        }
        next = loses_a ? without_a(s, d2a) : s;
        if (gains_b) next = with_b(next, d2b);
        return loses_a || gains_b;
    }

    /// Makes a change the sample's state, and keeps listed_ the samples with ρ_i > Q.
    void store(const Change& c) {
        SampleState& s = state_[c.sample];
        const SampleIndex position = s.list_position;
        s = c.state;
        s.list_position = position;
        const bool listed = s.sum_reach2 > listed_reach_ * listed_reach_;
        if (listed && position == kNone) {
            s.list_position = static_cast<SampleIndex>(listed_.size());
            listed_.push_back(c.sample);
        } else if (!listed && position != kNone) {
            state_[listed_.back()].list_position = position;
            listed_[position] = listed_.back();
            listed_.pop_back();
            s.list_position = kNone;
        }
    }

    const SpatialOrder order_;
    const std::vector<Eigen::Vector2d>& points_;  ///< the samples, in internal numbers
    double inv_two_variance_;
    double reach2_;        ///< (cσ)²
    double first_look_;    ///< metres
    double listed_reach_;  ///< Q, metres
    double normaliser_;    ///< ln[1/(2πσ² k)]
    double log_likelihood_ = 0.0;
    ModelGrid model_grid_;
    PointGrid sample_grid_;
    detail::ExpOfNonPositive exp_of_;
    Model model_;  ///< per slot, a sample

    // Per sample.
    std::vector<std::uint8_t> in_model_;
    std::vector<std::uint8_t> marked_;  ///< while evaluating (if a and b overlap): loses a's term
    std::vector<SampleState> state_;

    std::vector<SampleIndex> listed_;  ///< the samples with ρ_i > Q
    std::vector<double> terms_;        ///< squared distances, while summing from scratch
    std::vector<SampleIndex> candidates_;

    // The pending move.
    std::size_t slot_ = 0;
    SampleIndex a_ = kNone, b_ = kNone;
    std::vector<Change> changes_;
    double delta_ = 0.0;  ///< its ΔLL
};

void check_initial_temperature(double t0) {
    if (!(t0 >= 0.0 && std::isfinite(t0)))
        throw bad_input("the initial temperature must be finite and non-negative");
}

void check_schedule(const AnnealingOptions& o) {
    if (!(o.cooling > 0.0 && o.cooling < 1.0)) throw bad_input("cooling must lie in (0, 1)");
    if (!(o.final_temperature > 0.0 && std::isfinite(o.final_temperature)))
        throw bad_input("the final temperature must be positive and finite");
}

void check(const std::vector<Eigen::Vector2d>& samples, const Model& initial,
           const AnnealingOptions& o) {
    detail::inverse_two_variance(o.sigma, kWho);
    if (initial.empty()) throw bad_input("the model is empty");
    std::vector<std::uint8_t> seen(samples.size(), 0);
    for (const SampleIndex s : initial) {
        if (s >= samples.size()) throw bad_input("a model index is out of range");
        if (seen[s]++) throw bad_input("the model holds a sample twice");
    }
    detail::check_points(samples, model_points(samples, initial), kWho);
    check_schedule(o);
    check_initial_temperature(o.initial_temperature);
    if (!(o.acceptance > 0.0 && o.acceptance < 1.0))
        throw bad_input("the initial acceptance must lie in (0, 1)");
    if (!(o.local_radius >= 0.0 && std::isfinite(o.local_radius)))
        throw bad_input("the local radius must be finite and non-negative");
    if (!(o.seconds >= 0.0)) throw bad_input("seconds must be non-negative");
}

}  // namespace

AnnealingResult simulated_annealing(const std::vector<Eigen::Vector2d>& samples,
                                    const Model& initial, const AnnealingOptions& options) {
    const auto start = std::chrono::steady_clock::now();
    check(samples, initial, options);
    const std::size_t k = initial.size();
    const double cutoff = detail::resolve_cutoff(options.cutoff, k, kWho);
    Annealer state(samples, initial, options.sigma, cutoff, options.memory);
    Random random(options.seed);
    const std::size_t m = options.steps > 0 ? options.steps : k;
    const double local_radius =
        options.local_radius > 0.0 ? options.local_radius : kLocalRadius * options.sigma;
    // Alg. 4.3, line 3: a uniform model sample, and a sample outside the model.
    const auto propose = [&](std::size_t& slot) {
        slot = static_cast<std::size_t>(random.below(k));
        return options.proposal == AnnealingProposal::Local
                   ? state.nearby_outside(slot, local_radius, random)
                   : state.random_outside(random);
    };
    const bool can_move = k < samples.size();

    AnnealingResult result;
    result.initial_log_likelihood = state.log_likelihood();
    const auto out_of_time = [&](std::uint64_t moves) {
        return options.seconds > 0.0 && moves % kClockInterval == 0 &&
               std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() >=
                   options.seconds;
    };
    double t = options.initial_temperature;
    if (t == 0.0 && can_move) {
        // The trial moves are bounded by the budgets too: at most `iterations` of them, and
        // within `seconds` (the schedule then has no time left and stops at once).
        std::uint64_t trials =
            options.trial_moves > 0 ? options.trial_moves : std::max(m, kMinTrialMoves);
        if (options.iterations > 0) trials = std::min(trials, options.iterations);
        double worse = 0.0;
        std::size_t count = 0;
        for (; result.trial_moves < trials && !out_of_time(result.trial_moves);
             ++result.trial_moves) {
            std::size_t slot;
            const SampleIndex b = propose(slot);
            const double delta = state.evaluate(slot, b);
            state.reject();
            if (delta < 0.0) {
                worse -= delta;
                ++count;
            }
        }
        // e^(−mean/t0) = p0.
        t = count > 0 ? worse / static_cast<double>(count) / -std::log(options.acceptance)
                      : options.final_temperature;
        if (!std::isfinite(t)) throw bad_input("the trial moves give no finite temperature");
    }
    result.initial_temperature = t;

    const auto out_of_budget = [&] {
        return (options.iterations > 0 && result.iterations >= options.iterations) ||
               out_of_time(result.iterations);
    };
    // The best model is copied only when the search leaves it for a worse one.
    bool at_best = true;
    double best = state.log_likelihood();
    Model best_slots;
    detail::ExpOfNonPositive exp_of;
    for (; can_move && t >= options.final_temperature; t *= options.cooling) {
        std::size_t step = 0;
        for (; step < m && !out_of_budget(); ++step) {
            std::size_t slot;
            const SampleIndex b = propose(slot);
            const double delta = state.evaluate(slot, b);
            ++result.iterations;
            // Eq. 4.23; the uniform draw only for a worse model.
            if (delta >= 0.0 || random.unit() < exp_of(delta / t)) {
                if (at_best && delta < 0.0) {
                    best_slots = state.slots();
                    best = state.log_likelihood();
                    at_best = false;
                }
                state.accept();
                ++result.accepted;
                if (!at_best && state.log_likelihood() > best) at_best = true;
            } else {
                state.reject();
            }
        }
        if (step < m) break;  // out of budget
        state.resum();
        if (options.progress) options.progress(result.iterations, t, state.log_likelihood());
    }
    if (at_best) {
        best_slots = state.slots();
        best = state.log_likelihood();
    }
    result.best = state.original(best_slots);
    result.best_log_likelihood = best;
    result.final_model = state.original(state.slots());
    result.final_log_likelihood = state.log_likelihood();
    return result;
}

std::uint64_t schedule_length(double initial_temperature, std::size_t model_size,
                              const AnnealingOptions& options) {
    check_initial_temperature(initial_temperature);
    check_schedule(options);
    const std::uint64_t m = options.steps > 0 ? options.steps : model_size;
    const std::uint64_t most = std::numeric_limits<std::uint64_t>::max();
    std::uint64_t moves = 0;
    for (double t = initial_temperature; t >= options.final_temperature; t *= options.cooling) {
        if (moves > most - m) return most;
        moves += m;
    }
    return moves;
}

}  // namespace samplemap
