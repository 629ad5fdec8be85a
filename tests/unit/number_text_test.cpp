// The one parser of numbers from outside: exact, strict, and never fooled by what strtod or
// a double accept.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "io/number_text.h"

namespace {

using samplemap::parse_number;
using samplemap::parse_real;
using samplemap::parse_whole;
using samplemap::round_trip_decimal;

TEST(NumberText, RealsAreWholeTextsOfFiniteNumbers) {
    EXPECT_EQ(parse_real("0.05"), 0.05);
    EXPECT_EQ(parse_real("-1.5e3"), -1500.0);
    EXPECT_EQ(parse_real("+2"), 2.0);
    EXPECT_EQ(parse_real("1e-300"), 1e-300);
    for (const char* bad : {"", " 1", "1 ", "0.o5", "0x10", "1e999", "nan", "inf", "-inf", "1,5",
                            "--1", "+", "e5", "1e"})
        EXPECT_FALSE(parse_real(bad)) << bad;
    EXPECT_TRUE(std::isnan(*parse_number("nan")));
    EXPECT_TRUE(std::isinf(*parse_number("inf")));
    EXPECT_FALSE(parse_number("1e999"));
}

TEST(NumberText, WholeNumbersAreExactUpToTwoToTheSixtyFour) {
    EXPECT_EQ(parse_whole("0"), 0u);
    // Above 2^53 a double would round: 9007199254740993 is not a double.
    EXPECT_EQ(parse_whole("9007199254740993"), 9007199254740993ull);
    EXPECT_EQ(parse_whole("18446744073709551615"), std::numeric_limits<std::uint64_t>::max());
    for (const char* bad : {"18446744073709551616", "-1", "+1", "1.0", "1e3", "", " 1", "0x1"})
        EXPECT_FALSE(parse_whole(bad)) << bad;
}

TEST(NumberText, DecimalsReadBackToTheSameDouble) {
    for (const double v :
         {0.1, 1.0 / 3.0, 1e-300, 6.02214076e23, -0.0, std::numeric_limits<double>::max(),
          std::numeric_limits<double>::denorm_min()}) {
        const std::string text = round_trip_decimal(v);
        ASSERT_TRUE(parse_real(text)) << text;
        EXPECT_EQ(*parse_real(text), v) << text;
    }
    EXPECT_EQ(round_trip_decimal(0.1), "0.1");
}

}  // namespace
