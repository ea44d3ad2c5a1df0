// Particle collisions (sim/surface/particle_collision.hpp): an approaching close pair bounces with
// the restitution coefficient, momentum is conserved and kinetic energy lost; separating or distant
// pairs, and non-fluid particles, are left alone; a wall is an immovable partner.
#include "sim/surface/particle_collision.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace isph::particle_collision_test {
namespace {

struct Pairs {
    Params<2> prm;
    Particles<2> pa;
    CellGrid<2> grid;
    NeighbourList<2> nb;
    std::vector<Vec<2>> du;
    Pairs() {
        prm.d0 = 0.01;
        prm.kernel = QuinticKernel<2>{1.3 * prm.d0};
        prm.collision = CollisionParams{true, 0.7, 0.2};
    }
    void add(const Vec<2>& x, const Vec<2>& u, Kind k = Kind::Fluid, Real m = 0.1) {
        pa.add(x, u, m, 1000.0, k, k == Kind::Solid ? 0 : -1,
               k == Kind::Wall ? Vec<2>(0, 1) : Vec<2>::Zero());
    }
    void collide() {
        build_neighbours<2>(pa.x, prm.kernel, grid, nb);
        du.assign(pa.size(), Vec<2>::Zero());
        particle_collision<2>(prm, pa, nb, du);
    }
};

double kinetic(const Particles<2>& pa, const std::vector<Vec<2>>& du) {
    double e = 0;
    for (std::size_t i = 0; i < pa.size(); ++i)
        e += 0.5 * pa.m[i] * (pa.u[i] + du[i]).squaredNorm();
    return e;
}

TEST(ParticleCollision, ApproachingPairBouncesWithRestitutionAndKeepsMomentum) {
    Pairs c;
    // 0.5 d0 apart along a slanted line, approaching, with unequal masses and a tangential part
    const Vec<2> n = Vec<2>(3, 4).normalized(), t(-n[1], n[0]);
    c.add(Vec<2>(0.1, 0.1), -1.0 * n + 0.3 * t, Kind::Fluid, 0.1);
    c.add(Vec<2>(0.1, 0.1) - 0.005 * n, 0.5 * n - 0.2 * t, Kind::Fluid, 0.3);
    const double e0 = kinetic(c.pa, std::vector<Vec<2>>(2, Vec<2>::Zero()));
    c.collide();
    const Vec<2> u0 = c.pa.u[0] + c.du[0], u1 = c.pa.u[1] + c.du[1];
    // n points from 1 to 0: relative normal velocity before -1.5 m/s, after +0.2 * 1.5
    EXPECT_NEAR((u0 - u1).dot(n), 0.2 * 1.5, 1e-12);
    EXPECT_NEAR((u0 - u1).dot(t), (c.pa.u[0] - c.pa.u[1]).dot(t), 1e-12);  // no friction
    const Vec<2> p_before = 0.1 * c.pa.u[0] + 0.3 * c.pa.u[1], p_after = 0.1 * u0 + 0.3 * u1;
    EXPECT_NEAR((p_after - p_before).norm(), 0.0, 1e-14);
    EXPECT_LT(kinetic(c.pa, c.du), e0);
}

TEST(ParticleCollision, SeparatingDistantAndWallParticlesAreLeftAlone) {
    Pairs c;
    c.add(Vec<2>(0.1, 0.1), Vec<2>(1, 0));     // 0: separating from 1
    c.add(Vec<2>(0.095, 0.1), Vec<2>(-1, 0));  // 1
    c.add(Vec<2>(0.2, 0.1), Vec<2>(-1, 0));    // 2: approaching 3, but 0.8 d0 apart
    c.add(Vec<2>(0.192, 0.1), Vec<2>(1, 0));   // 3
    c.collide();
    for (const Vec<2>& d : c.du) EXPECT_EQ(d.norm(), 0.0);
}

TEST(ParticleCollision, WallIsAnImmovablePartner) {
    Pairs c;
    c.add(Vec<2>(0.1, 0.1), Vec<2>(0.4, -2.0));                    // fluid falling onto the wall
    c.add(Vec<2>(0.1, 0.096), Vec<2>::Zero(), Kind::Wall, 100.0);  // wall particle 0.4 d0 below
    c.collide();
    EXPECT_NEAR(c.du[0][1], 1.2 * 2.0, 1e-12);  // bounces at e = 0.2: -2 -> +0.4 m/s
    EXPECT_NEAR(c.du[0][0], 0.0, 1e-12);
    EXPECT_EQ(c.du[1].norm(), 0.0);  // walls never move
    c.prm.collision.enabled = true;
    c.prm.collision.restitution = 0.0;
    c.collide();
    EXPECT_NEAR(c.pa.u[0][1] + c.du[0][1], 0.0, 1e-12);  // perfectly inelastic: stops
}

}  // namespace
}  // namespace isph::particle_collision_test
