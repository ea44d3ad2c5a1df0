// The solver in 3D (issue 8): hydrostatic still water at d0 = H/20, a torque-free body keeping its
// angular momentum with its full inertia tensor, a cylinder falling freely and then entering water
// without letting fluid inside, and 1 and 2 threads giving the same state.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "sim/bodies/rigid_body.hpp"
#include "sim/scene/scene_builder.hpp"
#include "sim/scene/scene_loader.hpp"
#include "sim/state/checkpoint.hpp"
#include "sim/state/probes.hpp"
#include "sim/step/isph_step.hpp"

namespace isph::solver_3d_test {
namespace {

struct Run3 {
    SceneSpec spec;
    Params<3> prm;
    SimState<3> s;
    StepWorkspace<3> ws;
    explicit Run3(const std::string& text)
        : spec(parse_scene_text(text, "solver_3d_test.json", {})),
          prm(make_params<3>(spec)),
          s(make_initial_state<3>(spec, prm)) {
        initialise<3>(prm, s, ws);
    }
    template <class F>
    void run_to(Real t, F&& after_step) {
        while (s.time < t) after_step(advance<3>(prm, s, ws, t));
    }
    void run_to(Real t) {
        run_to(t, [](const StepReport&) {});
    }
};

// Still water H = 0.1 m in a 0.06 m x 0.06 m tank, d0 = H/20 = 0.005 m (the issue's
// resolution), to each of `times`, with the scene's `method`: the L2 error of p against
// rho g (H - y) at most `l2_bound` of rho g H; no particle leaves the tank; the water stays still.
void check_still_water_3d(const std::string& method, std::initializer_list<Real> times,
                          double l2_bound) {
    Run3 r(R"({"dimension": 3, "d0": 0.005,
      "domain": {"min": [-0.03, -0.03, -0.03], "max": [0.09, 0.2, 0.09]},
      "fluid": [{"box": {"min": [0, 0, 0], "max": [0.06, 0.1, 0.06]}}],
      "walls": [{"type": "tank", "min": [0, 0, 0], "max": [0.06, 0.15, 0.06]}],
      "method": )" +
           method + R"(,
      "time": {"end": 0.3, "output_interval": 0.1}})");
    const Real H = 0.1, rg = 1000.0 * 9.81, W = 0.06;
    const std::size_t n0 = r.s.particles.size();
    for (const Real t : times) {
        r.run_to(t);
        const Particles<3>& pa = r.s.particles;
        double e2 = 0, u_max = 0;
        std::size_t fluid = 0, outside = 0;
        for (std::size_t i = 0; i < pa.size(); ++i) {
            if (pa.kind[i] != Kind::Fluid) continue;
            ++fluid;
            e2 += std::pow(pa.p[i] - rg * (H - pa.x[i][1]), 2);
            u_max = std::max(u_max, pa.u[i].norm());
            const Vec<3>& x = pa.x[i];
            outside += x[0] < 0 || x[0] > W || x[2] < 0 || x[2] > W || x[1] < 0;
        }
        const double l2 = std::sqrt(e2 / fluid) / (rg * H);
        std::printf("t = %.1f s: L2 %.3g%% of rho g H, max speed %.2e sqrt(gH)\n", t, 100 * l2,
                    u_max / std::sqrt(9.81 * H));
        EXPECT_LE(l2, l2_bound) << "t = " << t;
        EXPECT_EQ(fluid, 12u * 12u * 20u);
        EXPECT_EQ(outside, 0u) << "t = " << t;
        // the water stays still: a corner instability of the mirror rule once grew to 1e-4 of
        // sqrt(gH) by here (see sim/boundaries/wall_pressure.hpp)
        EXPECT_LE(u_max, 1e-6 * std::sqrt(9.81 * H)) << "t = " << t;
    }
    EXPECT_EQ(r.s.particles.size(), n0);
}

// with P = 0 at the surface particles the error is the d0/2 offset, 2.5% at H/20 (bound 3%)
TEST(Solver3D, StillWaterIsHydrostatic) { check_still_water_3d("{}", {0.1, 0.2, 0.3}, 0.03); }

// with the surface particles at the pressure half a spacing below the surface, the offset is
// gone in 3D too
TEST(Solver3D, StillWaterWithHalfSpacingSurfacePressureHasNoOffset) {
    check_still_water_3d(R"({"surface_pressure": "half_spacing"})", {0.1, 0.2, 0.3}, 1e-4);
}

// A box of three different sides spinning about an axis that is not a principal one, in free
// fall: no torque acts, so its angular momentum R I_body R^T omega is constant while omega
// precesses (a scalar inertia, or omega kept constant, fails this); its particles stay rigid.
TEST(Solver3D, TorqueFreeBodyKeepsItsAngularMomentum) {
    Run3 r(R"({"dimension": 3, "d0": 0.01,
      "domain": {"min": [-1, -5, -1], "max": [1, 1, 1]},
      "fluid": [],
      "bodies": [{"name": "b", "box": {"min": [-0.1, -0.05, -0.03], "max": [0.1, 0.05, 0.03]},
                  "density_ratio": 2.0, "angular_velocity": [3.0, 1.0, 2.0]}],
      "time": {"end": 0.2, "output_interval": 0.1, "dt": 0.001}})");
    const BodyModel<3>& m = r.prm.bodies[0];
    auto momentum = [&] {
        const BodyState<3>& st = r.s.bodies[0];
        return Vec<3>(Rotation<3>::in_world(m.inertia_body, st.orientation) * st.omega);
    };
    // rotational energy omega . L / 2: conserved too, but not by construction (the turn of each
    // step is first order in dt, so it drifts by O(dt) over the run)
    auto energy = [&] { return 0.5 * r.s.bodies[0].omega.dot(momentum()); };
    const Real E0 = energy();
    Real worst_E = 0;
    const Vec<3> L0 = momentum(), w0 = r.s.bodies[0].omega;
    const Index a = m.particles.front(), b = m.particles.back();
    const Real ab0 = (r.s.particles.x[a] - r.s.particles.x[b]).norm();
    Real worst_L = 0, worst_ab = 0;
    r.run_to(0.2, [&](const StepReport&) {
        worst_L = std::max(worst_L, (momentum() - L0).norm() / L0.norm());
        worst_E = std::max(worst_E, std::abs(energy() - E0) / E0);
        worst_ab =
            std::max(worst_ab, std::abs((r.s.particles.x[a] - r.s.particles.x[b]).norm() - ab0));
    });
    const Vec<3> w1 = r.s.bodies[0].omega;
    std::printf("|L - L0| / |L0| <= %.2e, |E - E0| / E0 <= %.2e; omega turned by %.1f degrees\n",
                worst_L, worst_E,
                std::acos(w0.normalized().dot(w1.normalized())) * 180 / std::numbers::pi);
    EXPECT_LT(worst_L, 1e-10);
    EXPECT_LT(worst_E, 1e-3);                       // measured 6.3e-4 at dt = 1 ms
    EXPECT_GT((w1 - w0).norm(), 0.05 * w0.norm());  // it does precess: the test is not vacuous
    EXPECT_LT(worst_ab, 1e-12);
    // free fall of the centre from rest by the integrator (v += g dt, then y += v dt): after n
    // steps y = -g dt^2 n (n + 1) / 2
    const Real n = 200, dt = 0.001, y = -9.81 * dt * dt * n * (n + 1) / 2;
    EXPECT_NEAR(r.s.bodies[0].centre.y(), y, 1e-6 * std::abs(y));
}

// A circular cylinder (D = 0.06 m, density ratio 0.5, axis along z) falling at 2 m/s onto still
// water 0.1 m deep in a 0.3 m x 0.16 m tank, d0 = 0.01 m.
std::string cylinder_scene() {
    return R"({"dimension": 3, "d0": 0.01,
      "domain": {"min": [-0.05, -0.05, -0.05], "max": [0.35, 0.5, 0.21]},
      "fluid": [{"box": {"min": [0, 0, 0], "max": [0.3, 0.1, 0.16]}}],
      "walls": [{"type": "tank", "min": [0, 0, 0], "max": [0.3, 0.25, 0.16]}],
      "bodies": [{"name": "c", "cylinder": {"centre": [0.15, 0.2, 0.08], "radius": 0.03, "length": 0.1},
                  "density_ratio": 0.5, "velocity": [0, -2.0, 0]}],
      "method": {"hydrostatic_bodies": false},
      "time": {"end": 0.1, "output_interval": 0.01}})";
}

// Before it comes within the kernel's reach of the water the cylinder falls freely (within 1e-6
// of the integrator's free fall, v += g dt, y += v dt, with the run's steps); after impact no fluid
// particle crosses its outer particle layer (deeper than d0/2 below its surface) and none of its
// particles comes within 0.5 d0 of a wall particle; it stays a rigid body.
TEST(Solver3D, CylinderFallsFreelyThenEntersWaterWithoutLettingItIn) {
    Run3 r(cylinder_scene());
    const BodyModel<3>& m = r.prm.bodies[0];
    ASSERT_EQ(m.shape, BodyShape::Cylinder);
    const Real y0 = 0.2, v0 = -2.0, reach = r.prm.kernel.support();
    Real y_free = y0, v_free = v0;
    Real worst_fall = 0, fluid_to_body = 1e300, body_to_wall = 1e300, worst_rigid = 0;
    int dry_steps = 0;
    Index pushed = 0;  // fluid particles the safety net put back on the body (should be none)
    const Index a = m.particles.front(), b = m.particles.back();
    const Real ab0 = (r.s.particles.x[a] - r.s.particles.x[b]).norm();
    r.run_to(0.06, [&](const StepReport& rep) {
        pushed += rep.pushed_out;
        v_free -= 9.81 * rep.dt;
        y_free += v_free * rep.dt;
        const Particles<3>& pa = r.s.particles;
        const BodyState<3>& st = r.s.bodies[0];
        // dry: every body particle farther than the support from every fluid particle
        Real gap = 1e300;
        for (std::size_t i = 0; i < pa.size(); ++i) {
            if (pa.kind[i] == Kind::Fluid) {
                const Real d = body_signed_distance<3>(m, st, pa.x[i]);
                fluid_to_body = std::min(fluid_to_body, d);
                gap = std::min(gap, d);
            }
        }
        if (gap > reach) {  // no fluid in any body particle's support
            ++dry_steps;
            worst_fall = std::max(worst_fall, std::abs(st.centre.y() - y_free) / y0);
        }
        for (Index i : m.particles)
            for (std::size_t w = 0; w < pa.size(); ++w)
                if (pa.kind[w] == Kind::Wall)
                    body_to_wall = std::min(body_to_wall, (pa.x[i] - pa.x[w]).norm());
        worst_rigid = std::max(worst_rigid, std::abs((pa.x[a] - pa.x[b]).norm() - ab0));
    });
    std::printf(
        "%d dry steps, free-fall error %.2e; fluid to body >= %.3f d0, body to wall >= %.2f d0, y "
        "= %.4f m\n",
        dry_steps, worst_fall, fluid_to_body / r.prm.d0, body_to_wall / r.prm.d0,
        r.s.bodies[0].centre.y());
    EXPECT_GE(dry_steps, 5);
    EXPECT_LT(worst_fall, 1e-6);
    // the clearance holds without the safety net of keep_fluid_out_of_bodies()
    EXPECT_EQ(pushed, 0);
    EXPECT_GE(fluid_to_body, -0.5 * r.prm.d0);
    EXPECT_GE(body_to_wall, 0.5 * r.prm.d0);
    EXPECT_LT(worst_rigid, 1e-12);
    // it has entered the water (its bottom below the still level) and been slowed by it
    EXPECT_LT(r.s.bodies[0].centre.y() - m.radius, 0.1);
    EXPECT_GT(r.s.bodies[0].velocity.y(), v0 - 9.81 * 0.06);
}

// scenes/dam_break_3d_box.json (SPHERIC Test 2) at d0 = 0.08 m (1365 fluid particles), through
// the surge's impact on the box (0.45 s), the far wall (0.6 s) and the reflected wave's return
// over the box, to 2 s. Every step: no wall crossed (a crossing would throw), the fluid's
// pressure within 10 rho g H and its speed within 3 sqrt(2 g H) (the issue's bounds; at main
// before the fix the d0 = 0.04 run reached 1.4 MPa and 26 m/s and failed at 0.6-0.76 s), and its
// energy never above the start. bench/dam_break_3d_box.py runs the scene at 0.04 and 0.03 m.
TEST(Solver3D, DamBreakOntoABoxStaysInItsBounds) {
    const SceneSpec spec =
        load_scene(std::string(ISPH_SOURCE_DIR) + "/scenes/dam_break_3d_box.json", {"d0=0.08"});
    Params<3> prm = make_params<3>(spec);
    SimState<3> s = make_initial_state<3>(spec, prm);
    StepWorkspace<3> ws;
    initialise<3>(prm, s, ws);
    const Real H = 0.55, rgH = 1000.0 * 9.81 * H, u_lim = 3 * std::sqrt(2 * 9.81 * H);
    auto energy = [&] {
        return kinetic_energy<3>(s.particles) + potential_energy<3>(s.particles, prm.g);
    };
    const Real e0 = energy();
    const std::size_t n0 = s.particles.size();
    Real p_max = 0, u_max = 0, e_max = e0;
    int steps = 0;
    while (s.time < 2.0) {
        const StepReport r = advance<3>(prm, s, ws, 2.0);
        ++steps;
        p_max = std::max(p_max, r.p_max);
        u_max = std::max(u_max, r.u_max);
        e_max = std::max(e_max, energy());
    }
    std::printf(
        "box dam break d0 = 0.08 to 2 s: %d steps, p max %.2f rho g H, speed max %.2f "
        "3 sqrt(2gH), energy max - start %.2e of the start\n",
        steps, p_max / rgH, u_max / u_lim, (e_max - e0) / e0);
    EXPECT_EQ(s.particles.size(), n0);
    EXPECT_LE(p_max, 10 * rgH);
    EXPECT_LE(u_max, u_lim);
    EXPECT_LE(e_max, e0);
}

// 3D determinism: the same scene on 1 and 2 threads gives the same state, bit for bit
TEST(Solver3D, OneAndTwoThreadsGiveTheSameState) {
    const int saved = omp_get_max_threads();
    std::string hash[2];
    for (int k = 0; k < 2; ++k) {
        omp_set_num_threads(k + 1);
        Run3 r(cylinder_scene());
        r.run_to(0.035);  // through the impact (at t = 0.035 s the cylinder is in the water)
        hash[k] = state_hash<3>(r.s);
    }
    omp_set_num_threads(saved);
    EXPECT_EQ(hash[0], hash[1]);
}

// The walls' rows without the other walls (sim/step/particle_geometry.cpp, walls_apart): the
// cylinder's entry through the impact ends in the same bits as with the wall-wall pairs
// (Params::keep_wall_wall_pairs), and the list is smaller by exactly those pairs
TEST(Solver3D, WallRowsWithoutWallsChangeNoBit) {
    Run3 apart(cylinder_scene()), full(cylinder_scene());
    full.prm.keep_wall_wall_pairs = true;
    apart.run_to(0.035);
    full.run_to(0.035);
    EXPECT_EQ(state_hash<3>(apart.s), state_hash<3>(full.s));
    const Particles<3>& pa = full.s.particles;
    std::size_t ww = 0, ww_apart = 0;
    for (Index i = 0; i < static_cast<Index>(pa.size()); ++i) {
        if (pa.kind[i] != Kind::Wall) continue;
        for (Index k = full.ws.nbrs.begin(i); k < full.ws.nbrs.end(i); ++k)
            ww += pa.kind[full.ws.nbrs.j[k]] == Kind::Wall;
        for (Index k = apart.ws.nbrs.begin(i); k < apart.ws.nbrs.end(i); ++k)
            ww_apart += pa.kind[apart.ws.nbrs.j[k]] == Kind::Wall;
    }
    EXPECT_EQ(ww_apart, 0u);
    EXPECT_EQ(full.ws.nbrs.j.size() - apart.ws.nbrs.j.size(), ww);
    std::printf("[ measure ] %zu pairs, %zu of them wall-wall (%.0f%%)\n", full.ws.nbrs.j.size(),
                ww, 100.0 * ww / full.ws.nbrs.j.size());
    EXPECT_GT(ww, full.ws.nbrs.j.size() / 10);
}

// Before a 3D frame the app frees the step's pair list and PPE matrix (so that the renderer
// takes their place, StepWorkspace::release_pairs_and_matrix): the next step makes them again
// and the run goes on in the same bits, through the impact
TEST(Solver3D, FreeingThePairsAndMatrixBetweenStepsChangesNoBit) {
    Run3 freed(cylinder_scene()), kept(cylinder_scene());
    for (const Real t : {0.01, 0.02, 0.03, 0.035}) {
        freed.run_to(t);
        kept.run_to(t);
        freed.ws.release_pairs_and_matrix();
        EXPECT_EQ(freed.ws.nbrs.j.capacity(), 0u);
        EXPECT_EQ(freed.ws.ppe.A.val.capacity(), 0u);
    }
    EXPECT_EQ(state_hash<3>(freed.s), state_hash<3>(kept.s));
    EXPECT_GT(kept.ws.ppe.A.val.size(), 0u);
}

}  // namespace
}  // namespace isph::solver_3d_test
