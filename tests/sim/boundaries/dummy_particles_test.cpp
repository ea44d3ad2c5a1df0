// The dummy walls off the lattice and round a block (issue 35): a wall off the lattice is put on
// it, so its dummies reach its faces whatever d0, a box's faces on the bed take no dummy's normal,
// the fluid sees a block's face in front of it as a plane, and a fluid particle through a wall's
// first row stops the run.
#include "sim/boundaries/dummy_particles.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>

#include "sim/boundaries/wall_leak.hpp"
#include "sim/boundaries/wall_pressure.hpp"
#include "sim/scene/scene_builder.hpp"
#include "sim/scene/scene_loader.hpp"
#include "sim/state/diagnostics.hpp"

namespace isph::dummy_particles_test {
namespace {

struct Built3 {
    SceneSpec spec;
    Params<3> prm;
    SimState<3> s;
    explicit Built3(const std::string& text)
        : spec(parse_scene_text(text, "dummy_particles_test.json", {})),
          prm(make_params<3>(spec)),
          s(make_initial_state<3>(spec, prm)) {}
};

// SPHERIC Test 2's tank and box at d0 = 0.03 m: 3.22 m and 1 m are 107.3 and 33.3 spacings
const char* kOffLattice = R"({"dimension": 3, "d0": 0.03,
  "domain": {"min": [-0.2, -0.2, -0.2], "max": [3.42, 1.2, 1.2]},
  "fluid": [{"box": {"min": [2.8, 0, 0], "max": [3.22, 0.2, 1.0]}}],
  "walls": [{"type": "tank", "min": [0, 0, 0], "max": [3.22, 1.0, 1.0]},
            {"type": "box", "min": [0.6635, 0, 0.295], "max": [0.8245, 0.161, 0.698]}],
  "time": {"end": 0.1, "output_interval": 0.1}})";

// off the lattice a tank is centred on the nearest whole number of d0 across (its bed kept, the
// top of its walls moved) and the box keeps its foot on the bed: every face within d0/4
// (centred) or d0/2 (anchored) of the scene's,
// and run.json says by how much (WallGeometry::snapped); on the lattice nothing moves
TEST(DummyParticles, WallsOffTheLatticeAreSnappedToIt) {
    Built3 b(kOffLattice);
    const WallGeometry<3>& tank = b.prm.walls[0];
    const WallGeometry<3>& box = b.prm.walls[1];
    const Real d0 = 0.03;
    EXPECT_NEAR(tank.lo[0], 0.005, 1e-12);  // 3.22 m -> 107 d0 = 3.21 m
    EXPECT_NEAR(tank.hi[0], 3.215, 1e-12);
    EXPECT_NEAR(tank.lo[2], 0.005, 1e-12);  // 1 m -> 33 d0
    EXPECT_NEAR(tank.hi[2], 0.995, 1e-12);
    EXPECT_EQ(tank.lo[1], 0.0);            // the bed stays, the top of the walls moves
    EXPECT_NEAR(tank.hi[1], 0.99, 1e-12);  // 1 m -> 33 d0
    EXPECT_NEAR(tank.snapped, 0.01, 1e-12);
    EXPECT_EQ(box.lo[1], 0.0);  // the foot stays on the bed: 0.161 -> 5 d0 = 0.15
    EXPECT_NEAR(box.hi[1], 0.15, 1e-12);
    EXPECT_NEAR(box.lo[0], 0.744 - 0.075, 1e-12);  // centred: 0.161 -> 0.15
    EXPECT_NEAR(box.hi[2] - box.lo[2], 13 * d0, 1e-12);
    EXPECT_NEAR(box.snapped, 0.011, 1e-12);
    EXPECT_LE(tank.snapped, 0.5 * d0 + 1e-12);
    EXPECT_LE(box.snapped, 0.5 * d0 + 1e-12);
    // the same scene at d0 = 0.01 m (3.22 m and 1 m on the lattice; the box is not): the tank
    // keeps its numbers to the last bit
    SceneSpec fine = parse_scene_text(kOffLattice, "fine.json", {"d0=0.01"});
    const Params<3> p = make_params<3>(fine);
    EXPECT_EQ(p.walls[0].snapped, 0.0);
    EXPECT_EQ(p.walls[0].hi[0], 3.22);
    EXPECT_GT(p.walls[1].snapped, 0.0);
}

// the bed under the reservoir's far corner (x = 3.22, z = 1) is as tight as anywhere: the top row
// of the bed is the d0 lattice with no gap (before: 1.33 d0 along both walls at the corner)
TEST(DummyParticles, TankOffTheLatticeHasNoGapAtItsCorner) {
    Built3 b(kOffLattice);
    const Particles<3>& pa = b.s.particles;
    const Real d0 = 0.03, top = -0.5 * d0;
    std::set<Real> xs, zs;
    for (std::size_t i = 0; i < pa.size(); ++i) {
        if (pa.kind[i] != Kind::Wall || pa.body[i] != 0 || std::abs(pa.x[i][1] - top) > 1e-12)
            continue;
        xs.insert(pa.x[i][0]);
        zs.insert(pa.x[i][2]);
    }
    auto widest = [](const std::set<Real>& c) {
        Real g = 0, prev = *c.begin();
        for (Real v : c) {
            g = std::max(g, v - prev);
            prev = v;
        }
        return g;
    };
    EXPECT_LE(widest(xs), d0 * (1 + 1e-9));
    EXPECT_LE(widest(zs), d0 * (1 + 1e-9));
    // and the inner rows end d0/2 inside the (snapped) far wall's face
    EXPECT_NEAR(*std::prev(std::upper_bound(xs.begin(), xs.end(), 3.215)), 3.2, 1e-12);
}

// the box stands on the bed: its bottom face is closed, and its bottom row of dummies takes the
// normal of the nearest face with water beyond it (before: the bed's -y, which gave the water
// at the box's foot a Neumann condition along y and none across the face it pressed on)
TEST(DummyParticles, BoxOnTheBedTakesNoNormalOfItsBottomFace) {
    Built3 b(kOffLattice);
    const WallGeometry<3>& box = b.prm.walls[1];
    EXPECT_EQ(box.closed_faces, box_face_bit(1, -1));
    const Particles<3>& pa = b.s.particles;
    int bottom_row = 0;
    Real x_max = -1e300, y_max = -1e300;
    for (std::size_t i = 0; i < pa.size(); ++i) {
        if (pa.body[i] != 1) continue;
        EXPECT_GT(pa.n_wall[i][1], -0.5) << "dummy " << i;  // never the bottom's -y
        x_max = std::max(x_max, pa.x[i][0]);
        y_max = std::max(y_max, pa.x[i][1]);
        bottom_row += pa.x[i][1] < 0.03;
    }
    EXPECT_GT(bottom_row, 0);
    // the block's dummies reach its (snapped) faces: the outer row d0/2 inside
    EXPECT_NEAR(y_max, 0.15 - 0.015, 1e-12);
    EXPECT_NEAR(x_max, box.hi[0] - 0.015, 1e-12);
}

// what a fluid particle sees of the block: in front of a face, that face's normal from every
// dummy of the box (also those under the next face, round the edge); beyond an edge, the diagonal
// and the lagged gradient alone; inside the block, its nearest open face; a tank's dummies keep
// their own normals
TEST(DummyParticles, FluidSeesTheBoxFaceInFrontOfItAsAPlane) {
    Built3 b(kOffLattice);
    const Particles<3>& pa = b.s.particles;
    Index on_side_face = -1, tank_corner = -1;
    for (std::size_t i = 0; i < pa.size() && (on_side_face < 0 || tank_corner < 0); ++i) {
        if (pa.body[i] == 1 && std::abs(pa.n_wall[i][0] - 1) < 1e-12)
            on_side_face = static_cast<Index>(i);
        if (pa.body[i] == 0 && edge_dummy<3>(b.prm, pa, static_cast<Index>(i)))
            tank_corner = static_cast<Index>(i);
    }
    ASSERT_GE(on_side_face, 0);
    ASSERT_GE(tank_corner, 0);
    const Vec<3> above(0.8, 0.18, 0.5);  // over the top face, beside the upstream (+x) edge
    const SeenNormal<3> a = seen_normal<3>(b.prm, pa, above, on_side_face);
    EXPECT_NEAR((a.n - Vec<3>::UnitY()).norm(), 0.0, 1e-12);
    EXPECT_FALSE(a.edge);
    const SeenNormal<3> e = seen_normal<3>(b.prm, pa, Vec<3>(0.85, 0.19, 0.5), on_side_face);
    EXPECT_TRUE(e.edge);
    EXPECT_NEAR(e.n.norm(), 1.0, 1e-12);
    EXPECT_GT(e.n[0], 0.1);
    EXPECT_GT(e.n[1], 0.1);
    const SeenNormal<3> in = seen_normal<3>(b.prm, pa, Vec<3>(0.81, 0.01, 0.5), on_side_face);
    EXPECT_NEAR((in.n - Vec<3>::UnitX()).norm(), 0.0, 1e-12);  // out through +x, not the bed
    EXPECT_FALSE(in.edge);
    const SeenNormal<3> t = seen_normal<3>(b.prm, pa, Vec<3>(3.0, 0.1, 0.9), tank_corner);
    EXPECT_EQ(t.n, pa.n_wall[tank_corner]);
    EXPECT_TRUE(t.edge);
    // the paper's rule as before: the dummy's own normal
    Params<3> nearest = b.prm;
    nearest.box_normals = BoxNormals::NearestFace;
    EXPECT_EQ(seen_normal<3>(nearest, pa, above, on_side_face).n, pa.n_wall[on_side_face]);
}

// a fluid particle in a wall's face layer (less than d0/2 behind the face) is counted; through
// the first row of dummies it stops the run with the wall, the particle and the place
TEST(DummyParticles, FluidThroughAWallsFirstRowStopsTheRun) {
    Built3 b(kOffLattice);
    const Real d0 = 0.03;
    Particles<3> pa;
    const Real face = b.prm.walls[1].hi[0];  // 0.819 on the lattice
    pa.add(Vec<3>(face - 0.4 * d0, 0.05, 0.5), Vec<3>::Zero(), 1, 1000, Kind::Fluid, -1);
    WallLeak<3> leak = fluid_inside_walls<3>(b.prm, pa, 0.0);
    EXPECT_EQ(leak.count, 1);
    EXPECT_NEAR(leak.depth, 0.4 * d0, 1e-12);
    EXPECT_NO_THROW(check_wall_crossing<3>(b.prm, leak, 7, 0.5));
    pa.x[0] = Vec<3>(face - 0.55 * d0, 0.05, 0.5);
    EXPECT_THROW(check_wall_crossing<3>(b.prm, fluid_inside_walls<3>(b.prm, pa, 0.0), 7, 0.5),
                 SimulationDiverged);
    pa.x[0] = Vec<3>(3.215 + 0.6 * d0, 0.05, 0.99);  // through the far wall, by the corner
    leak = fluid_inside_walls<3>(b.prm, pa, 0.0);
    EXPECT_EQ(leak.wall, 0);
    EXPECT_NEAR(leak.depth, 0.6 * d0, 1e-12);
    try {
        check_wall_crossing<3>(b.prm, leak, 7, 0.5);
        ADD_FAILURE() << "no stop";
    } catch (const SimulationDiverged& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("walls[0], a tank"), std::string::npos) << m;
        EXPECT_NE(m.find("(3.233, 0.05, 0.99)"), std::string::npos) << m;
        EXPECT_NE(m.find("0.6 d0 behind the wall's face, past its first row"), std::string::npos)
            << m;
    }
    // the block's closed bottom is no way out: a particle under the block's top, by its foot,
    // is as deep as its distance to the nearest open face
    pa.x[0] = Vec<3>(0.75, 0.005, 0.5);
    EXPECT_NEAR(fluid_inside_walls<3>(b.prm, pa, 0.0).depth, face - 0.75, 1e-12);
}

}  // namespace
}  // namespace isph::dummy_particles_test
