// sim/decomposed/decomposition: the step over several ranks. A small dam break (the stabilised
// preset: free surface, shifting, the velocity filter, collisions) stepped on every rank's owned
// particles and ghosts ends where the one-process step ends, to what the PPE tolerance allows;
// the same launch gives the same bits; and the parts are a function of the state, so a run
// rebuilt from a gathered state (a resume) continues in the same bits; rigid bodies cut by the
// parts move as on one process, and so does a paddle. Run on 1, 2 and 3 ranks.
#include "sim/decomposed/decomposition.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "sim/distributed/comm.hpp"
#include "sim/state/checkpoint.hpp"
#include "step/stage_scene.hpp"

namespace isph::decomposition_test {
namespace {

using distributed::max_over_ranks;

// a column 0.1 m x 0.2 m at d0 = 5 mm against the left wall of a tank 0.4 m wide (800 fluid
// particles), its PPE solved to 1e-12 so that the ranks' solutions differ by round-off only
std::string small_dam_break() {
    return R"({"dimension": 2, "d0": 0.005,
      "domain": {"min": [-0.1, -0.1], "max": [0.5, 0.5]},
      "fluid": [{"box": {"min": [0, 0], "max": [0.1, 0.2]}}],
      "walls": [{"type": "tank", "min": [0, 0], "max": [0.4, 0.3]}],
      "physics": {"rho0": 1000.0, "nu": 1.0e-6, "g": [0.0, -9.81], "alpha": 0.05,
                  "h_over_d0": 1.3},
      "time": {"end": 1.0, "output_interval": 1.0, "cfl": 0.2},
      "solver": {"type": "amg-pcg", "tolerance": 1e-12, "max_iterations": 1000}})";
}

// the whole state after `steps` steps over all ranks, on every rank
SimState<2> decomposed_run(test::StageScene2& sc, int steps, Real halo_supports = 2) {
    Decomposition<2> parts(sc.s, {}, halo_supports);
    for (int k = 0; k < steps; ++k) parts.advance(sc.prm, sc.ws, 1.0);
    SimState<2> whole;
    parts.gather(whole, true);
    return whole;
}

// the largest distance between the two states' particles over d0, and of their pressures over
// the largest pressure
struct Difference {
    Real x_over_d0 = 0, p_relative = 0;
};
Difference difference(const SimState<2>& a, const SimState<2>& b, Real d0) {
    Difference d;
    Real p_top = 0;
    for (std::size_t i = 0; i < a.particles.size(); ++i) {
        d.x_over_d0 = std::max(d.x_over_d0, (a.particles.x[i] - b.particles.x[i]).norm() / d0);
        d.p_relative = std::max(d.p_relative, std::abs(a.particles.p[i] - b.particles.p[i]));
        p_top = std::max(p_top, std::abs(b.particles.p[i]));
    }
    d.p_relative /= p_top;
    return d;
}

constexpr int kSteps = 60;

const SimState<2>& one_process_run() {
    static const SimState<2> s = [] {
        test::StageScene2 sc(small_dam_break());
        for (int k = 0; k < kSteps; ++k) advance<2>(sc.prm, sc.s, sc.ws, 1.0);
        return sc.s;
    }();
    return s;
}

TEST(DecomposedStep, DamBreakEndsWhereTheOneProcessStepEnds) {
    test::StageScene2 sc(small_dam_break());
    const SimState<2> many = decomposed_run(sc, kSteps);
    const SimState<2>& one = one_process_run();
    ASSERT_EQ(many.particles.size(), one.particles.size());
    EXPECT_EQ(many.step, one.step);
    // dt follows the largest speed, the same to round-off
    EXPECT_NEAR(many.time, one.time, 1e-12 * one.time);
    const Difference d = difference(many, one, sc.prm.d0);
    if (distributed::world().rank == 0)
        std::printf("[ measured ] %d ranks: max |dx| = %.3g d0, max |dP| = %.3g of max |P|\n",
                    distributed::world().size, d.x_over_d0, d.p_relative);
    // measured on 2 and 3 ranks: see bench/README.md, "Issue 34: the distributed step"
    EXPECT_LE(d.x_over_d0, 1e-9);
    EXPECT_LE(d.p_relative, 1e-7);
    // the water has moved: the front is more than 2 d0 from where it started
    Real front = 0;
    for (std::size_t i = 0; i < many.particles.size(); ++i)
        if (many.particles.kind[i] == Kind::Fluid) front = std::max(front, many.particles.x[i][0]);
    EXPECT_GT(front, 0.1 + 2 * sc.prm.d0);
}

// the comparison above sees a halo that is too thin: with ghosts one support deep, the owned
// rows of the PPE read a ghost's div u* and surface flag computed on a cut neighbourhood
TEST(DecomposedStep, OneSupportOfGhostsIsNotEnough) {
    if (distributed::world().size == 1) GTEST_SKIP() << "one rank has no ghosts";
    test::StageScene2 sc(small_dam_break());
    const SimState<2> thin = decomposed_run(sc, kSteps, 1.0);
    const Difference d = difference(thin, one_process_run(), sc.prm.d0);
    if (distributed::world().rank == 0)
        std::printf("[ measured ] one support, %d ranks: max |dx| = %.3g d0\n",
                    distributed::world().size, d.x_over_d0);
    EXPECT_GT(d.x_over_d0, 1e-6);
}

TEST(DecomposedStep, SameBitsOnEveryLaunch) {
    test::StageScene2 a(small_dam_break()), b(small_dam_break());
    EXPECT_EQ(state_hash<2>(decomposed_run(a, 20)), state_hash<2>(decomposed_run(b, 20)));
}

// what a resume does: the parts made again from the whole state at an output time are the
// parts the run made there, so the continuation has the same bits
TEST(DecomposedStep, PartsRebuiltFromTheWholeStateContinueInTheSameBits) {
    test::StageScene2 sc(small_dam_break());
    Decomposition<2> uninterrupted(sc.s, {});
    for (int k = 0; k < 15; ++k) uninterrupted.advance(sc.prm, sc.ws, 1.0);
    SimState<2> at_output;
    uninterrupted.gather(at_output, true);
    uninterrupted.repartition();
    for (int k = 0; k < 15; ++k) uninterrupted.advance(sc.prm, sc.ws, 1.0);

    test::StageScene2 again(small_dam_break());
    Decomposition<2> resumed(at_output, {});
    for (int k = 0; k < 15; ++k) resumed.advance(again.prm, again.ws, 1.0);

    SimState<2> u, r;
    uninterrupted.gather(u, true);
    resumed.gather(r, true);
    EXPECT_EQ(u.step, 30);
    EXPECT_EQ(state_hash<2>(u), state_hash<2>(r));
}

// the same column with two free bodies: a plank dropped on its top, its right end over the air
// (it lands on one end and turns), and a heavy post standing on the tank's floor beside the
// column (its wall contact holds it), tall enough that the parts cut it on 2 and 3 ranks;
// hydrostatic bodies, the default
std::string dam_break_with_bodies() {
    std::string scene = small_dam_break();
    scene.pop_back();
    return scene + R"(,
      "bodies": [{"name": "plank", "box": {"min": [0.02, 0.205], "max": [0.18, 0.225]},
                  "density_ratio": 0.8},
                 {"name": "post", "box": {"min": [0.2, 0.0], "max": [0.24, 0.24]},
                  "density_ratio": 2.0}]})";
}

// the particles of each body on each rank, over all ranks
std::vector<std::vector<std::int64_t>> body_particles_by_rank(const Decomposition<2>& parts,
                                                              std::size_t bodies) {
    std::vector<std::int64_t> mine(bodies, 0);
    const Particles<2>& pa = parts.owned().particles;
    for (std::size_t i = 0; i < pa.size(); ++i)
        if (pa.kind[i] == Kind::Solid) ++mine[static_cast<std::size_t>(pa.body[i])];
    std::vector<int> count;
    const std::vector<std::int64_t> all = distributed::gather_to_all(mine, count);
    std::vector<std::vector<std::int64_t>> by_rank;
    for (std::size_t at = 0; at < all.size(); at += bodies)
        by_rank.emplace_back(all.begin() + static_cast<std::ptrdiff_t>(at),
                             all.begin() + static_cast<std::ptrdiff_t>(at + bodies));
    return by_rank;
}

TEST(DecomposedStep, BodiesMoveAsOnOneProcess) {
    test::StageScene2 one(dam_break_with_bodies()), sc(dam_break_with_bodies());
    ASSERT_EQ(one.prm.bodies.size(), 2u);
    const std::vector<BodyState<2>> start = one.s.bodies;
    for (int k = 0; k < kSteps; ++k) advance<2>(one.prm, one.s, one.ws, 1.0);

    Decomposition<2> parts(sc.s, {});
    // the sums over a body do go over ranks: on several ranks a body is cut by the parts
    if (distributed::world().size > 1) {
        std::vector<int> holding(2, 0);
        for (const std::vector<std::int64_t>& r : body_particles_by_rank(parts, 2))
            for (std::size_t b = 0; b < 2; ++b) holding[b] += r[b] > 0;
        EXPECT_GT(std::max(holding[0], holding[1]), 1) << "no body is cut by the parts";
    }
    for (int k = 0; k < kSteps; ++k) parts.advance(sc.prm, sc.ws, 1.0);
    SimState<2> many;
    parts.gather(many, true);

    ASSERT_EQ(many.particles.size(), one.s.particles.size());
    const Difference d = difference(many, one.s, sc.prm.d0);
    Real body_dx = 0, body_da = 0, body_du = 0;
    for (std::size_t b = 0; b < 2; ++b) {
        body_dx = std::max(body_dx, (many.bodies[b].centre - one.s.bodies[b].centre).norm());
        body_da =
            std::max(body_da, std::abs(many.bodies[b].orientation - one.s.bodies[b].orientation));
        body_du = std::max(body_du, (many.bodies[b].velocity - one.s.bodies[b].velocity).norm());
    }
    if (distributed::world().rank == 0)
        std::printf(
            "[ measured ] bodies, %d ranks: max |dx| = %.3g d0, max |dP| = %.3g of max |P|, "
            "bodies |dc| = %.3g d0, |da| = %.3g rad, |du| = %.3g m/s\n",
            distributed::world().size, d.x_over_d0, d.p_relative, body_dx / sc.prm.d0, body_da,
            body_du);
    EXPECT_LE(d.x_over_d0, 1e-9);
    EXPECT_LE(d.p_relative, 1e-7);
    EXPECT_LE(body_dx, 1e-9 * sc.prm.d0);
    EXPECT_LE(body_da, 1e-9);
    EXPECT_LE(body_du, 1e-9);
    // every rank holds the same bodies, the bits of rank 0's
    std::vector<Real> pose{many.bodies[0].centre.x(), many.bodies[0].centre.y(),
                           many.bodies[0].orientation};
    const std::vector<Real> all = distributed::gather_to_all(std::span<const Real>(pose));
    for (std::size_t at = 0; at < all.size(); at += pose.size())
        for (std::size_t k = 0; k < pose.size(); ++k) EXPECT_EQ(all[at + k], all[k]);
    // the bodies have moved: the plank fell on the column and turned, the post stayed on the
    // floor (its contact)
    EXPECT_LT(many.bodies[0].centre.y(), start[0].centre.y() - 0.2 * sc.prm.d0);
    EXPECT_GT(std::abs(many.bodies[0].orientation), 1e-3);
    EXPECT_NEAR(many.bodies[1].centre.y(), start[1].centre.y(), 0.05 * sc.prm.d0);
}

// a piston paddle (Goring's solitary wave, H/d = 0.4) at the left of a layer 0.1 m deep, as
// tall as the tank so that the parts cut it; stepped until it has set the water moving
std::string paddle_tank() {
    return R"({"dimension": 2, "d0": 0.005,
      "domain": {"min": [-0.2, -0.1], "max": [0.8, 0.5]},
      "fluid": [{"box": {"min": [0, 0], "max": [0.6, 0.1]}}],
      "walls": [{"type": "tank", "min": [-0.05, 0], "max": [0.6, 0.3]},
                {"type": "box", "min": [-0.05, 0], "max": [0, 0.3], "motion": "wave_paddle"}],
      "wave": {"theory": "solitary", "H_over_d": 0.4, "depth": 0.1},
      "physics": {"rho0": 1000.0, "nu": 1.0e-6, "g": [0.0, -9.81], "alpha": 0.0,
                  "h_over_d0": 1.3},
      "time": {"end": 1.0, "output_interval": 1.0, "cfl": 0.2},
      "solver": {"type": "amg-pcg", "tolerance": 1e-12, "max_iterations": 1000}})";
}

TEST(DecomposedStep, PaddleMovesAsOnOneProcess) {
    test::StageScene2 one(paddle_tank()), sc(paddle_tank());
    ASSERT_EQ(one.prm.moving_walls.size(), 1u);
    for (int k = 0; k < kSteps; ++k) advance<2>(one.prm, one.s, one.ws, 1.0);

    Decomposition<2> parts(sc.s, {});
    if (distributed::world().size > 1) {
        // the paddle's particles lie on more than one rank
        std::int64_t mine = 0;
        const Particles<2>& pa = parts.owned().particles;
        for (std::size_t i = 0; i < pa.size(); ++i)
            mine += pa.kind[i] == Kind::Wall &&
                    sc.prm.walls[static_cast<std::size_t>(pa.body[i])].moving >= 0;
        std::vector<int> count;
        const std::vector<std::int64_t> all =
            distributed::gather_to_all(std::span<const std::int64_t>(&mine, 1), count);
        EXPECT_GT(std::count_if(all.begin(), all.end(), [](std::int64_t c) { return c > 0; }), 1)
            << "the paddle lies on one rank";
    }
    for (int k = 0; k < kSteps; ++k) parts.advance(sc.prm, sc.ws, 1.0);
    SimState<2> many;
    parts.gather(many, true);
    ASSERT_EQ(many.particles.size(), one.s.particles.size());
    const Difference d = difference(many, one.s, sc.prm.d0);
    if (distributed::world().rank == 0)
        std::printf(
            "[ measured ] paddle, %d ranks: max |dx| = %.3g d0, max |dP| = %.3g of max |P|\n",
            distributed::world().size, d.x_over_d0, d.p_relative);
    EXPECT_LE(d.x_over_d0, 1e-9);
    EXPECT_LE(d.p_relative, 1e-7);
    // the paddle has moved, and the water in front of it
    const MovingWall<2>& paddle = sc.prm.moving_walls[0];
    const Real moved =
        many.particles.x[static_cast<std::size_t>(paddle.particles[0])][0] - paddle.x0[0][0];
    EXPECT_GT(moved, 0.01 * sc.prm.d0);
    Real u_top = 0;
    for (std::size_t i = 0; i < many.particles.size(); ++i)
        if (many.particles.kind[i] == Kind::Fluid) u_top = std::max(u_top, many.particles.u[i][0]);
    EXPECT_GT(u_top, 1e-3);
}

// the domain as an open boundary (domain.leave "remove") over ranks: the paddle's tank with a
// row of water below it, across the whole domain and so on every rank, which falls out through
// the domain's floor. The ranks take it out as one process does, and the ids that stay are the
// whole state's indices: the paddle's particles, after the fluid, are found again
std::string paddle_tank_with_spray() {
    std::string scene = paddle_tank();
    const std::string fluid = R"("fluid": [{"box": {"min": [0, 0], "max": [0.6, 0.1]}})";
    scene.replace(scene.find(fluid), fluid.size(),
                  R"("fluid": [{"box": {"min": [0, 0], "max": [0.6, 0.1]}},
                               {"box": {"min": [-0.15, -0.1], "max": [0.75, -0.095]}})");
    const std::string domain = R"("max": [0.8, 0.5]})";
    scene.replace(scene.find(domain), domain.size(), R"("max": [0.8, 0.5], "leave": "remove"})");
    return scene;
}

TEST(DecomposedStep, FluidLeavingTheDomainIsTakenOutAsOnOneProcess) {
    test::StageScene2 one(paddle_tank_with_spray()), sc(paddle_tank_with_spray());
    ASSERT_TRUE(one.prm.remove_leaving_fluid);
    const std::size_t built = one.s.particles.size();
    Index removed_one = 0;
    int steps = 0;
    while ((removed_one < 180 || steps < kSteps) && steps < 400) {
        removed_one += advance<2>(one.prm, one.s, one.ws, 1.0).removed;
        ++steps;
    }
    // the row (0.9 m at 5 mm) left, all of it, and the paddle went on for kSteps: the rest of
    // the water stayed
    ASSERT_EQ(removed_one, 180);
    EXPECT_EQ(one.s.particles.size(), built - 180);

    Decomposition<2> parts(sc.s, {});
    Index removed_many = 0;
    for (int k = 0; k < steps; ++k) removed_many += parts.advance(sc.prm, sc.ws, 1.0).removed;
    EXPECT_EQ(removed_many, removed_one);
    SimState<2> many;
    parts.gather(many, true);
    ASSERT_EQ(many.particles.size(), one.s.particles.size());
    EXPECT_EQ(many.particles.kind, one.s.particles.kind);
    const Difference d = difference(many, one.s, sc.prm.d0);
    if (distributed::world().rank == 0)
        std::printf(
            "[ measured ] spray out, %d ranks, %d steps: max |dx| = %.3g d0, max |dP| = "
            "%.3g of max |P|\n",
            distributed::world().size, steps, d.x_over_d0, d.p_relative);
    EXPECT_LE(d.x_over_d0, 1e-9);
    EXPECT_LE(d.p_relative, 1e-7);
    // the paddle's particles, 180 places lower in the state, are where one process has them
    const MovingWall<2>& paddle = sc.prm.moving_walls[0];
    const std::size_t first = static_cast<std::size_t>(paddle.particles[0]) - 180;
    EXPECT_EQ(many.particles.kind[first], Kind::Wall);
    EXPECT_GT(many.particles.x[first][0] - paddle.x0[0][0], 0.01 * sc.prm.d0);
    // and a run dealt out again from that whole state (a resume: ids 0 .. n-1) goes on in the
    // bits of the parts that renumbered their ids (after a repartition, as at a checkpoint)
    parts.repartition();
    test::StageScene2 again(paddle_tank_with_spray());
    Decomposition<2> resumed(many, {});
    for (int k = 0; k < 5; ++k) {
        parts.advance(sc.prm, sc.ws, 1.0);
        resumed.advance(again.prm, again.ws, 1.0);
        advance<2>(one.prm, one.s, one.ws, 1.0);
    }
    SimState<2> u, r;
    parts.gather(u, true);
    resumed.gather(r, true);
    EXPECT_EQ(state_hash<2>(u), state_hash<2>(r));
    EXPECT_LE(difference(u, one.s, sc.prm.d0).x_over_d0, 1e-9);
}

}  // namespace
}  // namespace isph::decomposition_test
