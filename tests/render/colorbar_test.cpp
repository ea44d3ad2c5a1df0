#include "render/colorbar.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace isph::render::colorbar_test {
namespace {

void expect_ticks(const std::vector<double>& got, const std::vector<double>& want) {
    ASSERT_EQ(got.size(), want.size());
    for (std::size_t i = 0; i < got.size(); ++i) EXPECT_NEAR(got[i], want[i], 1e-12) << i;
}

TEST(NiceTicks, UnitIntervalSteps) {
    expect_ticks(nice_ticks(0, 1, 6), {0, 0.2, 0.4, 0.6, 0.8, 1.0});
    expect_ticks(nice_ticks(0, 1, 11), {0, .1, .2, .3, .4, .5, .6, .7, .8, .9, 1});
    expect_ticks(nice_ticks(0, 1, 5), {0, 0.5, 1.0});  // 0.25 is not a 1-2-5 step
    expect_ticks(nice_ticks(0, 1, 2), {0, 1});
}

TEST(NiceTicks, PressureRanges) {
    expect_ticks(nice_ticks(0, 3000, 6), {0, 1000, 2000, 3000});
    expect_ticks(nice_ticks(-3.7, 12.2, 6), {0, 5, 10});
    expect_ticks(nice_ticks(-500, 2500, 7), {-500, 0, 500, 1000, 1500, 2000, 2500});
    expect_ticks(nice_ticks(0.013, 0.0171, 5), {0.013, 0.014, 0.015, 0.016, 0.017});
    expect_ticks(nice_ticks(0.013, 0.0171, 4), {0.014, 0.016});
    // alignment matters: step 20 gives two ticks where the naive step 50 would give none
    expect_ticks(nice_ticks(0.4, 42.4, 2), {20, 40});
}

TEST(NiceTicks, PropertiesOverManyRanges) {
    for (double lo : {-1e5, -7.3, -0.002, 0.0, 0.4, 12.0}) {
        for (double span : {1e-3, 0.37, 1.0, 42.0, 9.9e4}) {
            for (int n : {2, 3, 5, 6, 8, 11}) {
                const std::vector<double> t = nice_ticks(lo, lo + span, n);
                ASSERT_FALSE(t.empty()) << lo << " " << span << " " << n;
                EXPECT_LE(static_cast<int>(t.size()), n);
                const double step = tick_step(t);
                if (t.size() < 2) continue;
                // 1-2-5 step, evenly spaced, inside the range
                const double mant = step / std::pow(10.0, std::floor(std::log10(step) + 1e-9));
                EXPECT_TRUE(std::abs(mant - 1) < 1e-6 || std::abs(mant - 2) < 1e-6 ||
                            std::abs(mant - 5) < 1e-6)
                    << step;
                EXPECT_GE(t.front(), lo - 1e-9 * span);
                EXPECT_LE(t.back(), lo + span + 1e-9 * span);
                for (std::size_t i = 1; i < t.size(); ++i) {
                    EXPECT_NEAR(t[i] - t[i - 1], step, 1e-6 * step);
                }
                // the next smaller 1-2-5 step would have given too many ticks
                EXPECT_GT(span / step, n / 2.5 - 2);
            }
        }
    }
}

TEST(NiceTicks, DegenerateAndReversedRanges) {
    expect_ticks(nice_ticks(4.0, 4.0, 6), {4.0});
    expect_ticks(nice_ticks(1, 0, 6), {0, 0.2, 0.4, 0.6, 0.8, 1.0});
    EXPECT_THROW(nice_ticks(0, 1, 1), std::invalid_argument);
    EXPECT_THROW(nice_ticks(0, INFINITY, 5), std::invalid_argument);
    EXPECT_THROW(nice_ticks(NAN, 1, 5), std::invalid_argument);
}

TEST(NiceTicks, ZeroIsExactlyZero) {
    const std::vector<double> t = nice_ticks(-0.3, 0.3, 7);
    bool found = false;
    for (double v : t) found = found || (v == 0.0 && !std::signbit(v));
    EXPECT_TRUE(found);
}

TEST(FormatTick, DecimalsFollowTheStep) {
    EXPECT_EQ(format_tick(0.0, 0.2), "0.0");
    EXPECT_EQ(format_tick(0.4, 0.2), "0.4");
    EXPECT_EQ(format_tick(1500, 500), "1500");
    EXPECT_EQ(format_tick(-500, 500), "-500");
    EXPECT_EQ(format_tick(0.015, 0.001), "0.015");
    EXPECT_EQ(format_tick(0.25, 0.25), "0.25");
    EXPECT_EQ(format_tick(3, 1), "3");
}

TEST(FormatTick, NoNegativeZero) {
    EXPECT_EQ(format_tick(-1e-17, 0.1), "0.0");
    EXPECT_EQ(format_tick(-0.0, 10), "0");
    EXPECT_EQ(format_tick(-0.01, 1), "0");
}

TEST(FormatTick, ScientificForLongLabels) {
    EXPECT_EQ(format_tick(250000, 50000), "2.5e5");
    EXPECT_EQ(format_tick(1e6, 1e6), "1e6");
    EXPECT_EQ(format_tick(2e-4, 1e-4), "2e-4");
    EXPECT_EQ(format_tick(0, 50000), "0");
}

}  // namespace
}  // namespace isph::render::colorbar_test
