// Long runs (issue 7): still water stays still for 20 s. (The dam break to 10 s is not here: it
// stops at the far wall's run-up jet, t = 0.44 s in scenes/dam_break.json, with the time-step
// collapse diagnosis; see the closing note of issue 7.)
#include <gtest/gtest.h>

#include <cmath>

#include "run_scene.hpp"

namespace isph {
namespace {

// kinetic + potential energy of the fluid, per metre of span [J/m]
double mechanical_energy(const test::Run2& r) {
    const Particles<2>& pa = r.s.particles;
    double e = 0;
    for (std::size_t i = 0; i < pa.size(); ++i)
        if (pa.kind[i] == Kind::Fluid)
            e += pa.m[i] * (0.5 * pa.u[i].squaredNorm() + 9.81 * pa.x[i][1]);
    return e;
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

}  // namespace
}  // namespace isph
