// Long runs (issue 7): still water stays still for 20 s, and the dam break runs to 10 s through
// its wall impacts and settles. (Before particle collisions and the wall-pressure floor it
// stopped at the far wall's run-up jet, t = 0.44 s; see bench/README.md, issue 7.)
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "run_scene.hpp"
#include "sim/state/probes.hpp"

namespace isph::long_run_test {
namespace {

// kinetic + potential energy of the fluid, per metre of span [J/m] (the energy probes)
double mechanical_energy(const test::Run2& r) {
    return kinetic_energy<2>(r.s.particles) + potential_energy<2>(r.s.particles, r.prm.g);
}

double max_fluid_speed(const test::Run2& r) {
    double u = 0;
    for (std::size_t i = 0; i < r.s.particles.size(); ++i)
        if (r.s.particles.kind[i] == Kind::Fluid) u = std::max(u, r.s.particles.u[i].norm());
    return u;
}

TEST(LongRun, StillWaterStaysStillForTwentySeconds) {
    test::Run2 r("still_water.json");  // H = 1 m, d0 = H/40
    const std::size_t n0 = r.s.particles.size();
    const double e0 = mechanical_energy(r);
    for (double t = 1.0; t <= 20.0 + 1e-12; t += 1.0) {
        r.run_to(t);
        // the core issue's still-water bound: max speed <= 0.1% of sqrt(g H)
        ASSERT_LE(max_fluid_speed(r), 1e-3 * std::sqrt(9.81 * 1.0)) << "t = " << t;
        // and the water does not sink or rise: energy within 0.1% of rho g H^2/2 W
        ASSERT_NEAR(mechanical_energy(r), e0, 1e-3 * 1000.0 * 9.81 * 0.5 * 2.0) << "t = " << t;
    }
    EXPECT_EQ(r.s.particles.size(), n0);
    EXPECT_GE(r.closest_pair, 0.5 * r.prm.d0);
}

// scenes/dam_break.json at d0 = a/20 (800 fluid particles; a/40 is bench/long_runs.sh): the
// front hits the far wall at t ~ 0.4 s, runs up it, falls back and sloshes to rest
TEST(LongRun, DamBreakRunsTenSecondsAndSettles) {
    test::Run2 r("dam_break.json", {"d0=0.01"});
    const std::size_t n0 = r.s.particles.size();
    const double a = 0.2, H = 0.4, L = 1.0, rho = 1000.0, g = 9.81;
    const double e0 = mechanical_energy(r);
    // at rest the water is a layer of depth a H / L; its energy is m g (depth / 2)
    const double depth = a * H / L, e_rest = rho * a * H * g * 0.5 * depth;
    const double available = e0 - e_rest;
    double e_max = e0;
    for (int k = 1; k <= 100; ++k) {
        const double t = 0.1 * k;
        r.run_to(t);
        const double e = mechanical_energy(r);
        e_max = std::max(e_max, e);
        // viscosity and impacts only take energy out: it never grows by 1% of what is available
        ASSERT_LE(e, e0 + 0.01 * available) << "t = " << t;
        // and no particle gets behind a wall (centres stay inside the tank's inner box)
        const Particles<2>& pa = r.s.particles;
        for (std::size_t i = 0; i < pa.size(); ++i) {
            if (pa.kind[i] != Kind::Fluid) continue;
            ASSERT_TRUE(pa.x[i][0] > 0.0 && pa.x[i][0] < L && pa.x[i][1] > 0.0)
                << "fluid particle " << i << " at (" << pa.x[i][0] << ", " << pa.x[i][1]
                << ") m, t = " << t;
        }
    }
    EXPECT_EQ(r.s.particles.size(), n0);
    // settled: the energy left above rest is a few per cent of what the collapse released
    // (measured 1.9% at d0 = a/20), and the volume is kept: a compressed layer sits below e_rest
    // (measured with alpha = 0 on the 0.4 m golden dam break: 24% compressed at 6 s, 9% of the
    // available energy below e_rest; the scene's alpha = 0.05 keeps it)
    const double e10 = mechanical_energy(r);
    EXPECT_LT(e10 - e_rest, 0.05 * available);
    EXPECT_GT(e10 - e_rest, -0.02 * available);
    std::printf(
        "dam break a/20 to 10 s: E_max - E0 = %.2e of available, E(10) - E_rest = %.2e, "
        "closest pair %.3f d0, %lld PPE iterations\n",
        (e_max - e0) / available, (e10 - e_rest) / available, r.closest_pair / r.prm.d0,
        r.ppe_iterations);
}

}  // namespace
}  // namespace isph::long_run_test
