// The mirror wall-pressure rule (boundaries/wall_pressure.hpp): a wall dummy w seen from fluid
// particle i holds P_w = P_i + dP with
//     dP = rho_i / dt (u*_i - u_w) . n (d . n) + grad P_i . (d - (d . n) n),   d = x_w - x_i.
// In still water (u* = g dt, grad P = rho g) this is P_i + rho g . (x_w - x_i) exactly, for
// any offset and any wall normal: the hydrostatic pressure at the dummy, whichever fluid particle
// looks at it; its normal part is the projection's Neumann condition, so that the corrected
// velocity's normal part is the wall's; and the corrected gradient beside such a wall is the
// hydrostatic gradient to round-off.
#include "sim/boundaries/wall_pressure.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "sim/core/neighbour_grid.hpp"
#include "sim/core/sph_operators.hpp"

namespace isph::wall_pressure_test {
namespace {

constexpr Real kRho = 1000, kDt = 2e-3, kD0 = 0.01;

// still water against a flat bed (n up), a side wall (n along x), a 45 degree beach and a tilted
// normal: for every offset of the dummy below and beside the particle dP = rho g . d, to
// round-off (relative 1e-12 of the terms rho g d0 ~ 100 Pa)
TEST(WallPressure, MirrorValueIsHydrostaticInStillWaterForAnyNormal) {
    const Vec<2> g(0.0, -9.81);
    const Vec<2> u_star = kDt * g, u_w = Vec<2>::Zero(), grad_p = kRho * g;
    const Real s = std::sqrt(0.5);
    for (const Vec<2>& n : {Vec<2>(0, 1), Vec<2>(1, 0), Vec<2>(-s, s), Vec<2>(0.6, 0.8)}) {
        const Vec<2> x_i(0.3, 0.2);
        for (int a = -3; a <= 3; ++a)
            for (int b = -4; b <= 0; ++b) {
                const Vec<2> x_w = x_i + Vec<2>((a + 0.3) * kD0, (b - 0.5) * kD0);
                const Real dP =
                    mirror_pressure_jump<2>(x_i, x_w, n, u_star, u_w, grad_p, kRho, kDt);
                ASSERT_NEAR(dP, kRho * g.dot(x_w - x_i), 1e-12 * kRho * 9.81 * 5 * kD0)
                    << "n (" << n.transpose() << ") offset " << a << ", " << b;
            }
    }
    // 3D, a bed and a wall of a tank: the same
    const Vec<3> g3(0, -9.81, 0), x_i(0.1, 0.2, 0.3);
    for (const Vec<3>& n : {Vec<3>(0, 1, 0), Vec<3>(0, 0, -1)}) {
        const Vec<3> x_w = x_i + Vec<3>(0.7 * kD0, -1.5 * kD0, 0.4 * kD0);
        const Real dP =
            mirror_pressure_jump<3>(x_i, x_w, n, kDt * g3, Vec<3>::Zero(), kRho * g3, kRho, kDt);
        EXPECT_NEAR(dP, kRho * g3.dot(x_w - x_i), 1e-12 * 100);
    }
}

// the hydrostatic value at the dummy, whoever sees it: P_i + dP is rho g (H - y_w) from every
// fluid particle of a column, the deep ones and the shallow ones
TEST(WallPressure, EveryFluidParticleGivesTheDummyTheSameHydrostaticValue) {
    const Vec<2> g(0.0, -9.81), n(0, 1);
    const Real H = 0.2;
    const Vec<2> x_w(0.105, -0.015);
    for (int a = 7; a <= 13; ++a)
        for (int b = 0; b < 4; ++b) {
            const Vec<2> x_i((a + 0.5) * kD0, (b + 0.5) * kD0);
            const Real P_i = kRho * 9.81 * (H - x_i[1]);
            const Real P_w = P_i + mirror_pressure_jump<2>(x_i, x_w, n, kDt * g, Vec<2>::Zero(),
                                                           kRho * g, kRho, kDt);
            ASSERT_NEAR(P_w, kRho * 9.81 * (H - x_w[1]), 1e-9);
        }
}

// the Neumann term: the pair's normal pressure gradient (P_w - P_i) / (d . n) is
// rho / dt (u* - u_w) . n, so that u^{n+1} = u* - dt / rho grad P leaves the fluid with the
// wall's normal velocity. A particle moving into the wall sees a higher wall pressure (the wall
// pushes); one moving away a lower one; the tangential velocity does not enter
TEST(WallPressure, NeumannTermGivesTheFluidTheWallsNormalVelocity) {
    const Vec<2> n(0, 1), x_i(0.2, 0.005), x_w(0.2, -0.005);
    const Real dn = (x_w - x_i).dot(n);  // -d0: the wall is behind the particle
    for (const Vec<2>& u_w : {Vec<2>(0, 0), Vec<2>(0.3, 0.1)}) {  // still; a moving piston
        for (const Real un : {-0.4, -0.05, 0.2}) {
            const Vec<2> u_star(0.7, un);
            const Real dP =
                mirror_pressure_jump<2>(x_i, x_w, n, u_star, u_w, Vec<2>::Zero(), kRho, kDt);
            EXPECT_NEAR(dP, kRho / kDt * (un - u_w[1]) * dn, 1e-9);
            // the correction along n with the pair's gradient dP / dn
            const Real u_new = u_star.dot(n) - kDt / kRho * dP / dn;
            EXPECT_NEAR(u_new, u_w.dot(n), 1e-12);
            if (un < u_w[1]) {
                EXPECT_GT(dP, 0.0);  // approaching: pushed back
            } else {
                EXPECT_LT(dP, 0.0);
            }
            // the tangential velocity is free (slip): it changes nothing
            const Real dP_t = mirror_pressure_jump<2>(x_i, x_w, n, Vec<2>(-3.0, un), u_w,
                                                      Vec<2>::Zero(), kRho, kDt);
            EXPECT_NEAR(dP_t, dP, 1e-9);
        }
    }
}

// the tangential part follows the lagged gradient; the normal part does not use it; a 3D edge
// or corner dummy takes the lagged gradient alone (no Neumann term)
TEST(WallPressure, TangentialPartFollowsTheLaggedGradientAndEdgesTakeItAlone) {
    const Vec<2> n(0, 1), x_i(0.2, 0.005), G(3000.0, -7000.0), u(0.1, 0.2);
    // along the wall: G . d
    EXPECT_NEAR(mirror_pressure_jump<2>(x_i, x_i + Vec<2>(0.02, 0), n, u, u, G, kRho, kDt), 60.0,
                1e-9);
    // straight behind it, u* = u_w: nothing from G
    EXPECT_NEAR(mirror_pressure_jump<2>(x_i, x_i + Vec<2>(0, -0.02), n, u, u, G, kRho, kDt), 0.0,
                1e-9);
    // edge: G . d whatever u* (here approaching fast)
    const Vec<3> n3(0, 1, 0), xi3(0.1, 0.005, 0.1), d3(0.01, -0.01, -0.01), G3(100, -9810, 50);
    EXPECT_NEAR(mirror_pressure_jump<3>(xi3, xi3 + d3, n3, Vec<3>(0, -5, 0), Vec<3>::Zero(), G3,
                                        kRho, kDt, /*edge=*/true),
                G3.dot(d3), 1e-9);
}

// the corrected gradient L_i sum_j V (P_j - P_i) grad W_ij of a particle beside a bed whose
// dummies hold their mirror values: the hydrostatic rho g exactly (relative 1e-9, round-off of
// sums of ~100 terms of 1e4 Pa/m), with the moment over every neighbour (walls in, the
// correction step) and over the fluid alone (walls out, the lagged gradient's fluid side)
TEST(WallPressure, CorrectedGradientBesideAMirrorBedIsHydrostatic) {
    const QuinticKernel<2> k{1.3 * kD0};
    const Real V = kD0 * kD0, H = 0.12;
    const Vec<2> g(0.0, -9.81);
    std::vector<Vec<2>> x;
    std::vector<bool> wall;
    for (int a = 0; a < 24; ++a) {
        for (int b = 0; b < 12; ++b) {
            x.emplace_back((a + 0.5) * kD0, (b + 0.5) * kD0);
            wall.push_back(false);
        }
        for (int b = 0; b < 4; ++b) {
            x.emplace_back((a + 0.5) * kD0, -(b + 0.5) * kD0);
            wall.push_back(true);
        }
    }
    CellGrid<2> grid;
    NeighbourList<2> nb;
    build_neighbours<2>(x, k, grid, nb);
    auto P = [&](const Vec<2>& p) { return kRho * 9.81 * (H - p[1]); };
    for (const Real y : {0.005, 0.015, 0.035}) {  // first, second and fourth row above the bed
        Index i = 0;
        for (Index j = 0; j < static_cast<Index>(x.size()); ++j)
            if ((x[j] - Vec<2>(0.125, y)).norm() < 1e-9) i = j;
        ASSERT_FALSE(wall[i]);
        auto seen = [&](Index j, Index) {
            return wall[j] ? P(x[i]) + mirror_pressure_jump<2>(x[i], x[j], Vec<2>(0, 1), kDt * g,
                                                               Vec<2>::Zero(), kRho * g, kRho, kDt)
                           : P(x[j]);
        };
        const Mat<2> L = sph::gradient_correction<2>(sph::kernel_moment<2>(i, nb, V));
        const Vec<2> grad = sph::pressure_gradient_corrected<2>(i, nb, V, L, P(x[i]), seen);
        EXPECT_NEAR(grad[0], 0.0, 1e-9 * kRho * 9.81) << "y " << y;
        EXPECT_NEAR(grad[1], -kRho * 9.81, 1e-9 * kRho * 9.81) << "y " << y;
        // the fluid side alone: walls out of both the sum and the moment
        Mat<2> B = Mat<2>::Zero();
        Vec<2> s = Vec<2>::Zero();
        for (Index kk = nb.begin(i); kk < nb.end(i); ++kk) {
            if (wall[nb.j[kk]]) continue;
            const Pair<2> q = nb.pair(i, kk);
            sph::add_kernel_moment_pair<2>(B, q, V);
            s += ((P(x[nb.j[kk]]) - P(x[i])) * q.dW_r) * q.r_ij;
        }
        const Vec<2> fluid_side = sph::gradient_correction<2>(B) * (V * s);
        EXPECT_NEAR(fluid_side[1], -kRho * 9.81, 1e-9 * kRho * 9.81) << "y " << y;
    }
}

}  // namespace
}  // namespace isph::wall_pressure_test
