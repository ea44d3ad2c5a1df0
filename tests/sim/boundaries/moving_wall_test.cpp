// The moving walls (sim/boundaries/moving_wall.cpp), on the piston paddle of section 3.1: over
// a step from t to t_new the paddle's particles move with the mean velocity (X(t_new) - X(t)) /
// dt, and they are placed at x0 + X(t) e exactly. X is checked against Goring's exact
// integral (SolitaryWave::exact_displacement), not against the tabulated trajectory the code
// reads, so that a changed formula fails.
#include "sim/boundaries/moving_wall.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "step/stage_scene.hpp"

namespace isph::moving_wall_test {
namespace {

using test::StageScene2;

// a short flume: 0.3 m of water, the paddle (walls[0]) at x in [-0.1, 0], then the tank;
// fluid first, then the paddle's particles, then the tank's
std::string flume() {
    return R"({"dimension": 2, "d0": 0.02,
      "domain": {"min": [-0.3, -0.2], "max": [1.7, 1.0]},
      "fluid": [{"box": {"min": [0, 0], "max": [1.5, 0.3]}}],
      "walls": [{"type": "box", "min": [-0.1, 0.0], "max": [0.0, 0.45], "motion": "wave_paddle"},
                {"type": "tank", "min": [-0.1, 0.0], "max": [1.5, 0.6]}],
      "wave": {"theory": "solitary", "H_over_d": 0.4, "depth": 0.3},
      "physics": {"rho0": 1000.0, "nu": 1.0e-6, "g": [0.0, -9.81], "h_over_d0": 1.3},
      "time": {"end": 1.0, "output_interval": 1.0}})";
}

struct Flume {
    StageScene2 sc{flume()};
    SolitaryWave wave = solitary_wave(sc.spec);
    const MovingWall<2>& paddle() const { return sc.prm.moving_walls.at(0); }
    Real X(Real t) const { return wave.exact_displacement(t); }  // [m]
};

// the exact integral against the tabulated RK4 trajectory: 1e-9 m (wave_paddle_test); over a
// step of 0.05 s a mean velocity to 1e-7 m/s
constexpr Real kPlaceTol = 1e-8, kVelTol = 1e-7;

TEST(MovingWall, VelocityOverAStepIsTheMeanOfTheTrajectory) {
    Flume f;
    Particles<2>& pa = f.sc.s.particles;
    const std::vector<Vec<2>> u0 = pa.u;
    // half a second before the crest passes: the paddle is accelerating (dX/dt 0.071 m/s at t,
    // 0.098 at t_new, measured), so the mean is far from the velocity at either end
    const Real t = f.wave.crest_time() - 0.5, dt = 0.05, t_new = t + dt;
    set_moving_wall_velocity<2>(f.sc.prm, pa, t, t_new, dt);
    const Real mean = (f.X(t_new) - f.X(t)) / dt;
    std::printf("[ measure ] paddle: dX/dt %.4f m/s at t, %.4f at t_new, mean %.4f\n",
                f.paddle().trajectory.velocity(t), f.paddle().trajectory.velocity(t_new), mean);
    ASSERT_GT(mean, 0.05);
    ASSERT_GT(std::abs(mean - f.paddle().trajectory.velocity(t)), 1e3 * kVelTol);
    ASSERT_GT(std::abs(mean - f.paddle().trajectory.velocity(t_new)), 1e3 * kVelTol);
    ASSERT_GT(f.paddle().particles.size(), 50u);
    std::vector<bool> on_paddle(pa.size(), false);
    for (Index i : f.paddle().particles) {
        on_paddle[i] = true;
        EXPECT_NEAR(pa.u[i][0], mean, kVelTol) << "paddle particle " << i;
        EXPECT_EQ(pa.u[i][1], 0.0) << "paddle particle " << i;  // along x only
    }
    for (std::size_t i = 0; i < pa.size(); ++i)
        if (!on_paddle[i]) {
            EXPECT_EQ(pa.u[i], u0[i]) << "particle " << i << " is not the paddle's";
        }
}

TEST(MovingWall, PlacementIsExactAtT) {
    Flume f;
    Particles<2>& pa = f.sc.s.particles;
    const std::vector<Vec<2>> x_built = pa.x;
    const MovingWall<2>& w = f.paddle();
    // X(0) = 0: at t = 0 the paddle is where the scene built it, bit for bit
    place_moving_walls<2>(f.sc.prm, pa, 0.0);
    EXPECT_EQ(pa.x, x_built);
    // placed at t1, then at t2: the position at t2 itself, not t1's plus a step
    const Real t1 = 0.7 * f.wave.crest_time(), t2 = 1.3 * f.wave.crest_time();
    place_moving_walls<2>(f.sc.prm, pa, t1);
    place_moving_walls<2>(f.sc.prm, pa, t2);
    ASSERT_GT(f.X(t2) - f.X(t1), 0.1);  // it moved a good part of its stroke in between
    for (std::size_t k = 0; k < w.particles.size(); ++k) {
        const Index i = w.particles[k];
        EXPECT_EQ(pa.x[i], Vec<2>(w.x0[k] + w.trajectory.displacement(t2) * w.direction));
        EXPECT_NEAR(pa.x[i][0], x_built[i][0] + f.X(t2), kPlaceTol) << "paddle particle " << i;
        EXPECT_EQ(pa.x[i][1], x_built[i][1]) << "paddle particle " << i;
    }
    // the fluid and the tank stay where they are
    std::size_t moved = 0;
    for (std::size_t i = 0; i < pa.size(); ++i) moved += pa.x[i] != x_built[i];
    EXPECT_EQ(moved, w.particles.size());
}

// the velocity is what makes the paddle and the fluid beside it move by the same distance:
// dt u_w is the placement's difference over the step
TEST(MovingWall, VelocityTimesDtIsThePlacementsStep) {
    Flume f;
    Particles<2>& pa = f.sc.s.particles;
    const Real t = f.wave.crest_time(), dt = 0.01;
    set_moving_wall_velocity<2>(f.sc.prm, pa, t, t + dt, dt);
    place_moving_walls<2>(f.sc.prm, pa, t);
    const std::vector<Vec<2>> x_t = pa.x;
    place_moving_walls<2>(f.sc.prm, pa, t + dt);
    for (Index i : f.paddle().particles)  // round-off of positions ~0.1 m
        EXPECT_NEAR(pa.x[i][0] - x_t[i][0], dt * pa.u[i][0], 1e-15) << "paddle particle " << i;
}

// domain.leave "remove" takes fluid out; the walls' indices then shift down by as many, and
// the paddle stage must follow its particles there
TEST(MovingWall, FollowsItsParticlesAfterFluidWasRemoved) {
    Flume f;
    Particles<2>& pa = f.sc.s.particles;
    pa.for_each_array([](auto& v) { v.erase(v.begin()); });  // one fluid particle gone
    ASSERT_EQ(fluid_removed(f.sc.prm, pa.size()), 1);
    const std::vector<Vec<2>> x0 = pa.x, u0 = pa.u;
    const Real t = f.wave.crest_time(), dt = 0.05;
    set_moving_wall_velocity<2>(f.sc.prm, pa, t, t + dt, dt);
    place_moving_walls<2>(f.sc.prm, pa, t);
    const Real mean = (f.X(t + dt) - f.X(t)) / dt;
    std::vector<bool> on_paddle(pa.size(), false);
    for (Index i0 : f.paddle().particles) {
        const Index i = i0 - 1;
        on_paddle[i] = true;
        ASSERT_EQ(pa.kind[i], Kind::Wall);
        EXPECT_NEAR(pa.u[i][0], mean, kVelTol) << "paddle particle " << i;
        EXPECT_NEAR(pa.x[i][0], x0[i][0] + f.X(t), kPlaceTol) << "paddle particle " << i;
    }
    for (std::size_t i = 0; i < pa.size(); ++i)
        if (!on_paddle[i]) {
            EXPECT_EQ(pa.u[i], u0[i]) << "particle " << i;
            EXPECT_EQ(pa.x[i], x0[i]) << "particle " << i;
        }
}

}  // namespace
}  // namespace isph::moving_wall_test
