// The initial state of a scene (scene/scene_builder.cpp) for small scenes whose particles can be
// counted by hand: a fluid box of a x b at d0 is exactly (a / d0)(b / d0) particles on the lattice
// (k + 1/2) d0, a tank has (nx + 2L)(ny + L) - nx ny dummies in 2D with L = ceil(3h / d0) layers,
// every particle's mass is rho d0^D, the fluid starts at the hydrostatic P = rho0 |g| (H - y)
// exactly; blocks and bodies take their lattice nodes out of the fluid.
#include "sim/scene/scene_builder.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "sim/boundaries/dummy_particles.hpp"
#include "sim/scene/scene_loader.hpp"

namespace isph::scene_builder_test {
namespace {

template <int D>
Index count(const Particles<D>& pa, Kind k) {
    Index c = 0;
    for (Kind q : pa.kind) c += q == k;
    return c;
}

// rho0 998 and g 9.7: nothing may hold the defaults 1000 and 9.81
const char* kColumn2d = R"({"dimension": 2, "d0": 0.01,
  "domain": {"min": [-0.1, -0.1], "max": [0.5, 0.4]},
  "fluid": [{"box": {"min": [0, 0], "max": [0.2, 0.1]}}],
  "walls": [{"type": "tank", "min": [0, 0], "max": [0.4, 0.3]}],
  "physics": {"rho0": 998, "g": [0, -9.7]},
  "time": {"end": 0.1, "output_interval": 0.1}})";

TEST(SceneBuilder, ColumnInATankHasTheCountsOfItsLattice) {
    const SceneSpec spec = parse_scene_text(kColumn2d, "column.json", {});
    Params<2> prm = make_params<2>(spec);
    const SimState<2> s = make_initial_state<2>(spec, prm);
    const Particles<2>& pa = s.particles;
    EXPECT_EQ(count(pa, Kind::Fluid), 20 * 10);
    // 4 layers (3h / d0 = 3.9) under and beside a 40 x 30 tank, open at the top
    const int L = 4, nx = 40, ny = 30;
    ASSERT_EQ(wall_layers(prm.kernel.h, prm.d0), L);
    EXPECT_EQ(count(pa, Kind::Wall), (nx + 2 * L) * (ny + L) - nx * ny);  // 432
    EXPECT_EQ(count(pa, Kind::Solid), 0);
    EXPECT_EQ(prm.particles_built, static_cast<Index>(pa.size()));
    // the fluid comes first, then the walls
    for (Index i = 0; i < 200; ++i) EXPECT_EQ(pa.kind[i], Kind::Fluid);
    EXPECT_EQ(prm.volume, 0.01 * 0.01);
    EXPECT_DOUBLE_EQ(prm.kernel.h, 1.3 * 0.01);
}

// fluid on the nodes (k + 1/2) d0 of its box, each once; walls on the same lattice outside the
// tank's inner box, none above its top; every mass rho0 d0^2 and density rho0
TEST(SceneBuilder, ParticlesSitOnTheLatticeWithMassRhoD0Squared) {
    const SceneSpec spec = parse_scene_text(kColumn2d, "column.json", {});
    Params<2> prm = make_params<2>(spec);
    const Particles<2>& pa = make_initial_state<2>(spec, prm).particles;
    const Real d0 = 0.01;
    std::vector<int> seen(20 * 10, 0);
    for (std::size_t i = 0; i < pa.size(); ++i) {
        const Vec<2> k = pa.x[i] / d0 - Vec<2>::Constant(0.5);  // lattice index
        ASSERT_NEAR(k[0], std::round(k[0]), 1e-9) << i;
        ASSERT_NEAR(k[1], std::round(k[1]), 1e-9) << i;
        EXPECT_NEAR(pa.m[i], 998 * d0 * d0, 1e-15);
        EXPECT_EQ(pa.rho_ref[i], 998.0);
        EXPECT_EQ(pa.u[i], Vec<2>::Zero());
        const int a = static_cast<int>(std::lround(k[0])), b = static_cast<int>(std::lround(k[1]));
        if (pa.kind[i] == Kind::Fluid) {
            ASSERT_TRUE(a >= 0 && a < 20 && b >= 0 && b < 10) << i;
            ++seen[a * 10 + b];
            EXPECT_EQ(pa.n_wall[i], Vec<2>::Zero());
        } else {
            EXPECT_TRUE(a < 0 || a >= 40 || b < 0) << "dummy inside the tank: " << i;
            EXPECT_LT(b, 30) << "dummy above the tank's top: " << i;
            EXPECT_GE(b, -4);
            EXPECT_NEAR(pa.n_wall[i].norm(), 1.0, 1e-12);
            // the normal points into the tank: a bed dummy up, a side dummy inwards
            if (a >= 0 && a < 40) {
                EXPECT_EQ(pa.n_wall[i], Vec<2>(0, 1)) << i;
            } else if (b >= 0) {
                EXPECT_EQ(pa.n_wall[i], Vec<2>(a < 0 ? 1 : -1, 0)) << i;
            } else {  // a corner of the bed: diagonal, up and inwards
                EXPECT_GT(pa.n_wall[i][1], 0.0) << i;
                EXPECT_GT(pa.n_wall[i][0] * (a < 0 ? 1 : -1), 0.0) << i;
            }
        }
    }
    for (int c : seen) EXPECT_EQ(c, 1);
}

// P = rho0 |g| (H - y) with H the top of the fluid box: rho0 |g| d0 / 2 on the top layer,
// exactly (to round-off of one product); walls start at 0
TEST(SceneBuilder, InitialPressureIsExactlyHydrostatic) {
    const SceneSpec spec = parse_scene_text(kColumn2d, "column.json", {});
    Params<2> prm = make_params<2>(spec);
    const Particles<2>& pa = make_initial_state<2>(spec, prm).particles;
    for (std::size_t i = 0; i < pa.size(); ++i) {
        if (pa.kind[i] == Kind::Fluid)
            EXPECT_NEAR(pa.p[i], 998 * 9.7 * (0.1 - pa.x[i][1]), 1e-12 * 998 * 9.7 * 0.1) << i;
        else
            EXPECT_EQ(pa.p[i], 0.0);
    }
    // the bottom layer: rho0 g (H - d0 / 2) = 963.07 Pa
    Real p_max = 0;
    for (std::size_t i = 0; i < pa.size(); ++i) p_max = std::max(p_max, pa.p[i]);
    EXPECT_NEAR(p_max, 998 * 9.7 * 0.095, 1e-9);
}

// 3D: 6 x 4 x 5 fluid particles, (nx + 2L)(ny + L)(nz + 2L) - nx ny nz dummies, mass rho0 d0^3
TEST(SceneBuilder, ThreeDimensionalTankHasTheCountsOfItsLattice) {
    const SceneSpec spec = parse_scene_text(R"({"dimension": 3, "d0": 0.01,
      "domain": {"min": [-0.1, -0.1, -0.1], "max": [0.2, 0.2, 0.2]},
      "fluid": [{"box": {"min": [0, 0, 0], "max": [0.06, 0.04, 0.05]}}],
      "walls": [{"type": "tank", "min": [0, 0, 0], "max": [0.1, 0.08, 0.06]}],
      "time": {"end": 0.1, "output_interval": 0.1}})",
                                            "tank3d.json", {});
    Params<3> prm = make_params<3>(spec);
    const Particles<3>& pa = make_initial_state<3>(spec, prm).particles;
    const int L = 4;
    EXPECT_EQ(count(pa, Kind::Fluid), 6 * 4 * 5);
    EXPECT_EQ(count(pa, Kind::Wall), (10 + 2 * L) * (8 + L) * (6 + 2 * L) - 10 * 8 * 6);  // 2544
    EXPECT_DOUBLE_EQ(prm.volume, 1e-6);
    for (std::size_t i = 0; i < pa.size(); ++i) {
        EXPECT_NEAR(pa.m[i], 1000 * 1e-6, 1e-18);
        if (pa.kind[i] == Kind::Fluid) {
            EXPECT_NEAR(pa.p[i], 1000 * 9.81 * (0.04 - pa.x[i][1]), 1e-10) << i;
        }
    }
}

// a block of dummies in the water takes its nodes out of the fluid; a body too, and its own
// particles (on its own lattice, centred in its box) carry rho_b d0^2 and start at the fluid's
// hydrostatic pressure (the hydrostatic-body model); a 0.29 m span is 29 nodes although
// 0.29 / 0.01 is 28.999999999999996 in floating point
TEST(SceneBuilder, BlocksAndBodiesTakeTheirNodesOutOfTheFluid) {
    const SceneSpec spec = parse_scene_text(R"({"dimension": 2, "d0": 0.01,
      "domain": {"min": [-0.1, -0.1], "max": [0.5, 0.4]},
      "fluid": [{"box": {"min": [0, 0], "max": [0.29, 0.1]}, "velocity": [0.25, 0]}],
      "walls": [{"type": "box", "min": [0.1, 0], "max": [0.14, 0.05]}],
      "bodies": [{"name": "float", "box": {"min": [0.2, 0.03], "max": [0.24, 0.07]},
                  "density_ratio": 0.5}],
      "time": {"end": 0.1, "output_interval": 0.1}})",
                                            "block_body.json", {});
    Params<2> prm = make_params<2>(spec);
    const SimState<2> s = make_initial_state<2>(spec, prm);
    const Particles<2>& pa = s.particles;
    const Real d0 = 0.01;
    // 29 x 10 nodes, less the block's 4 x 5 and the body's 4 x 4
    EXPECT_EQ(count(pa, Kind::Fluid), 29 * 10 - 4 * 5 - 4 * 4);
    EXPECT_EQ(count(pa, Kind::Wall), 4 * 5);
    ASSERT_EQ(count(pa, Kind::Solid), 4 * 4);
    ASSERT_EQ(prm.bodies.size(), 1u);
    EXPECT_EQ(prm.bodies[0].particles.size(), 16u);
    for (std::size_t i = 0; i < pa.size(); ++i) {
        if (pa.kind[i] == Kind::Fluid) {
            EXPECT_EQ(pa.u[i], Vec<2>(0.25, 0));
            const bool in_block = pa.x[i][0] > 0.1 && pa.x[i][0] < 0.14 && pa.x[i][1] < 0.05;
            const bool in_body =
                pa.x[i][0] > 0.2 && pa.x[i][0] < 0.24 && pa.x[i][1] > 0.03 && pa.x[i][1] < 0.07;
            EXPECT_FALSE(in_block || in_body) << i;
        }
        if (pa.kind[i] == Kind::Solid) {
            EXPECT_NEAR(pa.m[i], 500 * d0 * d0, 1e-15);
            EXPECT_EQ(pa.rho_ref[i], 500.0);
            EXPECT_GT(pa.x[i][0], 0.2);
            EXPECT_LT(pa.x[i][0], 0.24);
            EXPECT_NEAR(pa.p[i], 1000 * 9.81 * (0.1 - pa.x[i][1]), 1e-10) << i;
        }
    }
    // the body's mass is rho_b times its box, its centre the box's centre
    EXPECT_NEAR(prm.bodies[0].mass, 500 * 0.04 * 0.04, 1e-12);
    EXPECT_NEAR(s.bodies[0].centre[0], 0.22, 1e-12);
    EXPECT_NEAR(s.bodies[0].centre[1], 0.05, 1e-12);
}

}  // namespace
}  // namespace isph::scene_builder_test
