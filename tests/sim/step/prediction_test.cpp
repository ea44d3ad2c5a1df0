// Stage 4 of the step (sim/step/prediction.cpp): u* = u^n + dt (nu lap u + g), eqs. (2.2) and
// (2.15), with the walls keeping their velocity, and div u* by eq. (2.13), on fields whose
// values are known: a uniform flow (no viscous term), a shear flow u = (c y^2, 0) (nu lap u =
// (2 nu c, 0)) and a linear flow u = (a x, b y) (div u = a + b).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "stage_scene.hpp"

namespace isph::prediction_test {
namespace {

using test::StageScene2;

constexpr Real kW = 1.0, kH = 0.5, kD0 = 0.025, kDt = 1e-3;

// fluid whose support is all fluid: farther than 3h (plus a spacing) from the walls and the
// surface, where an SPH sum has nothing but the lattice
bool deep(const StageScene2& sc, std::size_t i) {
    return sc.fluid(i) &&
           test::inside_by(sc.x(i), Vec<2>(0, 0), Vec<2>(kW, kH), 3 * sc.prm.kernel.h + kD0);
}

TEST(Prediction, UniformFlowGainsDtGAndWallsKeepTheirVelocity) {
    StageScene2 sc(test::tank_scene(kW, kH, kD0));
    // the whole tank (water and walls) moving at U: u_i - u_j = 0, so the viscous term is 0
    const Vec<2> U(0.3, -0.1);
    for (Vec<2>& u : sc.s.particles.u) u = U;
    sc.geometry();
    predict_velocity<2>(sc.prm, sc.s, sc.ws, kDt);
    const Vec<2> expected = U + kDt * Vec<2>(0.0, -9.81);
    for (std::size_t i = 0; i < sc.size(); ++i) {
        // round-off of one multiply-add on values ~0.3
        if (sc.fluid(i))
            EXPECT_LT((sc.ws.u_star[i] - expected).norm(), 1e-15) << "fluid particle " << i;
        else
            EXPECT_EQ(sc.ws.u_star[i], U) << "wall particle " << i;  // exactly its own
    }
}

TEST(Prediction, WaterAtRestFallsByDtG) {
    StageScene2 sc(test::tank_scene(kW, kH, kD0));
    sc.geometry();
    predict_velocity<2>(sc.prm, sc.s, sc.ws, kDt);
    for (std::size_t i = 0; i < sc.size(); ++i)
        EXPECT_EQ(sc.ws.u_star[i], sc.fluid(i) ? Vec<2>(0.0, -9.81 * kDt) : Vec<2>::Zero()) << i;
    // u* = dt g is uniform: div u* = 0 (each term of eq. (2.13) is exactly 0 in the water, and
    // the mirror rule shows each wall the particle's own u*)
    for (std::size_t i = 0; i < sc.size(); ++i)
        if (sc.fluid(i)) {
            EXPECT_EQ(sc.ws.div_u[i], 0.0) << "particle " << i;
        }
}

// eq. (2.15)'s Morris Laplacian on u = (c y^2, 0): nu lap u = (2 nu c, 0) where the support is
// full (the walls and the air would cut it); with g = 0 the increment is dt nu lap u alone
TEST(Prediction, ViscousTermOfAShearFlowIsNuLapU) {
    StageScene2 sc(test::tank_scene(kW, kH, kD0), {"physics.nu=0.01", "physics.g=[0, 0]"});
    const Real c = 2.0;  // [1/(m s)]
    for (std::size_t i = 0; i < sc.size(); ++i)
        sc.s.particles.u[i] = Vec<2>(c * sc.x(i)[1] * sc.x(i)[1], 0);
    sc.geometry();
    predict_velocity<2>(sc.prm, sc.s, sc.ws, kDt);
    const Real expected = kDt * 2 * 0.01 * c;  // 4e-5 m/s
    Real worst = 0;
    int n = 0;
    for (std::size_t i = 0; i < sc.size(); ++i) {
        if (!deep(sc, i)) continue;
        const Vec<2> du = sc.ws.u_star[i] - sc.s.particles.u[i];
        worst = std::max(worst, std::abs(du[0] - expected) / expected);
        EXPECT_LT(std::abs(du[1]), 1e-6 * expected) << "particle " << i;  // by symmetry
        ++n;
    }
    std::printf("[ measure ] shear flow: max relative error of nu lap u = %.3e over %d\n", worst,
                n);
    ASSERT_GT(n, 100);
    // the Morris form's lattice error at h = 1.3 d0 with eta^2 = 1e-4 h^2 (measured 5e-4): a
    // missing factor 2 or nu shows as 50% and more
    EXPECT_LT(worst, 5e-3);
}

// eq. (2.13), sum_j V (u_j - u_i) . grad W_ij, of u = (a x, b y) is a + b where the support is
// full (u* adds the uniform dt g, whose divergence is 0)
TEST(Prediction, DivergenceOfALinearFlowIsItsTrace) {
    StageScene2 sc(test::tank_scene(kW, kH, kD0));
    const Real a = 0.4, b = -0.1;
    for (std::size_t i = 0; i < sc.size(); ++i)
        sc.s.particles.u[i] = Vec<2>(a * sc.x(i)[0], b * sc.x(i)[1]);
    sc.geometry();
    predict_velocity<2>(sc.prm, sc.s, sc.ws, kDt);
    Real worst = 0;
    int n = 0;
    for (std::size_t i = 0; i < sc.size(); ++i) {
        if (!deep(sc, i)) continue;
        worst = std::max(worst, std::abs(sc.ws.div_u[i] - (a + b)));
        ++n;
    }
    std::printf("[ measure ] linear flow: max |div u* - (a + b)| = %.3e over %d\n", worst, n);
    ASSERT_GT(n, 100);
    // the lattice's moment sum_j V x_ij^2 |dW/dr| / r against its integral 1 (measured 1.8e-4
    // absolute, 6e-4 of a + b = 0.3): a dropped term or sign is off by 0.1 or more
    EXPECT_LT(worst, 1e-3 * (std::abs(a) + std::abs(b)));
}

// under surface_pressure "half_spacing" the stage also sets each surface particle's Dirichlet
// value, (d0/2) |grad P^n| with the lagged gradient, here hydrostatic: rho0 |g| d0/2
TEST(Prediction, HalfSpacingSurfaceValuesFromTheLaggedGradient) {
    StageScene2 sc(test::tank_scene(kW, kH, kD0), {"method.surface_pressure=\"half_spacing\""});
    sc.geometry();
    predict_velocity<2>(sc.prm, sc.s, sc.ws, kDt);
    ASSERT_EQ(sc.ws.p_surface.size(), sc.size());
    const Real expected = sc.prm.rho0 * 9.81 * 0.5 * kD0;  // 122.6 Pa
    int surface = 0;
    for (std::size_t i = 0; i < sc.size(); ++i) {
        if (sc.ws.surface[i]) {
            EXPECT_NEAR(sc.ws.p_surface[i], expected, 1e-12 * expected) << "particle " << i;
            ++surface;
        } else {
            EXPECT_EQ(sc.ws.p_surface[i], 0.0) << "particle " << i;
        }
    }
    EXPECT_EQ(surface, 40);
}

}  // namespace
}  // namespace isph::prediction_test
