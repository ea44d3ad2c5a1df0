// The domain as an open boundary (sim/boundaries/open_boundary.hpp, domain.leave "remove"): fluid
// that leaves is taken out and the run goes on, walls and bodies keep their particles (the index
// shift), a state with fluid taken out is written and read back bit-identically, and fluid leaving
// under the default "stop" still stops the run, naming the option.
#include "sim/boundaries/open_boundary.hpp"

#include <gtest/gtest.h>

#include "run_scene.hpp"
#include "sim/bodies/rigid_body.hpp"
#include "sim/boundaries/wall_leak.hpp"
#include "sim/pressure/solver_cache_io.hpp"
#include "sim/scene/scene_builder.hpp"
#include "sim/scene/scene_loader.hpp"
#include "sim/state/checkpoint.hpp"
#include "sim/state/diagnostics.hpp"
#include "sim/step/isph_step.hpp"

namespace isph::open_boundary_test {
namespace {

// a tank of still water with a floating box, and a block of water thrown over the tank's right
// wall out of the domain (d0 = 0.01 m: 1150 + 100 fluid particles, the float in
// place of 50)
const char* kThrownBlock = R"({
  "dimension": 2,
  "domain": {"min": [-0.1, -0.1], "max": [0.8, 0.9], "leave": "remove"},
  "d0": 0.01,
  "fluid": [{"box": {"min": [0.0, 0.0], "max": [0.6, 0.2]}},
            {"box": {"min": [0.3, 0.6], "max": [0.4, 0.7]}, "velocity": [6.0, 0.0]}],
  "walls": [{"type": "tank", "min": [0.0, 0.0], "max": [0.6, 0.4]}],
  "bodies": [{"name": "float", "box": {"min": [0.1, 0.15], "max": [0.2, 0.25]}, "density_ratio": 0.5}],
  "time": {"end": 0.25, "output_interval": 0.05}
})";

struct Thrown {
    SceneSpec spec;
    Params<2> prm;
    SimState<2> s;
    StepWorkspace<2> ws;
    Index removed = 0;
    explicit Thrown(const std::vector<std::string>& sets = {})
        : spec(parse_scene_text(kThrownBlock, "thrown_block.json", sets)),
          prm(make_params<2>(spec)),
          s(make_initial_state<2>(spec, prm)) {
        initialise<2>(prm, s, ws);
    }
    void run_to(Real t) {
        while (s.time < t) removed += advance<2>(prm, s, ws, t).removed;
    }
};

Index count(const Particles<2>& pa, Kind k) {
    return static_cast<Index>(std::count(pa.kind.begin(), pa.kind.end(), k));
}

TEST(OpenBoundary, TakesOutTheFluidOutsideAndKeepsTheOrder) {
    SimState<2> s;
    Params<2> prm;
    prm.domain_min = Vec<2>(0, 0);
    prm.domain_max = Vec<2>(1, 1);
    const Vec<2> xs[] = {{0.5, 0.5}, {1.5, 0.5}, {0.2, -0.1}, {0.3, 0.3}, {2.0, 2.0}, {0.7, 0.1}};
    const Kind ks[] = {Kind::Fluid, Kind::Fluid, Kind::Fluid, Kind::Fluid, Kind::Wall, Kind::Solid};
    for (int i = 0; i < 6; ++i) {
        s.particles.add(xs[i], Vec<2>::Zero(), 1.0, 1000.0, ks[i], ks[i] == Kind::Fluid ? -1 : 0);
        s.particles.p.back() = i;
        s.grad_p.push_back(Vec<2>(i, -i));
    }
    prm.particles_built = 6;
    EXPECT_EQ(remove_leaving_fluid<2>(prm, s), 2);  // particles 1 and 2; the wall outside stays
    ASSERT_EQ(s.particles.size(), 4u);
    ASSERT_EQ(s.grad_p.size(), 4u);
    const Real kept[] = {0, 3, 4, 5};
    for (int i = 0; i < 4; ++i) {
        EXPECT_EQ(s.particles.p[i], kept[i]);
        EXPECT_EQ(s.grad_p[i], Vec<2>(kept[i], -kept[i]));
    }
    EXPECT_EQ(fluid_removed(prm, s.particles.size()), 2);
    EXPECT_EQ(remove_leaving_fluid<2>(prm, s), 0);  // nothing left outside
}

TEST(OpenBoundary, ThrownWaterLeavesAndTheBodyAndWallsKeepTheirParticles) {
    Thrown a;
    const Index fluid0 = count(a.s.particles, Kind::Fluid);
    const Index walls0 = count(a.s.particles, Kind::Wall),
                solid0 = count(a.s.particles, Kind::Solid);
    a.run_to(0.25);
    // the whole thrown block (10 x 10) left over the right wall, none of the tank's water
    EXPECT_EQ(a.removed, 100);
    EXPECT_EQ(count(a.s.particles, Kind::Fluid), fluid0 - 100);
    EXPECT_EQ(count(a.s.particles, Kind::Wall), walls0);
    EXPECT_EQ(count(a.s.particles, Kind::Solid), solid0);
    // every body particle is on the body's rigid pose (placed through the shifted indices), and
    // the tank's walls did not move
    const BodyModel<2>& m = a.prm.bodies[0];
    const Mat<2> R = Rotation<2>::matrix(a.s.bodies[0].orientation);
    std::size_t k = 0;
    for (Index i : body_particles(a.prm, m, a.s.particles)) {
        EXPECT_EQ(a.s.particles.kind[i], Kind::Solid);
        EXPECT_NEAR((a.s.particles.x[i] - (a.s.bodies[0].centre + R * m.q_body[k++])).norm(), 0.0,
                    1e-12);
    }
    EXPECT_EQ(fluid_inside_walls<2>(a.prm, a.s.particles, a.s.time).count, 0);
    // the float stays afloat: near its Archimedes draft (half its 0.1 m height), not sunk or shot
    EXPECT_NEAR(a.s.bodies[0].centre[1], 0.2, 0.02);
}

TEST(OpenBoundary, AStateWithFluidTakenOutResumesBitIdentical) {
    Thrown a;
    a.s.solver.keep_setup_matrix = true;
    a.run_to(0.2);
    ASSERT_EQ(a.removed, 100);
    ByteWriter w;
    write_state<2>(w, a.s);
    write_solver_cache(w, a.s.solver);
    const std::string bytes = w.take();
    a.run_to(0.25);

    Thrown b;
    b.s.solver.keep_setup_matrix = true;
    ByteReader r(bytes);
    read_state<2>(r, b.s);
    read_solver_cache(r, b.s.solver, b.ws.amg, b.prm.ppe.amg);
    b.run_to(0.25);
    EXPECT_EQ(isph::state_hash<2>(a.s), isph::state_hash<2>(b.s));

    // a record missing a wall particle instead is another scene's
    Thrown c;
    c.run_to(0.01);
    c.s.particles.for_each_array([&](auto& v) { v.erase(v.end() - 200); });
    c.s.grad_p.pop_back();
    ByteWriter w2;
    write_state<2>(w2, c.s);
    Thrown d;
    ByteReader r2(w2.bytes());
    EXPECT_THROW(read_state<2>(r2, d.s), CheckpointError);
}

TEST(OpenBoundary, UnderStopLeavingFluidStopsTheRunAndNamesTheOption) {
    Thrown a({"domain.leave=stop"});
    try {
        a.run_to(0.25);
        FAIL() << "the thrown water left the domain without stopping the run";
    } catch (const SimulationDiverged& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("fluid particle"), std::string::npos) << m;
        EXPECT_NE(m.find("left the domain"), std::string::npos) << m;
        EXPECT_NE(m.find("domain.leave: \"remove\""), std::string::npos) << m;
    }
}

}  // namespace
}  // namespace isph::open_boundary_test
