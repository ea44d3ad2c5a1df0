// Stages 7c and 8 of the step (sim/step/motion.cpp): particle collisions change the velocity of
// a close pair that still approaches (and of no other pair), and the fluid moves to
// x^{n+1} = x^n + dt u^{n+1} (+ the shift), the walls staying where they are.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "stage_scene.hpp"

namespace isph::motion_test {
namespace {

using test::StageScene2;

constexpr Real kDt = 1e-3;

std::string tank(const std::string& method) {
    return test::tank_scene(0.5, 0.25, 0.025, R"(, "method": )" + method);
}

// a flow with a different velocity at every particle, walls included (a paddle's velocity)
void shear_flow(StageScene2& sc) {
    for (std::size_t i = 0; i < sc.size(); ++i)
        sc.s.particles.u[i] = Vec<2>(0.3 + sc.x(i)[1], -0.5 * sc.x(i)[0]);
}

TEST(Motion, WithoutShiftingFluidMovesByDtU) {
    StageScene2 sc(tank(R"({"shifting": {"enabled": false}})"));
    shear_flow(sc);
    sc.geometry();
    const std::vector<Vec<2>> x0 = sc.s.particles.x;
    const Real u_max = shift_and_move_particles<2>(sc.prm, sc.s, sc.ws, kDt);
    Real fastest = 0;
    for (std::size_t i = 0; i < sc.size(); ++i) {
        if (sc.fluid(i)) {
            // bit for bit: x + dt u is the whole update
            EXPECT_EQ(sc.x(i), Vec<2>(x0[i] + kDt * sc.s.particles.u[i])) << "fluid " << i;
            fastest = std::max(fastest, sc.s.particles.u[i].norm());
        } else {
            EXPECT_EQ(sc.x(i), x0[i]) << "wall " << i;  // moving walls are placed elsewhere
        }
    }
    // the returned speed is the fluid's largest (the walls above the water are faster)
    EXPECT_EQ(u_max, fastest);
}

// with shifting the step adds the shift of Lind et al. (2012) to dt u: nothing else
TEST(Motion, WithShiftingTheShiftIsAddedToDtU) {
    StageScene2 sc(tank("{}"));
    shear_flow(sc);
    sc.geometry();
    const std::vector<Vec<2>> x0 = sc.s.particles.x;
    shift_and_move_particles<2>(sc.prm, sc.s, sc.ws, kDt);
    Real shifted = 0;
    for (std::size_t i = 0; i < sc.size(); ++i) {
        if (!sc.fluid(i)) {
            EXPECT_EQ(sc.x(i), x0[i]) << "wall " << i;
            continue;
        }
        const Vec<2> moved = x0[i] + kDt * sc.s.particles.u[i] + sc.ws.shift[i];
        // x += dt u; x += shift: two roundings of values ~0.5
        EXPECT_LT((sc.x(i) - moved).norm(), 1e-15) << "fluid " << i;
        shifted = std::max(shifted, sc.ws.shift[i].norm());
    }
    // the lattice's surface rows are shifted (the test would pass with no shift otherwise)
    EXPECT_GT(shifted, 1e-9);
}

// two fluid particles 0.5 d0 apart (collision.distance 0.7 d0, restitution e = 0.2), and a
// third pair 0.9 d0 apart, far from each other and from any wall
std::string three_pairs() {
    return R"({"dimension": 2, "d0": 0.025,
      "domain": {"min": [-1, -1], "max": [2, 2]},
      "fluid": [{"box": {"min": [0, 0], "max": [0.05, 0.025]}},
                {"box": {"min": [0.5, 0], "max": [0.55, 0.025]}},
                {"box": {"min": [1.0, 0], "max": [1.05, 0.025]}}],
      "physics": {"rho0": 1000.0, "nu": 1.0e-6, "g": [0.0, 0.0], "h_over_d0": 1.3},
      "method": {"collision": {"distance": 0.7, "restitution": 0.2}},
      "time": {"end": 1.0, "output_interval": 1.0}})";
}

struct PairState {
    StageScene2 sc{three_pairs()};
    PairState(Real gap0, Real gap1, Real gap2) {
        const Real gaps[3] = {gap0, gap1, gap2};
        // particles 2k and 2k+1 are pair k: the right one moved to gap * d0 from the left
        for (int k = 0; k < 3; ++k)
            sc.s.particles.x[2 * k + 1][0] = sc.x(2 * k)[0] + gaps[k] * 0.025;
    }
};

TEST(Motion, CollisionBouncesAnApproachingClosePairApart) {
    PairState ps(0.5, 0.5, 0.9);
    Particles<2>& pa = ps.sc.s.particles;
    ASSERT_EQ(pa.size(), 6u);
    // pair 0 approaches at 2 m/s (with a common tangential 0.1 m/s), pair 1 separates,
    // pair 2 approaches but is farther apart than the collision distance
    const Vec<2> u[6] = {{1, 0.1}, {-1, 0.1}, {-1, 0.3}, {1, -0.2}, {1, 0}, {-1, 0}};
    for (int i = 0; i < 6; ++i) pa.u[i] = u[i];
    ps.sc.geometry();
    collide_particles<2>(ps.sc.prm, ps.sc.s, ps.sc.ws);
    // an inelastic collision of equal masses with e = 0.2: the normal relative velocity
    // reverses and shrinks by e, the momentum and the tangential velocity are kept:
    // u_n = +-1 -> -+0.2 (round-off of (1 + e) / 2 times 2)
    EXPECT_NEAR(pa.u[0][0], -0.2, 1e-15);
    EXPECT_NEAR(pa.u[1][0], 0.2, 1e-15);
    EXPECT_EQ(pa.u[0][1], 0.1);
    EXPECT_EQ(pa.u[1][1], 0.1);
    EXPECT_NEAR(pa.u[0][0] + pa.u[1][0], 0.0, 1e-15);
    // the receding pair and the distant pair are left alone, exactly
    for (int i = 2; i < 6; ++i) EXPECT_EQ(pa.u[i], u[i]) << "particle " << i;
}

}  // namespace
}  // namespace isph::motion_test
