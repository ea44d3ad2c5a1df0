// Stage 7 of the step (sim/step/correction.cpp): u^{n+1} = u* - dt / rho grad P^{n+1}, eqs.
// (2.2) and (2.12). On still water the hydrostatic P = rho g (H - y) and u* = dt g cancel:
// the corrected gradient is exact for a linear P (the walls show it by the mirror rule), so
// u^{n+1} = 0 to round-off; the gradient is kept for the next step's lagged terms.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "stage_scene.hpp"

namespace isph::correction_test {
namespace {

using test::StageScene2;

constexpr Real kW = 1.0, kH = 0.5, kD0 = 0.025, kDt = 2e-3;

// still water after the prediction: P = rho g (H - y) on the fluid, u* = dt g (walls at rest)
void still_water(StageScene2& sc) {
    sc.geometry();
    const Real rg = sc.prm.rho0 * 9.81;
    for (std::size_t i = 0; i < sc.size(); ++i) {
        sc.s.particles.p[i] = sc.fluid(i) ? rg * (kH - sc.x(i)[1]) : 0.0;
        sc.ws.u_star[i] = sc.fluid(i) ? Vec<2>(kDt * sc.prm.g) : Vec<2>::Zero();
    }
}

// whether a particle of kind k is in i's support
bool touches(const StageScene2& sc, std::size_t i, Kind k) {
    const NeighbourList<2>& nb = sc.ws.nbrs;
    for (Index q = nb.begin(static_cast<Index>(i)); q < nb.end(static_cast<Index>(i)); ++q)
        if (sc.s.particles.kind[nb.j[q]] == k) return true;
    return false;
}
bool touches_wall(const StageScene2& sc, std::size_t i) { return touches(sc, i, Kind::Wall); }
bool touches_fluid(const StageScene2& sc, std::size_t i) { return touches(sc, i, Kind::Fluid); }

TEST(Correction, HydrostaticPressureCancelsGravity) {
    StageScene2 sc(test::tank_scene(kW, kH, kD0));
    still_water(sc);
    // where no wall is in the support the lagged gradient is not read: there the kept
    // gradient must be the stage's own (the initial state's is rho0 g already)
    int interior = 0;
    for (std::size_t i = 0; i < sc.size(); ++i)
        if (sc.fluid(i) && !touches_wall(sc, i)) {
            sc.s.grad_p[i].setZero();
            ++interior;
        }
    ASSERT_GT(interior, 300);
    correct_velocity<2>(sc.prm, sc.s, sc.ws, kDt);
    const Real g_dt = 9.81 * kDt;
    const Vec<2> rho_g = sc.prm.rho0 * sc.prm.g;
    Real u_worst = 0, grad_worst = 0;
    for (std::size_t i = 0; i < sc.size(); ++i) {
        if (!sc.fluid(i)) continue;
        u_worst = std::max(u_worst, sc.s.particles.u[i].norm() / g_dt);
        grad_worst = std::max(grad_worst, (sc.s.grad_p[i] - rho_g).norm() / rho_g.norm());
    }
    std::printf("[ measure ] max |u^{n+1}| = %.3e dt |g|, max |grad P - rho g| = %.3e rho |g|\n",
                u_worst, grad_worst);
    // P ~ 5e3 Pa differenced over d0 and multiplied back by B^-1: round-off (measured 9e-16
    // dt |g|); a factor on dt / rho or a sign leaves O(1)
    EXPECT_LT(u_worst, 1e-12);
    // P grows downwards: grad P = rho0 g (g = (0, -9.81)), the same round-off
    EXPECT_LT(grad_worst, 1e-12);
    // the walls are not moved by the correction
    for (std::size_t i = 0; i < sc.size(); ++i)
        if (!sc.fluid(i)) {
            EXPECT_EQ(sc.s.particles.u[i], Vec<2>::Zero()) << "wall " << i;
        }
}

// the mirror rule: each wall's output pressure is the Shepard mean of the mirror values the
// fluid sees, which for the hydrostatic P is its continuation rho g (H - y) into the wall,
// up to the kernel average of y over the fluid beside it
TEST(Correction, WallPressureForOutputContinuesTheHydrostaticPressure) {
    StageScene2 sc(test::tank_scene(kW, kH, kD0));
    still_water(sc);
    correct_velocity<2>(sc.prm, sc.s, sc.ws, kDt);
    const Real rg = sc.prm.rho0 * 9.81;
    Real worst = 0;
    int n = 0;
    for (std::size_t i = 0; i < sc.size(); ++i) {
        // the bed's dummies under the middle of the tank (the side walls' reach the air) that
        // have water in their support (the deepest row, 3.5 d0 down, has none: P = 0 there)
        if (sc.fluid(i) || sc.x(i)[1] > 0 || sc.x(i)[0] < 0.2 || sc.x(i)[0] > 0.8) continue;
        if (!touches_fluid(sc, i)) continue;
        worst = std::max(worst, std::abs(sc.s.particles.p[i] - rg * (kH - sc.x(i)[1])) / (rg * kH));
        ++n;
    }
    std::printf("[ measure ] bed dummies: max |P_w - rho g (H - y_w)| = %.3e rho g H over %d\n",
                worst, n);
    ASSERT_GT(n, 50);
    // each mirror value P_i + rho g . (x_w - x_i) is the exact continuation: round-off only
    EXPECT_LT(worst, 1e-12);
}

// eq. (2.12) as written (method.pressure_gradient "symmetric") is not exact for a linear P,
// but where the support is full the lattice makes it so to the kernel's moment error
TEST(Correction, SymmetricGradientCancelsGravityWhereTheSupportIsFull) {
    StageScene2 sc(test::tank_scene(kW, kH, kD0), {"method.pressure_gradient=\"symmetric\""});
    still_water(sc);
    correct_velocity<2>(sc.prm, sc.s, sc.ws, kDt);
    const Real margin = 3 * sc.prm.kernel.h + kD0;
    Real worst = 0;
    int n = 0;
    for (std::size_t i = 0; i < sc.size(); ++i) {
        if (!sc.fluid(i) || !test::inside_by(sc.x(i), Vec<2>(0, 0), Vec<2>(kW, kH), margin))
            continue;
        worst = std::max(worst, sc.s.particles.u[i].norm() / (9.81 * kDt));
        ++n;
    }
    std::printf("[ measure ] symmetric: max |u^{n+1}| = %.3e dt |g| over %d\n", worst, n);
    ASSERT_GT(n, 100);
    // the summation density and the lattice moment against rho0 and I (both ~1e-4, see
    // ParticleGeometry): a wrong factor on the gradient is O(1)
    EXPECT_LT(worst, 2e-3);
}

}  // namespace
}  // namespace isph::correction_test
