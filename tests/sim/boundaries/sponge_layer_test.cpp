// Sponge layers (sim/boundaries/sponge_layer.hpp): the damping rate's quadratic ramp, and one
// step's relaxation u / (1 + dt sigma) of the fluid alone. That a layer takes a float's radiated
// waves out is RigidBody.ReleasedFloatSettlesToItsArchimedesDraft (in a closed tank it keeps
// bobbing).
#include "sim/boundaries/sponge_layer.hpp"

#include <gtest/gtest.h>

namespace isph::sponge_layer_test {
namespace {

TEST(SpongeLayer, RateRampsQuadraticallyFromStartToEndAndHoldsBeyond) {
    const SpongeLayer right{2.0, 3.0, 20.0}, left{1.0, 0.0, 20.0};
    EXPECT_EQ(sponge_rate(right, 1.5), 0.0);
    EXPECT_EQ(sponge_rate(right, 2.0), 0.0);
    EXPECT_DOUBLE_EQ(sponge_rate(right, 2.5), 5.0);  // (1/2)^2 of the rate
    EXPECT_DOUBLE_EQ(sponge_rate(right, 3.0), 20.0);
    EXPECT_DOUBLE_EQ(sponge_rate(right, 3.2), 20.0);
    // a layer towards -x is the mirror image
    EXPECT_DOUBLE_EQ(sponge_rate(left, 0.5), 5.0);
    EXPECT_DOUBLE_EQ(sponge_rate(left, -0.1), 20.0);
    EXPECT_EQ(sponge_rate(left, 1.5), 0.0);
}

TEST(SpongeLayer, RelaxesTheFluidOnlyAndOnlyInsideTheLayers) {
    Params<2> prm;
    prm.sponges = {{2.0, 3.0, 20.0}, {1.0, 0.0, 10.0}};
    Particles<2> pa;
    const Vec<2> u(0.3, -0.4);
    pa.add({2.5, 0.1}, u, 1, 1000, Kind::Fluid, -1);  // right layer, sigma 5
    pa.add({0.0, 0.1}, u, 1, 1000, Kind::Fluid, -1);  // left layer's end, sigma 10
    pa.add({1.5, 0.1}, u, 1, 1000, Kind::Fluid, -1);  // between the layers
    pa.add({2.9, 0.1}, u, 1, 500, Kind::Solid, 0);    // a body in the layer moves rigidly
    pa.add({3.0, 0.0}, u, 1, 1000, Kind::Wall, -1);   // a wall keeps its velocity
    const Real dt = 0.01;
    absorb_waves<2>(prm, pa, dt);
    EXPECT_EQ(pa.u[0], u / (1 + dt * 5.0));
    EXPECT_EQ(pa.u[1], u / (1 + dt * 10.0));
    EXPECT_EQ(pa.u[2], u);
    EXPECT_EQ(pa.u[3], u);
    EXPECT_EQ(pa.u[4], u);
}

// a layer along y or z damps by that coordinate alone
TEST(SpongeLayer, ActsAlongItsAxis) {
    Params<3> prm;
    prm.sponges = {{0.5, 0.6, 20.0, 2}, {0.1, 0.0, 10.0, 1}};  // z towards +z, y towards -y
    Particles<3> pa;
    const Vec<3> u(0.3, -0.4, 0.1);
    pa.add({0.9, 0.5, 0.55}, u, 1, 1000, Kind::Fluid, -1);  // z layer, sigma 5 (x, y ignored)
    pa.add({0.55, 0.0, 0.2}, u, 1, 1000, Kind::Fluid, -1);  // y layer's end, sigma 10
    pa.add({0.55, 0.3, 0.2}, u, 1, 1000, Kind::Fluid, -1);  // in neither
    const Real dt = 0.01;
    absorb_waves<3>(prm, pa, dt);
    EXPECT_EQ(pa.u[0], u / (1 + dt * 5.0));
    EXPECT_EQ(pa.u[1], u / (1 + dt * 10.0));
    EXPECT_EQ(pa.u[2], u);
}

}  // namespace
}  // namespace isph::sponge_layer_test
