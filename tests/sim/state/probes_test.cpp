// Tests of probes.cpp on hand-made particle sets: the Shepard pressure reproduces constant and
// linear fields and ignores walls, the wall-face pressure reads a linear field exactly through
// the dummies and averages its face, the surface height is the top centre plus d0/2 at the gauge,
// and the surge front ignores drops ahead of the fluid; no fluid gives an empty value; the
// energies sum the fluid only.
#include "sim/state/probes.hpp"

#include <gtest/gtest.h>

namespace isph::probes_test {
namespace {

constexpr Real kD0 = 0.125;  // binary fraction: lattice positions are exact

// nx x ny fluid block on the lattice (i + 1/2) d0 from `origin`
Particles<2> block(int nx, int ny, Vec<2> origin = Vec<2>::Zero()) {
    Particles<2> pa;
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i)
            pa.add(origin + Vec<2>((i + 0.5) * kD0, (j + 0.5) * kD0), Vec<2>::Zero(), 1.0, 1000.0,
                   Kind::Fluid, -1);
    return pa;
}

void add(Particles<2>& pa, Vec<2> x, Kind k, Real p = 0) {
    pa.add(x, Vec<2>::Zero(), 1.0, 1000.0, k, k == Kind::Fluid ? -1 : 0);
    pa.p.back() = p;
}

const QuinticKernel<2> kKernel{1.3 * kD0};

TEST(PressureAt, ReproducesAConstantField) {
    Particles<2> pa = block(10, 10);
    for (Real& p : pa.p) p = 2500.0;
    const std::optional<Real> p = pressure_at<2>(pa, Vec<2>(0.61, 0.58), kKernel);
    ASSERT_TRUE(p.has_value());
    EXPECT_NEAR(*p, 2500.0, 1e-9);
}

TEST(PressureAt, ReproducesALinearFieldAtASymmetricPoint) {
    // hydrostatic p = rho g (H - y); the point is a lattice centre, so the weights are symmetric
    Particles<2> pa = block(12, 12);
    const Real H = 12 * kD0;
    for (std::size_t i = 0; i < pa.size(); ++i) pa.p[i] = 1000.0 * 9.81 * (H - pa.x[i][1]);
    const Vec<2> at(6 * kD0, 6 * kD0);
    EXPECT_NEAR(*pressure_at<2>(pa, at, kKernel), 1000.0 * 9.81 * (H - at[1]), 1e-8);
}

TEST(PressureAt, IgnoresWallAndSolidParticles) {
    Particles<2> pa = block(6, 6);
    for (Real& p : pa.p) p = 100.0;
    add(pa, Vec<2>(0.37, 0.37), Kind::Wall, 1e6);
    add(pa, Vec<2>(0.38, 0.38), Kind::Solid, 1e6);
    EXPECT_NEAR(*pressure_at<2>(pa, Vec<2>(0.375, 0.375), kKernel), 100.0, 1e-9);
}

TEST(PressureAt, EmptyWithoutFluidWithinTheSupport) {
    Particles<2> pa;
    EXPECT_FALSE(pressure_at<2>(pa, Vec<2>(0, 0), kKernel).has_value());
    add(pa, Vec<2>(0, 0), Kind::Wall, 500.0);
    add(pa, Vec<2>(3.0 * kKernel.h + 1e-9, 0), Kind::Fluid, 500.0);  // just outside 3h
    EXPECT_FALSE(pressure_at<2>(pa, Vec<2>(0, 0), kKernel).has_value());
    add(pa, Vec<2>(3.0 * kKernel.h - 1e-3, 0), Kind::Fluid, 700.0);  // just inside
    EXPECT_NEAR(*pressure_at<2>(pa, Vec<2>(0, 0), kKernel), 700.0, 1e-12);
}

// a tank wall at x = 0 (fluid at x > 0, dummies in x < 0) under a field linear in x and y
Particles<2> wall_and_fluid(Real a, Real b, Real c) {
    Particles<2> pa;
    for (int j = 0; j < 16; ++j)
        for (int i = -4; i < 12; ++i) {
            const Vec<2> x((i + 0.5) * kD0, (j + 0.5) * kD0);
            add(pa, x, i < 0 ? Kind::Wall : Kind::Fluid, a + b * x[0] + c * x[1]);
        }
    return pa;
}

TEST(WallPressureAt, ReadsALinearFieldExactlyOnTheFace) {
    // the dummies carry the field's values (the wall rule's extrapolation in still water), so
    // every face point lies inside a full, symmetric support
    const Particles<2> pa = wall_and_fluid(3000.0, 700.0, -9810.0);
    const Vec<2> at(0.0, 8 * kD0), normal(1.0, 0.0);
    // a point, and a face 2 d0 long: the mean of a linear field over a centred face is its centre's
    EXPECT_NEAR(*wall_pressure_at<2>(pa, at, normal, 0.0, kKernel, kD0), 3000.0 - 9810.0 * at[1],
                1e-8);
    EXPECT_NEAR(*wall_pressure_at<2>(pa, at, normal, 2 * kD0, kKernel, kD0),
                3000.0 - 9810.0 * at[1], 1e-8);
}

TEST(WallPressureAt, TheFaceIsAveragedAcrossTheNormal) {
    // a step along the wall: the face mean is the mean of the face's sample points (every d0/4
    // over the width), not the centre's value
    Particles<2> pa = wall_and_fluid(0.0, 0.0, 0.0);
    for (std::size_t i = 0; i < pa.size(); ++i) pa.p[i] = pa.x[i][1] > 8 * kD0 ? 1000.0 : 0.0;
    const Vec<2> normal(1.0, 0.0);
    const Real point = *wall_pressure_at<2>(pa, Vec<2>(0.0, 8 * kD0), normal, 0.0, kKernel, kD0);
    const Real face = *wall_pressure_at<2>(pa, Vec<2>(0.0, 8 * kD0), normal, 4 * kD0, kKernel, kD0);
    // the step's point value is its middle by symmetry; a face across the step reads the same
    // mean (symmetric samples), and a face above the step reads more
    EXPECT_NEAR(point, 500.0, 1e-9);
    EXPECT_NEAR(face, 500.0, 1e-9);
    // above the step the face reaches down towards it: its mean is below its centre's value
    const Real centre = *wall_pressure_at<2>(pa, Vec<2>(0.0, 10 * kD0), normal, 0.0, kKernel, kD0);
    const Real above =
        *wall_pressure_at<2>(pa, Vec<2>(0.0, 10 * kD0), normal, 2 * kD0, kKernel, kD0);
    EXPECT_GT(above, 900.0);
    EXPECT_LT(above, centre - 10.0);
}

TEST(WallPressureAt, IgnoresBodiesAndNeedsFluidInReach) {
    Particles<2> pa = wall_and_fluid(100.0, 0.0, 0.0);
    add(pa, Vec<2>(0.2, 1.0), Kind::Solid, 1e6);  // a body particle by the face: not read
    EXPECT_NEAR(*wall_pressure_at<2>(pa, Vec<2>(0.0, 1.0), Vec<2>(1.0, 0.0), 0.0, kKernel, kD0),
                100.0, 1e-9);
    // dummies only within reach (a point deep in the wall, more than 3h from the fluid): no value
    EXPECT_FALSE(wall_pressure_at<2>(pa, Vec<2>(-0.45, 1.0), Vec<2>(1.0, 0.0), 0.0, kKernel, kD0)
                     .has_value());
}

TEST(SurfaceHeight, TopCentreAtTheGaugePlusHalfASpacing) {
    Particles<2> pa = block(4, 6);           // top centres at y = 5.5 d0
    add(pa, Vec<2>(3.0, 9.0), Kind::Fluid);  // far from the gauge: ignored
    add(pa, Vec<2>(0.3, 5.0), Kind::Wall);   // not fluid: ignored
    EXPECT_DOUBLE_EQ(*surface_height<2>(pa, 0.25, kD0), 6 * kD0);
    // a splash within d0 of the gauge counts
    add(pa, Vec<2>(0.25 + kD0, 1.5), Kind::Fluid);
    EXPECT_DOUBLE_EQ(*surface_height<2>(pa, 0.25, kD0), 1.5 + 0.5 * kD0);
}

TEST(SurfaceHeight, EmptyWithoutFluidAtTheGauge) {
    const Particles<2> pa = block(2, 2);  // x in [0, 0.25]
    EXPECT_FALSE(surface_height<2>(pa, 1.0, kD0).has_value());
    EXPECT_FALSE(surface_height<2>(Particles<2>{}, 0.0, kD0).has_value());
}

TEST(SurfaceHeight, ThreeDimensionalGaugeIsAPlane) {
    Particles<3> pa;
    pa.add(Vec<3>(0.5, 0.25, -2.0), Vec<3>::Zero(), 1.0, 1000.0, Kind::Fluid, -1);
    pa.add(Vec<3>(0.5, 0.375, 3.0), Vec<3>::Zero(), 1.0, 1000.0, Kind::Fluid, -1);
    EXPECT_DOUBLE_EQ(*surface_height<3>(pa, 0.5, kD0), 0.375 + 0.5 * kD0);
}

TEST(SurgeFront, RightEdgeOfTheFluidPlusHalfASpacing) {
    const Particles<2> pa = block(8, 3);
    EXPECT_DOUBLE_EQ(*surge_front<2>(pa, kD0), 8 * kD0);
}

TEST(SurgeFront, IgnoresDropsAndSmallClustersAhead) {
    Particles<2> pa = block(8, 3);
    add(pa, Vec<2>(2.0, 0.1), Kind::Fluid);  // a single drop
    add(pa, Vec<2>(2.5, 0.1), Kind::Fluid);  // a pair: one neighbour each
    add(pa, Vec<2>(2.5 + kD0, 0.1), Kind::Fluid);
    add(pa, Vec<2>(3.0, 0.1), Kind::Fluid);  // a line of three: the middle has 2
    add(pa, Vec<2>(3.0 + kD0, 0.1), Kind::Fluid);
    add(pa, Vec<2>(3.0 + 2 * kD0, 0.1), Kind::Fluid);
    for (int k = 0; k < 4; ++k) add(pa, Vec<2>(4.0 + 0.1 * k, 0.0), Kind::Wall);  // walls
    EXPECT_DOUBLE_EQ(*surge_front<2>(pa, kD0), 8 * kD0);
    // a 2 x 2 clump ahead has three neighbours per particle (diagonal 1.41 d0 < 1.5 d0): it is
    // part of the front
    for (int k = 0; k < 4; ++k)
        add(pa, Vec<2>(5.0 + kD0 * (k % 2), 0.1 + kD0 * (k / 2)), Kind::Fluid);
    EXPECT_DOUBLE_EQ(*surge_front<2>(pa, kD0), 5.0 + 1.5 * kD0);
}

TEST(SurgeFront, EmptyWithoutAConnectedFluid) {
    EXPECT_FALSE(surge_front<2>(Particles<2>{}, kD0).has_value());
    Particles<2> pa;
    add(pa, Vec<2>(0, 0), Kind::Fluid);
    add(pa, Vec<2>(1, 0), Kind::Fluid);
    add(pa, Vec<2>(0.05, 0), Kind::Wall);
    add(pa, Vec<2>(0, 0.05), Kind::Wall);
    add(pa, Vec<2>(0.05, 0.05), Kind::Wall);
    EXPECT_FALSE(surge_front<2>(pa, kD0).has_value());
}

TEST(SurgeFront, ThreeDimensionalBlock) {
    Particles<3> pa;
    for (int k = 0; k < 3; ++k)
        for (int j = 0; j < 3; ++j)
            for (int i = 0; i < 5; ++i)
                pa.add(Vec<3>((i + 0.5) * kD0, (j + 0.5) * kD0, (k + 0.5) * kD0), Vec<3>::Zero(),
                       1.0, 1000.0, Kind::Fluid, -1);
    pa.add(Vec<3>(3.0, 0.0, 0.0), Vec<3>::Zero(), 1.0, 1000.0, Kind::Fluid, -1);  // drop
    EXPECT_DOUBLE_EQ(*surge_front<3>(pa, kD0), 5 * kD0);
}

TEST(MechanicalEnergy, SumsTheFluidAlone) {
    // a 4 x 2 block (mass 1 kg each) plus a wall particle that must not count
    Particles<2> pa = block(4, 2);
    for (std::size_t i = 0; i < pa.size(); ++i) pa.u[i] = Vec<2>(1.0, -2.0);  // |u|^2 = 5
    add(pa, Vec<2>(0.3, -0.1), Kind::Wall);
    pa.u.back() = Vec<2>(100, 0);
    EXPECT_DOUBLE_EQ(kinetic_energy<2>(pa), 8 * 0.5 * 5.0);
    // centres at y = d0/2 and 3 d0/2: mean height d0
    EXPECT_NEAR(potential_energy<2>(pa, Vec<2>(0, -9.81)), 8 * 9.81 * kD0, 1e-12);
    // zero at the origin's level, linear in g
    EXPECT_NEAR(potential_energy<2>(pa, Vec<2>(0, -1.0)), 8 * kD0, 1e-12);
}

}  // namespace
}  // namespace isph::probes_test
