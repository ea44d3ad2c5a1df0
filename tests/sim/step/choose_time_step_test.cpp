// Stage 3 of the step (sim/step/time_step.cpp): choose_time_step's dt is the shortest of
//     CFL cfl h / max|u|,  force min(0.1 sqrt(h / |g|), 0.25 sqrt(h / max|grad P / rho|)),
//     viscous 0.125 h^2 / nu,  time.dt_max,
// each taken over the fluid (walls do not count), shortened to land exactly on the next output
// time; a stable step below time.dt_floor stops the run with the diagnosis. The limits are
// written out here, not taken from time_step.hpp, so that a changed formula fails.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "sim/state/diagnostics.hpp"
#include "stage_scene.hpp"

namespace isph::choose_time_step_test {
namespace {

using test::StageScene2;

// a small column at rest: 20 x 10 particles; the initial state lags grad P = rho0 g
StageScene2 column(const std::vector<std::string>& overrides = {}) {
    return StageScene2(test::tank_scene(0.5, 0.25, 0.025), overrides);
}

std::size_t first_of(const StageScene2& sc, Kind k) {
    std::size_t i = 0;
    while (sc.s.particles.kind[i] != k) ++i;
    return i;
}

// the gravity limit, 0.1 sqrt(h / |g|)
Real gravity_limit(const StageScene2& sc) { return 0.1 * std::sqrt(sc.prm.kernel.h / 9.81); }

TEST(ChooseTimeStep, AtRestGravityLimits) {
    StageScene2 sc = column();
    // hydrostatic grad P / rho = |g| gives 0.25 sqrt(h / g), looser than gravity's 0.1
    const StepTime st = choose_time_step<2>(sc.prm, sc.s, 10.0);
    EXPECT_DOUBLE_EQ(st.dt, gravity_limit(sc));
    EXPECT_EQ(st.t_new, sc.s.time + st.dt);
}

TEST(ChooseTimeStep, CflLimitsAtTheFastestFluidParticle) {
    StageScene2 sc = column();
    const Real h = sc.prm.kernel.h;
    // |u| = 5 m/s at one fluid particle: cfl h / 5 = 1.3e-3 s < 5.8e-3 s (gravity)
    sc.s.particles.u[first_of(sc, Kind::Fluid) + 7] = Vec<2>(3.0, -4.0);
    // a wall at 100 m/s (a paddle's velocity is the wall's own) does not shorten the step
    sc.s.particles.u[first_of(sc, Kind::Wall)] = Vec<2>(100.0, 0.0);
    const StepTime st = choose_time_step<2>(sc.prm, sc.s, 10.0);
    EXPECT_DOUBLE_EQ(st.dt, 0.2 * h / 5.0);
}

TEST(ChooseTimeStep, PressureAccelerationLimitsInAnImpact) {
    StageScene2 sc = column();
    const Real h = sc.prm.kernel.h;
    // |grad P / rho| = 1e4 m/s^2 at one fluid particle (a jet hitting a wall): 0.25 sqrt(h / a)
    // = 4.5e-4 s; the walls' gradient is not theirs (zero in the step), so theirs is left out
    const std::size_t i = first_of(sc, Kind::Fluid) + 3;
    sc.s.grad_p[i] = Vec<2>(0.0, 1e4 * sc.prm.rho0);
    sc.s.grad_p[first_of(sc, Kind::Wall)] = Vec<2>(1e9, 0.0);
    const StepTime st = choose_time_step<2>(sc.prm, sc.s, 10.0);
    EXPECT_DOUBLE_EQ(st.dt, 0.25 * std::sqrt(h / 1e4));
}

TEST(ChooseTimeStep, ViscousLimitForAViscousFluid) {
    StageScene2 sc = column({"physics.nu=0.5"});
    const Real h = sc.prm.kernel.h;
    // 0.125 h^2 / nu = 2.6e-4 s
    EXPECT_DOUBLE_EQ(choose_time_step<2>(sc.prm, sc.s, 10.0).dt, 0.125 * h * h / 0.5);
}

TEST(ChooseTimeStep, DtMaxCapsTheStep) {
    StageScene2 sc = column({"time.dt_max=1e-4"});
    EXPECT_DOUBLE_EQ(choose_time_step<2>(sc.prm, sc.s, 10.0).dt, 1e-4);
}

TEST(ChooseTimeStep, TheShortestLimitWins) {
    StageScene2 sc = column({"physics.nu=0.01"});
    const Real h = sc.prm.kernel.h;
    sc.s.particles.u[first_of(sc, Kind::Fluid)] = Vec<2>(0.0, 2.0);
    const std::size_t i = first_of(sc, Kind::Fluid) + 11;
    sc.s.grad_p[i] = Vec<2>(300.0 * sc.prm.rho0, 0.0);
    const Real cfl = 0.2 * h / 2.0;                                               // 3.25e-3
    const Real force = std::min(gravity_limit(sc), 0.25 * std::sqrt(h / 300.0));  // 2.6e-3
    const Real viscous = 0.125 * h * h / 0.01;                                    // 1.3e-2
    const Real expected = std::min({cfl, force, viscous, 1.0});
    ASSERT_EQ(expected, force);  // the pressure limit, just below the CFL one
    EXPECT_DOUBLE_EQ(choose_time_step<2>(sc.prm, sc.s, 10.0).dt, expected);
}

// the run lands on the output time t_next: the last step is the rest; a rest between one and
// two steps is split evenly (no sliver of a step); t_new is t_next itself, not t + dt
TEST(ChooseTimeStep, LandsExactlyOnTheNextOutputTime) {
    StageScene2 sc = column();
    const Real dt = gravity_limit(sc);
    sc.s.time = 0.5;
    {
        const StepTime st = choose_time_step<2>(sc.prm, sc.s, 0.5 + 0.6 * dt);
        EXPECT_EQ(st.dt, (0.5 + 0.6 * dt) - 0.5);
        EXPECT_EQ(st.t_new, 0.5 + 0.6 * dt);
    }
    {
        const Real t_next = 0.5 + 1.5 * dt;
        const StepTime st = choose_time_step<2>(sc.prm, sc.s, t_next);
        EXPECT_EQ(st.dt, 0.5 * (t_next - 0.5));
    }
    {
        const StepTime st = choose_time_step<2>(sc.prm, sc.s, 0.5 + 2.5 * dt);
        EXPECT_DOUBLE_EQ(st.dt, dt);
    }
}

// t + (t_next - t) is not t_next in floating point for t = 0.03, t_next = 0.3 (the rest is
// rounded): the step still ends on t_next itself, bit for bit, so that the output lands there
TEST(ChooseTimeStep, TNewIsTNextEvenWhereTPlusDtRoundsOff) {
    StageScene2 sc = column({"time.dt=0.5"});  // a fixed step longer than the rest
    const Real t = 0.03, t_next = 0.3;
    ASSERT_NE(t + (t_next - t), t_next);
    sc.s.time = t;
    const StepTime st = choose_time_step<2>(sc.prm, sc.s, t_next);
    EXPECT_EQ(st.dt, t_next - t);
    EXPECT_EQ(st.t_new, t_next);
}

// time.dt replaces the adaptive step, however long (too long a step blows up and is diagnosed)
TEST(ChooseTimeStep, FixedStepIgnoresTheLimits) {
    StageScene2 sc = column({"time.dt=0.02"});
    sc.s.particles.u[first_of(sc, Kind::Fluid)] = Vec<2>(5.0, 0.0);  // CFL 1.3e-3 s
    const StepTime st = choose_time_step<2>(sc.prm, sc.s, 10.0);
    EXPECT_EQ(st.dt, 0.02);
    EXPECT_EQ(st.t_new, 0.02);
}

// the stable step below time.dt_floor is a blow-up: SimulationDiverged names the collapse, the
// limit and the fastest particle; at the floor's other side the step goes on
TEST(ChooseTimeStep, StepBelowTheFloorIsACollapse) {
    StageScene2 sc = column();
    const Real h = sc.prm.kernel.h;
    const std::size_t fast = first_of(sc, Kind::Fluid) + 5;
    sc.s.particles.u[fast] = Vec<2>(0.0, 50.0);
    const Real dt = 0.2 * h / 50.0;
    sc.prm.dt_floor = 0.99 * dt;
    EXPECT_DOUBLE_EQ(choose_time_step<2>(sc.prm, sc.s, 10.0).dt, dt);
    sc.prm.dt_floor = 1.01 * dt;
    sc.s.step = 17;
    try {
        choose_time_step<2>(sc.prm, sc.s, 10.0);
        FAIL() << "a stable step below time.dt_floor did not throw";
    } catch (const SimulationDiverged& e) {
        const std::string msg = e.what();
        EXPECT_NE(msg.find("time step collapsed at step 17"), std::string::npos) << msg;
        EXPECT_NE(msg.find("max |u| = 50 m/s"), std::string::npos) << msg;
        EXPECT_NE(msg.find("particle " + std::to_string(fast) + " "), std::string::npos) << msg;
    }
}

}  // namespace
}  // namespace isph::choose_time_step_test
