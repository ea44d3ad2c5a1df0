// Hydrostatic tank (reference/analytic_tests.md section 1): depth H = 1 m, d0 = H/40, 2 s.
// Acceptance: L2 error of p against rho g (H - y) <= 2% of rho g H; max speed <= 0.1% of
// sqrt(g H); closest pair >= 0.5 d0; no particle leaves the tank; particle count conserved.
#include <gtest/gtest.h>

#include <cmath>

#include "run_scene.hpp"
#include "sim/state/diagnostics.hpp"

namespace isph::still_water_test {
namespace {

struct StillWaterCheck {
    double p_l2 = 0, u_max = 0, x_min = 1e9, x_max = -1e9, y_min = 1e9;
    std::size_t fluid = 0;
};

StillWaterCheck measure(const test::Run2& r) {
    StillWaterCheck c;
    const double H = 1.0, rg = r.prm.rho0 * 9.81;
    double e2 = 0;
    const Particles<2>& pa = r.s.particles;
    for (std::size_t i = 0; i < pa.size(); ++i) {
        if (pa.kind[i] != Kind::Fluid) continue;
        ++c.fluid;
        e2 += std::pow(pa.p[i] - rg * (H - pa.x[i][1]), 2);
        c.u_max = std::max(c.u_max, pa.u[i].norm());
        c.x_min = std::min(c.x_min, pa.x[i][0]);
        c.x_max = std::max(c.x_max, pa.x[i][0]);
        c.y_min = std::min(c.y_min, pa.x[i][1]);
    }
    c.p_l2 = std::sqrt(e2 / c.fluid) / (rg * H);
    return c;
}

TEST(StillWater, StabilisedStaysHydrostaticForTwoSeconds) {
    test::Run2 r("still_water.json");
    const std::size_t n0 = r.s.particles.size();
    for (double t = 0.25; t <= 2.0 + 1e-12; t += 0.25) {
        r.run_to(t);
        const StillWaterCheck c = measure(r);
        // the error floor is the d0/2 offset of the P = 0 layer: 1/80 = 1.25% of rho g H
        EXPECT_LE(c.p_l2, 0.02) << "t = " << t;
        EXPECT_LE(c.u_max, 1e-3 * std::sqrt(9.81 * 1.0)) << "t = " << t;
        EXPECT_GE(c.x_min, 0.0);
        EXPECT_LE(c.x_max, 2.0);
        EXPECT_GE(c.y_min, 0.0);
    }
    EXPECT_GE(r.closest_pair, 0.5 * r.prm.d0);
    EXPECT_EQ(r.s.particles.size(), n0);
    EXPECT_EQ(measure(r).fluid, 80u * 40u);
}

// method.surface_pressure = "half_spacing": each surface particle holds the pressure half a
// spacing below the P = 0 surface it stands for, so the offset floor above is gone.
TEST(StillWater, HalfSpacingSurfacePressureRemovesTheOffset) {
    test::Run2 r("still_water.json", {"method.surface_pressure=\"half_spacing\""});
    double worst = 0;
    for (double t = 0.25; t <= 2.0 + 1e-12; t += 0.25) {
        r.run_to(t);
        const StillWaterCheck c = measure(r);
        worst = std::max(worst, c.p_l2);
        EXPECT_LE(c.u_max, 1e-3 * std::sqrt(9.81 * 1.0)) << "t = " << t;
    }
    std::printf("[ measure ] worst L2 %.3e of rho g H, max speed %.3e m/s\n", worst,
                measure(r).u_max);
    EXPECT_LE(worst, 0.002);
    EXPECT_GE(r.closest_pair, 0.5 * r.prm.d0);
}

// The same tank started out of equilibrium (P = 0 everywhere, no hydrostatic start): the
// pressure must build up to hydrostatic and the transient must die out.
TEST(StillWater, SettlesFromZeroPressure) {
    test::Run2 r("still_water.json");
    for (std::size_t i = 0; i < r.s.particles.size(); ++i) r.s.particles.p[i] = 0;
    std::fill(r.s.grad_p.begin(), r.s.grad_p.end(), Vec<2>::Zero());
    r.run_to(1.0);
    const StillWaterCheck c = measure(r);
    EXPECT_LE(c.p_l2, 0.02);
    EXPECT_LE(c.u_max, 1e-2 * std::sqrt(9.81));
    EXPECT_GE(r.closest_pair, 0.5 * r.prm.d0);
}

// The paper's method as written (dummies as PPE unknowns, eq. (2.12), density threshold, no
// shifting) is not stable on this case: the measured failure the stabilisations are for.
TEST(StillWater, PaperPresetIsNotStable) {
    test::Run2 r("still_water.json", {"method.preset=paper"});
    // either the run is stopped by the divergence check (a particle thrown out of the tank) or
    // it survives with a violent flow and clumped particles
    try {
        r.run_to(0.3);
    } catch (const SimulationDiverged& e) {
        SUCCEED() << "diverged: " << e.what();
        return;
    }
    const StillWaterCheck c = measure(r);
    EXPECT_GT(c.u_max, 0.05 * std::sqrt(9.81));  // >50x the still-water bound
    EXPECT_LT(r.closest_pair, 0.1 * r.prm.d0);   // clumping
}

}  // namespace
}  // namespace isph::still_water_test
