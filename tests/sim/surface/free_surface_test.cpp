// The free surface (P = 0) of a drop that lands in a 3D tank's corner: both criteria count the
// walls, which there fill 7/8 of the support, so without free_surface.min_neighbours the drop is
// taken for the inside of the water and its PPE row (a few fluid neighbours, ~200 walls) gives it
// a pressure of its own (issue 35: 204 kPa at d0 = 0.03 m in the box's dam break).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "sim/scene/scene_builder.hpp"
#include "sim/scene/scene_loader.hpp"
#include "sim/step/isph_step.hpp"

namespace isph::free_surface_test {
namespace {

// a drop of 2 x 2 x 2 particles in the corner of a tank, falling at 1 m/s into it: one step
Real drop_pressure(const std::string& free_surface) {
    const SceneSpec spec = parse_scene_text(R"({"dimension": 3, "d0": 0.01,
      "domain": {"min": [-0.05, -0.05, -0.05], "max": [0.25, 0.25, 0.25]},
      "fluid": [{"box": {"min": [0, 0, 0], "max": [0.02, 0.02, 0.02]}, "velocity": [-0.5, -1.0, -0.5]}],
      "walls": [{"type": "tank", "min": [0, 0, 0], "max": [0.2, 0.2, 0.2]}],
      "method": {"free_surface": )" + free_surface +
                                                R"(},
      "time": {"end": 0.1, "output_interval": 0.1}})",
                                            "free_surface_test.json", {});
    Params<3> prm = make_params<3>(spec);
    SimState<3> s = make_initial_state<3>(spec, prm);
    StepWorkspace<3> ws;
    initialise<3>(prm, s, ws);
    advance<3>(prm, s, ws, 0.1);
    Real p = 0;
    for (std::size_t i = 0; i < s.particles.size(); ++i)
        if (s.particles.kind[i] == Kind::Fluid) p = std::max(p, std::abs(s.particles.p[i]));
    return p;
}

TEST(FreeSurface, ADropInA3DCornerHoldsNoPressure) {
    // the stabilised preset's 16 in 3D: every particle of the drop is at the surface
    EXPECT_EQ(drop_pressure("{}"), 0.0);
    // the criterion alone: the drop is the inside of the water for the PPE (the test can fail)
    const Real p = drop_pressure(R"({"min_neighbours": 0})");
    std::printf("drop in a corner without the neighbour count: |P| up to %.3g Pa\n", p);
    EXPECT_GT(p, 10.0);
}

}  // namespace
}  // namespace isph::free_surface_test
