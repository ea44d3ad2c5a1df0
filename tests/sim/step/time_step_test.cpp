// The adaptive time step (step/time_step.hpp): each limit against its formula,
//     CFL cfl h / max|u|, gravity 0.1 sqrt(h / |g|), pressure 0.25 sqrt(h / max|grad P / rho|),
//     viscous 0.125 h^2 / nu, and dt_max,
// the step taken as their minimum, and the run landing exactly on each output time without a
// sliver of a step (the rest split in halves when it is less than two steps).
#include "sim/step/time_step.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "sim/scene/scene_builder.hpp"
#include "sim/scene/scene_loader.hpp"
#include "sim/step/isph_step.hpp"

namespace isph::time_step_test {
namespace {

constexpr Real kInf = std::numeric_limits<Real>::infinity();

Params<2> step_params() {
    Params<2> prm;
    prm.d0 = 0.01;
    prm.kernel = QuinticKernel<2>{0.013};
    prm.cfl = 0.2;
    prm.g = Vec<2>(0.0, -9.81);
    prm.nu = 1e-6;
    prm.dt_max = 1.0;
    return prm;
}

// the formulas themselves, to round-off (each is one expression of h, u, g, a, nu)
TEST(TimeStep, EachLimitIsItsFormula) {
    Params<2> prm = step_params();
    const Real h = 0.013, u = 2.0, a = 50.0;
    DtLimits l = dt_limits(prm, u, a);
    EXPECT_NEAR(l.cfl, 0.2 * h / u, 1e-15);
    // here gravity binds: 0.1 sqrt(h / g) = 3.6e-3 s < 0.25 sqrt(h / a) = 4.0e-3 s
    EXPECT_NEAR(l.force, 0.1 * std::sqrt(h / 9.81), 1e-15);
    EXPECT_NEAR(l.viscous, 0.125 * h * h / 1e-6, 1e-12);
    // a particle moves at most cfl h in a CFL step
    EXPECT_NEAR(u * l.cfl, prm.cfl * h, 1e-15);
    // an impact (a = 1e4 m/s^2): the pressure acceleration binds
    l = dt_limits(prm, u, 1e4);
    EXPECT_NEAR(l.force, 0.25 * std::sqrt(h / 1e4), 1e-15);
    // a tilted gravity counts by its magnitude
    prm.g = Vec<2>(3.0, -4.0);
    EXPECT_NEAR(dt_limits(prm, u, 0.0).force, 0.1 * std::sqrt(h / 5.0), 1e-15);
    // cfl is a parameter, not a constant
    prm.cfl = 0.4;
    EXPECT_NEAR(dt_limits(prm, u, a).cfl, 0.4 * h / u, 1e-15);
    // a viscous fluid (nu = 1 m^2/s): 2.1e-5 s
    prm.nu = 1.0;
    EXPECT_NEAR(dt_limits(prm, u, a).viscous, 0.125 * h * h, 1e-18);
}

// nothing moving, no gravity, no viscosity: no limit from any (infinite), and dt_max binds
TEST(TimeStep, AbsentLimitsAreInfiniteAndDtMaxBinds) {
    Params<2> prm = step_params();
    prm.g.setZero();
    prm.nu = 0;
    const DtLimits l = dt_limits(prm, 0.0, 0.0);
    EXPECT_EQ(l.cfl, kInf);
    EXPECT_EQ(l.force, kInf);
    EXPECT_EQ(l.viscous, kInf);
    prm.dt_max = 0.02;
    EXPECT_EQ(stable_dt(prm, 0.0, 0.0), 0.02);
}

// the stable step is the smallest of the limits, whichever that is
TEST(TimeStep, StableStepIsTheSmallestLimit) {
    Params<2> prm = step_params();
    const Real h = 0.013;
    EXPECT_NEAR(stable_dt(prm, 2.0, 50.0), 0.2 * h / 2.0, 1e-15);              // CFL (1.3e-3 s)
    EXPECT_NEAR(stable_dt(prm, 0.1, 50.0), 0.1 * std::sqrt(h / 9.81), 1e-15);  // gravity
    EXPECT_NEAR(stable_dt(prm, 0.1, 1e5), 0.25 * std::sqrt(h / 1e5), 1e-15);   // pressure
    prm.nu = 1.0;
    EXPECT_NEAR(stable_dt(prm, 0.1, 50.0), 0.125 * h * h, 1e-18);  // viscous
    prm.nu = 1e-6;
    prm.dt_max = 1e-4;
    EXPECT_EQ(stable_dt(prm, 0.1, 50.0), 1e-4);
}

// land_on: a whole step when it fits, the whole rest when it is at most a step (to 1e-9, so a
// rest of one step plus round-off is not two half steps), half the rest when it is less than two
TEST(TimeStep, LandOnSplitsTheLastTwoStepsEvenly) {
    EXPECT_EQ(land_on(0.0, 0.3, 1.0), 0.3);
    EXPECT_EQ(land_on(0.6, 0.3, 1.0), 0.5 * (1.0 - 0.6));    // 0.4 < 0.6: two steps of 0.2
    EXPECT_EQ(land_on(0.46, 0.3, 1.0), 0.5 * (1.0 - 0.46));  // 1.8 steps: two of 0.9, not 1 + 0.8
    EXPECT_EQ(land_on(0.8, 0.3, 1.0), 1.0 - 0.8);
    EXPECT_EQ(land_on(0.7, 0.3, 1.0), 1.0 - 0.7);          // exactly a step
    EXPECT_EQ(land_on(0.0, 0.5 * (1 - 1e-10), 0.5), 0.5);  // a step within 1e-9: one step
    EXPECT_EQ(land_on(0.0, 0.5 * (1 - 1e-8), 0.5), 0.25);  // beyond it: two halves
}

// stepping through ten output intervals: the steps of each add up to it (to round-off, which the
// step then snaps away, as advance() does), no step is longer than the stable one, and none is
// shorter than half of it (the interval is longer than a step here)
TEST(TimeStep, SteppingLandsOnEveryOutputTimeWithoutASliver) {
    for (const Real dt_stable : {0.03, 0.0333, 0.05, 0.07, 0.099}) {
        Real t = 0;
        for (int k = 1; k <= 10; ++k) {
            const Real t_next = 0.1 * k;
            int steps = 0;
            Real sum = 0;
            while (t < t_next) {
                const Real dt = land_on(t, dt_stable, t_next);
                sum += dt;
                ASSERT_LE(dt, dt_stable * (1 + 1e-9));
                ASSERT_GE(dt, 0.5 * dt_stable * (1 - 1e-9))
                    << "dt_stable " << dt_stable << " k " << k;
                t = t_next - (t + dt) < 1e-12 * t_next ? t_next : t + dt;  // as advance() snaps
                ASSERT_LT(++steps, 10);
            }
            EXPECT_EQ(t, t_next);
            EXPECT_NEAR(sum, 0.1, 1e-14);
            // fewest steps that fit: ceil(interval / dt_stable)
            EXPECT_EQ(steps, static_cast<int>(std::ceil(0.1 / dt_stable - 1e-9)));
        }
    }
}

// advance() itself: a small moving block of water takes steps within the limits and lands on
// the output time exactly (bit for bit: the driver's loop `while (t < t_out)` relies on it)
TEST(TimeStep, AdvanceLandsOnTheOutputTimeExactly) {
    const SceneSpec spec = parse_scene_text(R"({"dimension": 2, "d0": 0.01,
      "domain": {"min": [-0.1, -0.1], "max": [0.3, 0.3]},
      "fluid": [{"box": {"min": [0, 0], "max": [0.06, 0.06]}, "velocity": [0.5, 0]}],
      "walls": [{"type": "tank", "min": [0, 0], "max": [0.2, 0.2]}],
      "time": {"end": 0.01, "output_interval": 0.01}})",
                                            "time_step_test.json", {});
    Params<2> prm = make_params<2>(spec);
    SimState<2> s = make_initial_state<2>(spec, prm);
    StepWorkspace<2> ws;
    initialise<2>(prm, s, ws);
    const Real t_next = 0.01;
    int steps = 0;
    Real sum = 0;
    while (s.time < t_next) {
        Real u_max = 0;
        for (std::size_t i = 0; i < s.particles.size(); ++i)
            if (s.particles.kind[i] != Kind::Wall) u_max = std::max(u_max, s.particles.u[i].norm());
        // never longer than the CFL limit (5.2e-3 s at 0.5 m/s) or gravity's (3.6e-3 s)
        const Real bound =
            std::min(prm.cfl * prm.kernel.h / u_max, 0.1 * std::sqrt(prm.kernel.h / 9.81));
        const StepReport r = advance<2>(prm, s, ws, t_next);
        EXPECT_LE(r.dt, bound * (1 + 1e-12));
        sum += r.dt;
        ASSERT_LT(++steps, 20);
    }
    EXPECT_EQ(s.time, t_next);
    EXPECT_NEAR(sum, t_next, 1e-15);  // the particles moved over the whole interval, no more
    EXPECT_GE(steps, 3);              // 0.01 s over <= 3.6e-3 s steps
}

}  // namespace
}  // namespace isph::time_step_test
