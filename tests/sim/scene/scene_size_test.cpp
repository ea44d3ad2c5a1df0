// estimate_size(): an upper bound of the particles the builder makes, close enough to size a
// run (within 25% on the shipped scenes), and finite for any d0.
#include "sim/scene/scene_size.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "sim/scene/scene_builder.hpp"
#include "sim/scene/scene_loader.hpp"

namespace isph::scene_size_test {
namespace {

TEST(SceneSize, BoundsTheBuiltParticleCountsOfEveryScene) {
    int scenes = 0;
    for (const auto& e :
         std::filesystem::directory_iterator(std::string(ISPH_SOURCE_DIR) + "/scenes")) {
        if (e.path().extension() != ".json") continue;
        const SceneSpec spec = load_scene(e.path().string());
        if (spec.dimension != 2) continue;
        Params<2> prm = make_params<2>(spec);
        const SimState<2> s = make_initial_state<2>(spec, prm);
        double fluid = 0, wall = 0, solid = 0;
        for (Kind k : s.particles.kind)
            (k == Kind::Fluid ? fluid : k == Kind::Wall ? wall : solid) += 1;
        const SceneSize z = estimate_size(spec);
        EXPECT_GE(z.fluid, fluid) << e.path();
        EXPECT_GE(z.wall, wall) << e.path();
        EXPECT_EQ(z.solid, solid) << e.path();
        EXPECT_LE(z.particles(), 1.25 * static_cast<double>(s.particles.size())) << e.path();
        ++scenes;
    }
    EXPECT_GE(scenes, 3);
}

TEST(SceneSize, MemoryPerParticleMatchesTheMeasuredFigures) {
    // peak RSS at h = 1.3 d0: bench/targets.sh measured 2235 B a particle on the 339k-particle
    // dam break column (bench/README.md, issue 6), and the torpedo scene 4.66 KB in 3D (issue 34)
    EXPECT_NEAR(bytes_per_particle(2, 1.3), 2235.0, 0.05 * 2235.0);
    EXPECT_NEAR(bytes_per_particle(3, 1.3) / 1024.0, 4.66, 0.05 * 4.66);
}

TEST(SceneSize, AnAbsurdSpacingGivesAHugeFiniteOrInfiniteCountNotAnOverflow) {
    SceneSpec spec = load_scene(std::string(ISPH_SOURCE_DIR) + "/scenes/dam_break.json");
    spec.d0 = 1e-200;
    const SceneSize z = estimate_size(spec);
    EXPECT_GT(z.particles(), 1e300);  // 2D: (4 m / 1e-200 m)^2 overflows to inf, which is fine
    EXPECT_FALSE(std::isnan(z.particles()));
}

}  // namespace
}  // namespace isph::scene_size_test
