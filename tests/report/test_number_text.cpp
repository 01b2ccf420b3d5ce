// number_text: the shortest text that reads back as the same double.
#include "report/number_text.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <random>

namespace estbench {
namespace {

TEST(NumberText, IsShortest) {
    EXPECT_EQ(number_text(0.1), "0.1");
    EXPECT_EQ(number_text(3.0), "3");
    EXPECT_EQ(number_text(-0.0), "-0");
    EXPECT_EQ(number_text(1.0 / 3.0), "0.3333333333333333");
    EXPECT_EQ(number_text(2.5e-7), "2.5e-07");
    EXPECT_EQ(number_text(1e300), "1e+300");
}

TEST(NumberText, SpellsNonFiniteValuesOneWay) {
    EXPECT_EQ(number_text(std::numeric_limits<double>::infinity()), "inf");
    EXPECT_EQ(number_text(-std::numeric_limits<double>::infinity()), "-inf");
    EXPECT_EQ(number_text(std::nan("")), "nan");
    EXPECT_EQ(number_text(-std::nan("")), "nan");
}

TEST(NumberText, RoundTripsEveryDouble) {
    std::mt19937_64 random(20240611);
    for (int i = 0; i < 20000; ++i) {
        double value;
        const std::uint64_t bits = random();
        std::memcpy(&value, &bits, sizeof value);
        if (!std::isfinite(value)) continue;
        EXPECT_EQ(std::strtod(number_text(value).c_str(), nullptr), value) << number_text(value);
    }
    for (double value : {std::numeric_limits<double>::denorm_min(),
                         std::numeric_limits<double>::max(), std::numeric_limits<double>::min()})
        EXPECT_EQ(std::strtod(number_text(value).c_str(), nullptr), value);
}

TEST(NumberText, PrintfTextFormatsOneNumberForPeople) {
    EXPECT_EQ(printf_text("%.1f", 2.25), "2.2");  // round half to even, as printf does
    EXPECT_EQ(printf_text("%.0f %%", 37.6), "38 %");
    EXPECT_EQ(printf_text("%.2f", 180.0 / kDegreesPerRadian * kDegreesPerRadian), "180.00");
}

}  // namespace
}  // namespace estbench
