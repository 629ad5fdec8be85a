// Size targeting: the search itself, and every reducer reaching the thesis's Intel reference
// sizes (Table 5.1: 6970, 11654, 27752 and 60651 samples) within ±0.5 %.
#include <gtest/gtest.h>

#include <set>

#include "reducers/size_targeting.h"
#include "samplemap/mrpt/log_reader.h"
#include "samplemap/reducers/reduce.h"
#include "test_data.h"

namespace {

using samplemap::ReduceMethod;

TEST(MapSizeText, CountsAndPercentagesAndNothingElse) {
    EXPECT_EQ(samplemap::parse_map_size("7000", 155648), 7000u);
    EXPECT_EQ(samplemap::parse_map_size("5%", 155648), 7782u);
    EXPECT_EQ(samplemap::parse_map_size("0.0001%", 10), 1u);  // at least one sample
    for (const char* bad : {"", "0", "-3", "2.5", "1e30", "18446744073709551615", "101%", "0%", "%",
                            "5 %", "x", "nan", "inf"})
        EXPECT_FALSE(samplemap::parse_map_size(bad, 1000)) << bad;
}

TEST(SizeSearch, FindsAnExactSizeOfAStepFunction) {
    // size(p) = floor(1000 / p): 40 is reached by p in (24.39, 25].
    const auto size_of = [](double p) { return static_cast<std::size_t>(1000.0 / p); };
    const auto r = samplemap::search_parameter_for_size(size_of, 40);
    EXPECT_EQ(r.size, 40u);
    EXPECT_EQ(size_of(r.parameter), 40u);
}

TEST(SizeSearch, ReportsTheNearestWhenTheSizeCannotBeHit) {
    // Sizes jump from 10 straight to 20: asked for 14, the nearest is 10 (the smaller map).
    const auto size_of = [](double p) -> std::size_t { return p < 1.0 ? 20 : 10; };
    const auto r = samplemap::search_parameter_for_size(size_of, 14);
    EXPECT_EQ(r.size, 10u);
    EXPECT_EQ(size_of(r.parameter), 10u);
    const auto r16 = samplemap::search_parameter_for_size(size_of, 16);
    EXPECT_EQ(r16.size, 20u);
}

TEST(SizeSearch, StopsAtTheParameterLimits) {
    const auto size_of = [](double) -> std::size_t { return 5; };
    const auto r = samplemap::search_parameter_for_size(size_of, 100);
    EXPECT_EQ(r.size, 5u);
    EXPECT_LE(r.evaluations, 48);
}

class IntelReferenceSizes : public ::testing::TestWithParam<ReduceMethod> {};

}  // namespace

namespace samplemap {
void PrintTo(ReduceMethod m, std::ostream* os) {
    *os << reduce_method_name(m);
}
}  // namespace samplemap

namespace {

TEST_P(IntelReferenceSizes, WithinHalfAPercent) {
    const std::string path = samplemap::test::carmen_log("intel");
    SAMPLEMAP_REQUIRE_FILE(path);
    const auto log = samplemap::mrpt_adapter::read_log(path);
    const auto samples = samplemap::project(log);
    for (std::size_t target : {6970u, 11654u, 27752u, 60651u}) {
        samplemap::ReduceOptions o;
        o.method = GetParam();
        o.size = target;
        o.seed = 1;
        const auto r = samplemap::reduce(log, samples, o);
        EXPECT_NEAR(static_cast<double>(r.model.size()), static_cast<double>(target),
                    0.005 * static_cast<double>(target))
            << samplemap::reduce_method_name(GetParam()) << " parameter " << r.parameter;
        EXPECT_EQ(std::set<samplemap::SampleIndex>(r.model.begin(), r.model.end()).size(),
                  r.model.size())
            << "indices must be distinct";
    }
}

INSTANTIATE_TEST_SUITE_P(
    Reducers, IntelReferenceSizes,
    ::testing::Values(ReduceMethod::GridSampling, ReduceMethod::OccupancyGridSampling,
                      ReduceMethod::IncrementalClustering, ReduceMethod::FarthestPoint),
    [](const auto& info) { return std::string(samplemap::reduce_method_name(info.param)); });

}  // namespace
