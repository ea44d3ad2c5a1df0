// Quintic kernel, eq. (2.11): normalisation in 1D/2D/3D, odd gradient, compact support.
#include "sim/core/kernel_quintic.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace isph::kernel_quintic_test {
namespace {

// integral of W over R^D as a radial integral, composite Simpson with many intervals
template <int D>
double integral_of_W(const QuinticKernel<D>& k) {
    const int n = 200000;
    const double a = 0, b = k.support(), step = (b - a) / n;
    auto f = [&](double r) {
        const double w = k.W(r);
        if constexpr (D == 1)
            return 2.0 * w;
        else if constexpr (D == 2)
            return 2.0 * std::numbers::pi * r * w;
        else
            return 4.0 * std::numbers::pi * r * r * w;
    };
    double s = f(a) + f(b);
    for (int i = 1; i < n; ++i) s += (i % 2 ? 4.0 : 2.0) * f(a + i * step);
    return s * step / 3.0;
}

TEST(QuinticKernel, NormalisedInOneTwoAndThreeDimensions) {
    EXPECT_NEAR(integral_of_W(QuinticKernel<1>{0.013}), 1.0, 1e-6);
    EXPECT_NEAR(integral_of_W(QuinticKernel<2>{0.013}), 1.0, 1e-6);
    EXPECT_NEAR(integral_of_W(QuinticKernel<3>{0.013}), 1.0, 1e-6);
    EXPECT_NEAR(integral_of_W(QuinticKernel<2>{1.7}), 1.0, 1e-6);
}

TEST(QuinticKernel, ZeroBeyondSupportAndContinuousAtKnots) {
    const QuinticKernel<2> k{0.5};
    EXPECT_EQ(k.W(3 * 0.5), 0.0);
    EXPECT_EQ(k.W(2.0), 0.0);
    EXPECT_EQ(k.dW(1.6), 0.0);
    for (double R : {1.0, 2.0, 3.0}) {
        EXPECT_NEAR(k.W(R * 0.5 * (1 - 1e-9)), k.W(R * 0.5 * (1 + 1e-9)), 1e-7 * k.W(0));
        EXPECT_NEAR(k.dW(R * 0.5 * (1 - 1e-9)), k.dW(R * 0.5 * (1 + 1e-9)),
                    1e-6 * std::abs(k.dW(0.5)));
    }
}

TEST(QuinticKernel, DerivativeMatchesFiniteDifferenceAndGradientIsOdd) {
    const QuinticKernel<3> k{0.02};
    for (double r = 0.001; r < 0.06; r += 0.0037) {
        const double e = 1e-7;
        const double fd = (k.W(r + e) - k.W(r - e)) / (2 * e);
        EXPECT_NEAR(k.dW(r), fd, 1e-5 * std::abs(k.dW(0.02)));
        EXPECT_LE(k.dW(r), 0.0);
    }
    EXPECT_NEAR(k.dW(0.0), 0.0, 1e-9 * std::abs(k.dW(0.02)));
    // grad_i W(x_i - x_j) = dW r_ij / r changes sign with r_ij
    const Vec<3> rij(0.011, -0.004, 0.007);
    const double r = rij.norm();
    const Vec<3> g1 = rij * (k.dW(r) / r), g2 = (-rij) * (k.dW(r) / r);
    EXPECT_NEAR((g1 + g2).norm(), 0.0, 1e-12);
}

}  // namespace
}  // namespace isph::kernel_quintic_test
