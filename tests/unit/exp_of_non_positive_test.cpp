// The fast e^t of the mixture sums (evaluation/mixture_neighbourhood.h, internal to the library):
// within 3 ulp of std::exp for t in [−700, 0], and its two-at-a-time form gives the same bits as
// one at a time, so that the likelihood and fuzzy k-means do not depend on which one ran.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>
#include <vector>

#include "evaluation/mixture_neighbourhood.h"

namespace {

using samplemap::detail::ExpOfNonPositive;

std::uint64_t bits(double x) {
    std::uint64_t b;
    std::memcpy(&b, &x, sizeof b);
    return b;
}

/// Arguments t = (offset − v)·scale over [−800, 0]: a sweep, random ones, and the edges (0, the
/// clamp at −700, a multiple of the table's step ln 2 / 16).
std::vector<double> squared_distances(double offset, double scale) {
    std::vector<double> v;
    for (int i = 0; i <= 8001; ++i)
        v.push_back(offset + 0.1 * i / scale);
    std::mt19937_64 engine(7);
    for (int i = 0; i < 20001; ++i)
        v.push_back(offset + static_cast<double>(engine() >> 11) * 0x1p-53 * 800.0 / scale);
    for (const double t : {0.0, -700.0, -700.0000001, -699.9999999, -std::log(2.0) / 16, -1e-300})
        v.push_back(offset - t / scale);
    return v;
}

// Below −700 it returns e^−700 by design; 3 ulp is the largest error over this sweep.
TEST(ExpOfNonPositive, WithinThreeUlpOfStdExp) {
    const ExpOfNonPositive exp_of;
    for (int i = 0; i <= 7000000; ++i) {
        const double t = -1e-4 * i;
        const double fast = exp_of(t), exact = std::exp(t);
        ASSERT_LE(std::abs(fast - exact), 3.0 * (std::nextafter(exact, 1.0) - exact)) << t;
    }
    EXPECT_EQ(exp_of(-800.0), exp_of(-700.0));
}

TEST(ExpOfNonPositive, InPlaceGivesTheBitsOfOneAtATime) {
    const ExpOfNonPositive exp_of;
    for (const auto& [offset, scale] : {std::pair{0.0, 1.0}, {0.0017, 200.0}, {3.5, 0.02}}) {
        const std::vector<double> v = squared_distances(offset, scale);
        for (const std::size_t count : {v.size(), v.size() - 1, std::size_t{1}, std::size_t{0}}) {
            std::vector<double> in_place(v.begin(), v.begin() + static_cast<long>(count));
            exp_of.apply_in_place(in_place.data(), count, offset, scale);
            for (std::size_t t = 0; t < count; ++t)
                ASSERT_EQ(bits(in_place[t]), bits(exp_of((offset - v[t]) * scale)))
                    << "offset " << offset << " scale " << scale << " value " << v[t];
        }
    }
}

}  // namespace
