// Fuzzy k-means' E-step per box of samples (evaluation/box_kernel.h, MixtureNeighbourhood::
// gather() and credit(), internal to the library) against a slow obvious per-sample computation
// over the whole model on real data, and every instruction set's kernel against the portable one,
// bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "evaluation/box_kernel.h"
#include "evaluation/mixture_neighbourhood.h"
#include "samplemap/optimisers/fuzzy_kmeans.h"
#include "test_data.h"

namespace {

using samplemap::detail::BoxCandidates;
using samplemap::detail::MixtureNeighbourhood;
using Points = std::vector<Eigen::Vector2d>;

std::uint64_t bits(double x) {
    std::uint64_t b;
    std::memcpy(&b, &x, sizeof b);
    return b;
}

/// The samples in square boxes of side `side`, by their indices.
std::vector<std::vector<std::size_t>> boxes_of(const Points& data, double side) {
    std::map<std::pair<long, long>, std::vector<std::size_t>> cells;
    for (std::size_t i = 0; i < data.size(); ++i)
        cells[{std::lround(std::floor(data[i].x() / side)),
               std::lround(std::floor(data[i].y() / side))}]
            .push_back(i);
    std::vector<std::vector<std::size_t>> boxes;
    for (auto& [cell, members] : cells)
        boxes.push_back(std::move(members));
    return boxes;
}

/// Gathers the box of `members` (each sample alone if the box is refused, as the E-step does),
/// calls f(sample index) for each sample after gathering for it, and done() after the samples of
/// each gathering. Returns whether the box was gathered whole.
template <class F, class Done>
bool for_each_gathered(const MixtureNeighbourhood& mixture, const Points& data,
                       const std::vector<std::size_t>& members, BoxCandidates& box, F&& f,
                       Done&& done) {
    Eigen::Vector2d lo = data[members[0]], hi = lo;
    for (const std::size_t i : members) {
        lo = lo.cwiseMin(data[i]);
        hi = hi.cwiseMax(data[i]);
    }
    if (mixture.gather(lo, hi, box)) {
        for (const std::size_t i : members)
            f(i);
        done();
        return true;
    }
    for (const std::size_t i : members) {
        mixture.gather(data[i], data[i], box);
        f(i);
        done();
    }
    return false;
}

struct Case {
    const char* log;
    std::size_t model_every;  ///< the model: every so many of the data
};

class BoxEStep : public testing::TestWithParam<Case> {};

// Per sample, over all k means: d*², the terms e^(−(d² − d*²)/2σ²) by the same fast exp, the
// credited ones (at least e^(−c²/2)), their sum, and each posterior added to its mean. The box's
// candidates must hold every credited mean (the credited terms are the same, bit for bit), and
// the log-sums and the summed credits agree up to the order of the additions.
TEST_P(BoxEStep, AgreesWithEachSampleOverTheWholeModel) {
    const Case& p = GetParam();
    SAMPLEMAP_REQUIRE_FILE(samplemap::test::carmen_log(p.log));
    const Points& all = samplemap::test::carmen_samples(p.log);
    const Points data = samplemap::test::every_nth(all, all.size() / 20000);
    const Points model = samplemap::test::every_nth(data, p.model_every, 3);
    const double sigma = 0.05, inv = 1.0 / (2 * sigma * sigma);
    const double cutoff = samplemap::detail::resolve_cutoff(0.0, model.size(), "test");
    const double min_weight = std::exp(-0.5 * cutoff * cutoff);
    const MixtureNeighbourhood mixture(model, sigma, cutoff);
    const samplemap::detail::ExpOfNonPositive exp_of;

    const std::size_t k = model.size();
    std::vector<Eigen::Vector3d> slow(k, Eigen::Vector3d::Zero()), fast = slow;
    std::vector<double> weight(k);
    BoxCandidates box;
    std::size_t credited_terms = 0, boxes = 0, refused = 0;
    for (const std::vector<std::size_t>& members : boxes_of(data, 0.5 * mixture.reach())) {
        const auto credit_sample = [&](std::size_t i) {
            const Eigen::Vector2d& x = data[i];
            double nearest = std::numeric_limits<double>::infinity();
            for (std::size_t j = 0; j < k; ++j) {
                const double dx = model[j].x() - x.x(), dy = model[j].y() - x.y();
                weight[j] = dx * dx + dy * dy;
                nearest = std::min(nearest, weight[j]);
            }
            double eta = 0.0;
            std::map<std::size_t, double> credited;
            for (std::size_t j = 0; j < k; ++j) {
                weight[j] = exp_of((nearest - weight[j]) * inv);
                if (weight[j] >= min_weight) {
                    eta += weight[j];
                    credited[j] = weight[j];
                }
            }
            for (const auto& [j, w] : credited)
                slow[j] += (w / eta) * Eigen::Vector3d(1.0, x.x(), x.y());

            const auto sample =
                mixture.credit(x, min_weight, box, samplemap::detail::chosen_box_kernel());
            EXPECT_EQ(sample.nearest, nearest) << "sample " << i;
            // η >= 1 is summed in another order: its rounding, relative to η, is the log's absolute
            // one.
            EXPECT_NEAR(sample.log_sum, std::log(eta) - nearest * inv,
                        1e-14 * (1.0 + std::abs(sample.log_sum)))
                << "sample " << i;
            std::map<std::size_t, double> fast_credited;
            for (std::size_t t = 0; t < box.count; ++t)
                if (box.weight[t] > 0.0) fast_credited[box.index[t]] = box.weight[t];
            ASSERT_EQ(fast_credited.size(), credited.size()) << "sample " << i;
            for (const auto& [j, w] : credited) {
                ASSERT_EQ(fast_credited.count(j), 1u) << "sample " << i << " mean " << j;
                EXPECT_EQ(bits(fast_credited[j]), bits(w)) << "sample " << i << " mean " << j;
            }
            credited_terms += credited.size();
        };
        // The box's credits into the means', once per gathering, as the E-step adds them.
        const auto add_credits = [&] {
            for (std::size_t t = 0; t < box.count; ++t)
                fast[box.index[t]] +=
                    Eigen::Vector3d(box.credit_w[t], box.credit_x[t], box.credit_y[t]);
            ++boxes;
        };
        refused += !for_each_gathered(mixture, data, members, box, credit_sample, add_credits);
    }
    // Some boxes of these sparse samples lie too far from the means to be taken whole: both
    // ways of gathering were compared.
    EXPECT_GT(refused, 0u);
    EXPECT_GT(credited_terms, 2 * data.size());  // the samples share their credit
    EXPECT_GT(boxes, 100u);
    for (std::size_t j = 0; j < k; ++j)
        for (int d = 0; d < 3; ++d)
            EXPECT_NEAR(fast[j][d], slow[j][d], 1e-12 * (1.0 + std::abs(slow[j][d])))
                << "mean " << j << " moment " << d;
}

INSTANTIATE_TEST_SUITE_P(Radish, BoxEStep, testing::Values(Case{"intel", 5}, Case{"seattle", 20}),
                         [](const testing::TestParamInfo<Case>& info) {
                             return std::string(info.param.log) + "_every" +
                                    std::to_string(info.param.model_every);
                         });

// Each instruction set's kernel this CPU runs gives the portable kernel's bits: terms, sums and
// credits, on every box of intel's samples against a model of every tenth of them.
TEST(BoxKernel, EveryKernelGivesThePortableOnesBits) {
    SAMPLEMAP_REQUIRE_FILE(samplemap::test::carmen_log("intel"));
    const Points& data = samplemap::test::carmen_samples("intel");
    const Points model = samplemap::test::every_nth(data, 10, 1);
    const double sigma = 0.05;
    const double cutoff = samplemap::detail::resolve_cutoff(0.0, model.size(), "test");
    const double min_weight = std::exp(-0.5 * cutoff * cutoff);
    const MixtureNeighbourhood mixture(model, sigma, cutoff);
    const samplemap::detail::NamedBoxKernel portable = samplemap::detail::box_kernel(0);
    std::size_t compared = 0;
    for (std::size_t which = 1; which < samplemap::detail::box_kernel_count(); ++which) {
        const samplemap::detail::NamedBoxKernel wide = samplemap::detail::box_kernel(which);
        if (!wide.supported) continue;
        SCOPED_TRACE(wide.name);
        BoxCandidates one, other;
        for (const std::vector<std::size_t>& members : boxes_of(data, 0.5 * mixture.reach())) {
            for_each_gathered(
                mixture, data, members, one,
                [&](std::size_t i) {
                    other = one;
                    const auto a = mixture.credit(data[i], min_weight, one, portable.kernel);
                    const auto b = mixture.credit(data[i], min_weight, other, wide.kernel);
                    ASSERT_EQ(bits(a.log_sum), bits(b.log_sum)) << "sample " << i;
                    ASSERT_EQ(bits(a.nearest), bits(b.nearest)) << "sample " << i;
                    for (std::size_t t = 0; t < one.padded(); ++t) {
                        ASSERT_EQ(bits(one.weight[t]), bits(other.weight[t])) << "sample " << i;
                        ASSERT_EQ(bits(one.credit_w[t]), bits(other.credit_w[t])) << "sample " << i;
                        ASSERT_EQ(bits(one.credit_x[t]), bits(other.credit_x[t])) << "sample " << i;
                        ASSERT_EQ(bits(one.credit_y[t]), bits(other.credit_y[t])) << "sample " << i;
                    }
                    ++compared;
                },
                [] {});
        }
    }
    RecordProperty("samples_compared", static_cast<int>(compared));
    // This CPU's wider kernels were compared on every sample (none where it has none).
    std::size_t wide_supported = 0;
    for (std::size_t which = 1; which < samplemap::detail::box_kernel_count(); ++which)
        wide_supported += samplemap::detail::box_kernel(which).supported;
    EXPECT_EQ(compared, wide_supported * data.size());
}

}  // namespace
