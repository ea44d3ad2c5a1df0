// Rigid bodies (paper section 2.3): free fall, exact rigidity, rest in still water, flotation,
// sinking to the bed, determinism, and a dropped box that does not create energy.
#include "sim/bodies/rigid_body.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "body_run.hpp"
#include "run_scene.hpp"
#include "sim/scene/scene_builder.hpp"
#include "sim/scene/scene_loader.hpp"
#include "sim/state/probes.hpp"
#include "sim/step/isph_step.hpp"

namespace isph::rigid_body_test {
namespace {

// BodyRun and fixed_body_scene: body_run.hpp

TEST(RigidBody, FixedSubmergedBodyLeavesStillWaterAtRest) {
    for (double ratio : {1.0, 0.5, 2.0}) {
        BodyRun r(fixed_body_scene(ratio));
        r.run_to(0.5);
        const Real scale = std::sqrt(9.81 * 0.2);
        std::printf("ratio %.1f: max fluid speed %.3e sqrt(gH) after 0.5 s, force %.2f N/m\n",
                    ratio, r.fluid_speed_max() / scale, r.s.bodies[0].force.y());
        EXPECT_LT(r.fluid_speed_max(), 1e-3 * scale) << "density ratio " << ratio;
    }
}

std::string with_body_box(std::string t, const std::string& lo, const std::string& hi) {
    t.replace(t.find("[0.4, 0.05]"), 11, lo);
    t.replace(t.find("[0.6, 0.15]"), 11, hi);
    return t;
}

// a fixed body through the free surface: the water still stays at rest, and the force on the
// body is the buoyancy of its wet part, rho0 g (0.2 m x 0.05 m)
TEST(RigidBody, FixedBodyThroughTheSurfaceLeavesStillWaterAtRest) {
    BodyRun r(with_body_box(fixed_body_scene(0.5), "[0.4, 0.15]", "[0.6, 0.25]"));
    r.run_to(0.5);
    const Real scale = std::sqrt(9.81 * 0.2);
    EXPECT_LT(r.fluid_speed_max(), 1e-3 * scale);
    EXPECT_NEAR(r.s.bodies[0].force.y(), 1000.0 * 9.81 * 0.2 * 0.05, 0.005 * 98.1);
    EXPECT_GT(r.s.bodies[0].force.y(), 0.0);
}

// each body takes its own model: under the paper's passive solid as the scene's default
// (method.hydrostatic_bodies false), the same fixed body through the surface with
// "hydrostatic": true keeps the water at rest, as above. As the passive solid, its column's
// pressure (rho_b g from its top) exceeds the water's beside its faces (rho0 g from the surface),
// and pushes the water along them: measured 0.17 m/s at the waterline 0.05 s in, 120 times the
// bound. And the other way round: the stabilised default with "hydrostatic": false on the body.
TEST(RigidBody, EachBodyKeepsItsOwnModel) {
    const Real scale = std::sqrt(9.81 * 0.2);
    std::string t = with_body_box(fixed_body_scene(0.5), "[0.4, 0.15]", "[0.6, 0.25]");
    t.replace(t.find("\"motion\""), 8, "\"hydrostatic\": true, \"motion\"");
    t.replace(t.find("\"time\""), 6, "\"method\": {\"hydrostatic_bodies\": false}, \"time\"");
    BodyRun held(t);
    ASSERT_FALSE(held.prm.hydrostatic_bodies);
    ASSERT_TRUE(held.prm.bodies[0].hydrostatic);
    held.run_to(0.5);
    EXPECT_LT(held.fluid_speed_max(), 1e-3 * scale);
    EXPECT_NEAR(held.s.bodies[0].force.y(), 1000.0 * 9.81 * 0.2 * 0.05, 0.005 * 98.1);

    std::string u = with_body_box(fixed_body_scene(0.5), "[0.4, 0.15]", "[0.6, 0.25]");
    u.replace(u.find("\"motion\""), 8, "\"hydrostatic\": false, \"motion\"");
    BodyRun passive(u);
    ASSERT_TRUE(passive.prm.hydrostatic_bodies);
    ASSERT_FALSE(passive.prm.bodies[0].hydrostatic);
    passive.run_to(0.05);
    std::printf(
        "[ measure ] fixed float: max fluid speed %.2e m/s (hydrostatic, 0.5 s), %.3f m/s "
        "(passive solid, 0.05 s)\n",
        held.fluid_speed_max(), passive.fluid_speed_max());
    EXPECT_GT(passive.fluid_speed_max(), 0.05) << "the body did not take the passive solid";
}

// both models in one scene: a passive-solid float held in one tank, whose face flow stirs the
// water beside it, and a hydrostatic float held in a second tank. Each pair is treated by its
// own body's model (the PPE's weights and the correction step's pair density), so the water
// beside the hydrostatic float stays at rest while the passive one's moves. Two tanks and no
// shifting: shifting scales with the scene's largest speed (Lind et al. 2012), so the passive
// float's flow would shift the other float's surface particles too (1.6e-3 m/s at 0.1 s), and in
// one tank its flow reaches the other float through the water (2e-5 m/s at 0.1 s, shifting off).
// Measured after 0.1 s: 4.7e-10 m/s in the hydrostatic float's tank, 0.11 m/s in the passive
// one's. With the correction step's density-weighted gradient applied to every pair across a
// density jump, as when one model served the whole scene, it measured 8.6e-2 m/s. (The PPE's
// weights on the fluid's rows, harmonic or arithmetic, do not change this rest state.)
TEST(RigidBody, MixedModelsKeepTheirOwnPairs) {
    BodyRun r(R"({"dimension": 2, "domain": {"min": [-0.1, -0.1], "max": [2.1, 0.6]}, "d0": 0.01,
      "fluid": [{"box": {"min": [0, 0], "max": [0.8, 0.2]}}, {"box": {"min": [1.2, 0], "max": [2.0, 0.2]}}],
      "walls": [{"type": "tank", "min": [0, 0], "max": [0.8, 0.45]},
                {"type": "tank", "min": [1.2, 0], "max": [2.0, 0.45]}],
      "method": {"shifting": {"enabled": false}},
      "bodies": [{"name": "passive", "box": {"min": [0.3, 0.15], "max": [0.5, 0.25]},
                  "density_ratio": 0.5, "motion": "prescribed", "hydrostatic": false},
                 {"name": "hydrostatic", "box": {"min": [1.5, 0.15], "max": [1.7, 0.25]},
                  "density_ratio": 0.5, "motion": "prescribed"}],
      "time": {"end": 1.0, "output_interval": 0.1}})");
    r.run_to(0.1);
    auto speed_near = [&](Real x_lo, Real x_hi) {
        Real m = 0;
        for (std::size_t i = 0; i < r.s.particles.size(); ++i) {
            const Vec<2>& x = r.s.particles.x[i];
            if (r.s.particles.kind[i] == Kind::Fluid && x[0] > x_lo && x[0] < x_hi)
                m = std::max(m, r.s.particles.u[i].norm());
        }
        return m;
    };
    const Real near_hydrostatic = speed_near(1.2, 2.0), near_passive = speed_near(0.0, 0.8);
    std::printf(
        "[ measure ] after 0.1 s: %.2e m/s beside the hydrostatic float, %.3f m/s beside "
        "the passive one\n",
        near_hydrostatic, near_passive);
    EXPECT_LT(near_hydrostatic, 1e-6 * std::sqrt(9.81 * 0.2));
    EXPECT_GT(near_passive, 0.05);
    EXPECT_NEAR(r.s.bodies[1].force.y(), 1000.0 * 9.81 * 0.2 * 0.05, 0.005 * 98.1);
}

// Archimedes: a free body of density ratio 0.5 placed at a draft of half its height stays there
// (the issue's bound: within 3% of half its height), and its hydrodynamic force is its weight
TEST(RigidBody, FloatingBodyHoldsItsArchimedesDraft) {
    std::string t = with_body_box(fixed_body_scene(0.5), "[0.4, 0.15]", "[0.6, 0.25]");
    t.replace(t.find("\"prescribed\""), 12, "\"free\"");
    BodyRun r(t);
    Real worst = 0;
    r.run_to(1.0, [&](const StepReport&) {
        const Real draft = 0.2 - (r.s.bodies[0].centre.y() - 0.05);
        worst = std::max(worst, std::abs(draft - 0.05));
    });
    EXPECT_LT(worst, 0.03 * 0.05);
    const Real weight = 0.5 * 1000.0 * 0.2 * 0.1 * 9.81;
    EXPECT_NEAR(r.s.bodies[0].force.y(), weight, 0.005 * weight);
    EXPECT_LT(std::abs(r.s.bodies[0].orientation), 1e-6);
}

// The roll of that floating box (metacentric height KB + BM - KG = 0.025 + 0.067 - 0.05 =
// 0.042 m), kicked with omega0 = 0.05 rad/s: it rocks about upright with about the amplitude
// omega0 / omega_n, omega_n = sqrt(g GM) / k = 9.9 rad/s without the water's added inertia
// (k^2 = (B^2 + H^2) / 12), so 5.0 mrad. Measured: 4.5-4.7 mrad, back through zero at 0.35 s.
// Bounds: 0.5-1.5 times 5.0 mrad over 1.5 s, back through zero before 0.5 s. Without the
// waterline's moment (move_rigid_bodies) the buoyancy acted at a point fixed in the body, below
// its centre of mass, and the box rolled away: 72 mrad by 0.5 s.
TEST(RigidBody, KickedFloatRocksAboutUpright) {
    std::string t = with_body_box(fixed_body_scene(0.5), "[0.4, 0.15]", "[0.6, 0.25]");
    t.replace(t.find("\"prescribed\""), 12, "\"free\", \"angular_velocity\": 0.05");
    BodyRun r(t);
    ASSERT_TRUE(r.prm.hydrostatic_bodies);
    const Real B = 0.2, H = 0.1, GM = 0.025 + B * B / (12 * 0.05) - 0.05;
    const Real amplitude = 0.05 / (std::sqrt(9.81 * GM) / std::sqrt((B * B + H * H) / 12));
    Real worst = 0, back = -1;
    r.run_to(1.5, [&](const StepReport&) {
        const Real a = r.s.bodies[0].orientation;
        worst = std::max(worst, std::abs(a));
        if (back < 0 && a < 0) back = r.s.time;
    });
    std::printf(
        "[ measure ] kicked float: largest tilt %.2f mrad (omega0 / omega_n %.2f), back "
        "through zero at %.3f s\n",
        1e3 * worst, 1e3 * amplitude, back);
    EXPECT_LT(worst, 1.5 * amplitude) << "rolls away from upright";
    EXPECT_GT(worst, 0.5 * amplitude);
    EXPECT_GT(back, 0.0) << "never came back through upright";
    EXPECT_LT(back, 0.5);
}

// the closest approach, over a run, of a fluid particle to a body's box (signed distance from the
// box surface: negative inside; the box is the lattice cells of its particles, so a fluid
// particle deeper than d0/2 has crossed the outer particle layer) and of a body particle to a
// wall particle
struct Clearances {
    Real fluid_to_body = std::numeric_limits<Real>::infinity();
    Real body_to_wall = std::numeric_limits<Real>::infinity();
    void sample(const BodyRun& r) {
        const Particles<2>& pa = r.s.particles;
        for (std::size_t i = 0; i < pa.size(); ++i) {
            if (pa.kind[i] == Kind::Fluid)
                for (std::size_t b = 0; b < r.prm.bodies.size(); ++b)
                    fluid_to_body =
                        std::min(fluid_to_body,
                                 body_signed_distance<2>(r.prm.bodies[b], r.s.bodies[b], pa.x[i]));
            if (pa.kind[i] != Kind::Solid) continue;
            for (std::size_t w = 0; w < pa.size(); ++w)
                if (pa.kind[w] == Kind::Wall)
                    body_to_wall = std::min(body_to_wall, (pa.x[i] - pa.x[w]).norm());
        }
    }
};

// Issue 4's flotation: a box of density ratio 0.5 released with its bottom on the surface of
// still water (scenes/floating_box.json: a 3 m tank, d0 = 0.01 m) sinks, heaves and settles to
// its Archimedes draft, half its height, below the level its displaced water raises. The sponge
// layers take out the waves it radiates; half-spacing surface pressure puts P = 0 on the water's
// edge. Measured, with the stabilised preset's velocity filter (eps 0.4 every 4th step): mean
// draft over 2-3 s 50.19 mm (+0.38%), spread 2.0 mm. Without the filter 48.9 mm (-2.2%), spread
// 2.0 mm (1.1 mm before the pair list dropped |r| and dW/dr, which changed only round-off: the
// heave is that sensitive; stepping straight to 3 s, without the output landings: 49.95 mm and
// 2.3 mm; at the PPE tolerance 1e-6 the spread is 2.9 mm, so the scene keeps 1e-9). The float
// never comes quite to rest: from 3 s to 8 s its draft spans 0.9-1.8 mm in each second with the
// filter and 0.9-3.1 mm without (bash bench/float_settling.sh), so 2.5 mm over 2-3 s is near
// that floor. Each part is needed (measured without the filter): with P = 0 at the surface
// particles (surface_pressure "zero") 53.6 mm (+7.3%), spread 4.2 mm; without the sponges the
// reflected waves keep it bobbing, 36.7-63.6 mm. No fluid crosses the body's outer layer and
// the body keeps clear of the walls, after every step.
TEST(RigidBody, ReleasedFloatSettlesToItsArchimedesDraft) {
    BodyRun r(load_scene(std::string(ISPH_SOURCE_DIR) + "/scenes/floating_box.json"));
    const Real L = 3.0, depth = 0.2, B = 0.2, H = 0.1, ratio = 0.5;
    const Real level = (L * depth + ratio * B * H) / L;  // water plus what the box displaces
    Clearances c;
    Real sum = 0, lo = 1e9, hi = -1e9, tilt = 0;
    int samples = 0;
    // the steps land on the scene's output times, as in `isph-render scenes/floating_box.json`
    for (int k = 1; k <= 150; ++k) {
        r.run_to(k * r.spec.time.output_interval, [&](const StepReport&) {
            c.sample(r);
            const BodyState<2>& b = r.s.bodies[0];
            tilt = std::max(tilt, std::abs(b.orientation));
            if (r.s.time < 2.0) return;  // about three heave periods to settle
            const Real draft = level - (b.centre.y() - 0.5 * H);
            sum += draft;
            lo = std::min(lo, draft);
            hi = std::max(hi, draft);
            ++samples;
        });
    }
    ASSERT_DOUBLE_EQ(r.s.time, 3.0);
    const Real mean = sum / samples;
    std::printf(
        "[ measure ] draft over 2-3 s: mean %.2f mm (%+.2f%%), %.2f-%.2f mm; tilt %.4f rad\n",
        1e3 * mean, 100 * (mean / (0.5 * H) - 1), 1e3 * lo, 1e3 * hi, tilt);
    EXPECT_NEAR(mean, 0.5 * H, 0.03 * 0.5 * H) << "settled draft within 3% of half the height";
    EXPECT_LT(hi - lo, 0.05 * 0.5 * H) << "still heaving: not settled";
    EXPECT_LT(tilt, 0.05) << "upright";
    EXPECT_GE(c.fluid_to_body, -0.5 * r.prm.d0)
        << "a fluid particle crossed the body's outer layer";
    EXPECT_GE(c.body_to_wall, 0.5 * r.prm.d0);
}

// a box of density ratio 2 released in the water sinks, lands on the bed and rests there: the
// contact holds its bottom particle row d0 above the floor's top layer (its box on the floor,
// centre at half its height), the water around it settles, and the fluid's force on it is
// its buoyancy rho0 g V; no fluid particle crosses the body's outer particle layer and no body
// particle comes closer than 0.5 d0 to a wall particle, after any step
TEST(RigidBody, HeavyBodySinksToTheBedAndRests) {
    std::string t = with_body_box(fixed_body_scene(2.0), "[0.4, 0.08]", "[0.6, 0.14]");
    t.replace(t.find("\"prescribed\""), 12, "\"free\"");
    BodyRun r(t);
    Clearances c;
    Index pushed = 0, steps = 0;
    r.run_to(1.5, [&](const StepReport& rep) {
        c.sample(r);
        pushed += rep.pushed_out;
        ++steps;
    });
    const BodyState<2>& b = r.s.bodies[0];
    EXPECT_NEAR(b.centre.y(), 0.03, 0.01 * 0.01) << "on the bed: centre at half the box height";
    EXPECT_LT(b.velocity.norm(), 1e-3 * std::sqrt(9.81 * 0.2));
    EXPECT_LT(std::abs(b.orientation), 1e-3);
    const Real buoyancy = 1000.0 * 9.81 * 0.2 * 0.06;
    EXPECT_NEAR(b.force.y(), buoyancy, 0.05 * buoyancy);
    EXPECT_GE(c.fluid_to_body, -0.5 * 0.01) << "a fluid particle crossed the body's outer layer";
    // the safety net that puts fluid back on the surface (keep_fluid_out_of_bodies) is for
    // the odd particle cutting a corner: measured 0.0x per step here
    const Real per_step = static_cast<Real>(pushed) / static_cast<Real>(steps);
    std::printf("[ measure ] %lld fluid particles put back on the body over %lld steps\n",
                static_cast<long long>(pushed), static_cast<long long>(steps));
    EXPECT_LT(per_step, 0.5);
    EXPECT_GE(c.body_to_wall, 0.5 * 0.01 - 1e-12);
}

// Scott Russell's drop in small: a box of density ratio 2 released with its bottom at the
// still-water level against the left wall, moving vertically, lands on the bed. The total energy
// (fluid and box, kinetic and potential) can only fall: the drop hands the box's potential
// energy to the water, and viscosity and the landing take some out. Measured (d0 = 0.01 m,
// 0.45 s): the paper's passive solid keeps it; the hydrostatic-body model lets the water gain
// several times what the box loses (the box feels too little of the pressure it makes under
// it), so scenes/scott_russell.json uses the paper's model.
double drop_energy(const BodyRun& r) {
    const double fluid =
        kinetic_energy<2>(r.s.particles) + potential_energy<2>(r.s.particles, r.prm.g);
    const BodyState<2>& b = r.s.bodies[0];
    return fluid + r.prm.bodies[0].mass * (0.5 * b.velocity.squaredNorm() - r.prm.g.dot(b.centre));
}

double drop_energy_gain(bool hydrostatic_bodies, double* released) {
    BodyRun r(std::string(R"({"dimension": 2, "domain": {"min": [-0.1, -0.1], "max": [1.1, 1.0]},
      "d0": 0.01, "fluid": [{"box": {"min": [0, 0], "max": [1.0, 0.2]}}],
      "walls": [{"type": "tank", "min": [0, 0], "max": [1.0, 0.6]}],
      "bodies": [{"name": "drop", "box": {"min": [0.0, 0.2], "max": [0.15, 0.4]},
                  "density_ratio": 2.0, "motion": "vertical"}],
      "method": {"hydrostatic_bodies": )") +
              (hydrostatic_bodies ? "true" : "false") + R"(},
      "time": {"end": 1.0, "output_interval": 0.05}})");
    const double e0 = drop_energy(r);
    double gain = 0;
    for (int k = 1; k <= 9; ++k) {
        r.run_to(0.05 * k);
        gain = std::max(gain, drop_energy(r) - e0);
    }
    // the box's potential energy down to the bed
    *released = r.prm.bodies[0].mass * r.prm.g.norm() * 0.2;
    return gain;
}

TEST(RigidBody, DroppedBoxHandsItsEnergyToTheWaterWithoutMakingAny) {
    double released = 0;
    const double gain = drop_energy_gain(false, &released);
    std::printf("[ measure ] passive solid: largest energy gain %.3g J/m of %.3g J/m released\n",
                gain, released);
    EXPECT_LE(gain, 0.01 * released);
    const double gain_hydrostatic = drop_energy_gain(true, &released);
    std::printf(
        "[ measure ] hydrostatic bodies: largest energy gain %.3g J/m (not asserted: the "
        "known defect this test's scene avoids)\n",
        gain_hydrostatic);
}

// a body in an empty tank falls freely: against the time integrator's own free fall (the
// fluid's semi-implicit Euler, v += g dt, x += v dt) to round-off, and against y0 - g t^2 / 2
// within that scheme's error g t dt_max / 2
TEST(RigidBody, BodyInAnEmptyTankFallsFreely) {
    BodyRun r(R"({"dimension": 2, "domain": {"min": [-0.1, -0.1], "max": [1.1, 1.6]}, "d0": 0.01,
      "fluid": [], "walls": [{"type": "tank", "min": [0, 0], "max": [1.0, 1.5]}],
      "bodies": [{"name": "b", "box": {"min": [0.4, 1.0], "max": [0.6, 1.1]}, "density_ratio": 2.0}],
      "time": {"end": 0.3, "output_interval": 0.1, "dt_max": 0.002}})");
    const Real y0 = r.s.bodies[0].centre.y();
    Real v = 0, y = y0, t = 0;
    r.run_to(0.3, [&](const StepReport& rep) {
        v -= 9.81 * rep.dt;
        y += v * rep.dt;
        t += rep.dt;
    });
    const Real yc = r.s.bodies[0].centre.y();
    EXPECT_NEAR(yc, y, 1e-6 * (y0 - y));
    EXPECT_NEAR(r.s.bodies[0].velocity.y(), -9.81 * 0.3, 1e-9);
    EXPECT_NEAR(yc, y0 - 0.5 * 9.81 * 0.09, 0.5 * 9.81 * 0.3 * 0.002 + 1e-12);
    EXPECT_LT(r.s.bodies[0].force.norm(), 1e-9 * 2000.0 * 0.02 * 9.81)
        << "no pressure may act on a body in air";
}

// rigid motion is exact: a free body thrown and spinning in an empty tank keeps every pairwise
// distance of its particles to round-off after every step, and (no torque in free flight) its
// angular velocity
TEST(RigidBody, RigidMotionIsExact) {
    BodyRun r(R"({"dimension": 2, "domain": {"min": [-0.1, -0.1], "max": [2.1, 2.6]}, "d0": 0.01,
      "fluid": [], "walls": [{"type": "tank", "min": [0, 0], "max": [2.0, 2.5]}],
      "bodies": [{"name": "b", "box": {"min": [0.9, 1.5], "max": [1.1, 1.56]}, "density_ratio": 1.0,
                  "velocity": [0.5, 1.0], "angular_velocity": 12.0}],
      "time": {"end": 0.3, "output_interval": 0.1, "dt_max": 0.002}})");
    const BodyModel<2>& body = r.prm.bodies[0];
    const Particles<2>& pa = r.s.particles;
    std::vector<Real> d_initial;
    for (std::size_t a = 0; a < body.particles.size(); a += 3)
        for (std::size_t b = a + 1; b < body.particles.size(); b += 5)
            d_initial.push_back((pa.x[body.particles[a]] - pa.x[body.particles[b]]).norm());
    Real worst = 0;
    r.run_to(0.3, [&](const StepReport&) {
        std::size_t k = 0;
        for (std::size_t a = 0; a < body.particles.size(); a += 3)
            for (std::size_t b = a + 1; b < body.particles.size(); b += 5)
                worst = std::max(
                    worst, std::abs((pa.x[body.particles[a]] - pa.x[body.particles[b]]).norm() -
                                    d_initial[k++]));
    });
    EXPECT_LT(worst, 1e-13);
    EXPECT_NEAR(r.s.bodies[0].omega, 12.0, 1e-9);
    EXPECT_NEAR(r.s.bodies[0].orientation, 12.0 * 0.3, 1e-9);
}

// 1 and 2 threads give the same state with a body moving in the water
TEST(RigidBody, OneAndTwoThreadsAreBitIdentical) {
    std::string t = with_body_box(fixed_body_scene(0.5), "[0.4, 0.2]", "[0.6, 0.3]");
    t.replace(t.find("\"prescribed\""), 12, "\"free\"");
    std::uint64_t h[2];
    Vec<2> c[2];
    for (int threads : {1, 2}) {
        omp_set_num_threads(threads);
        BodyRun r(t);
        r.run_to(0.15);
        h[threads - 1] = test::state_hash(r.s);
        c[threads - 1] = r.s.bodies[0].centre;
    }
    omp_set_num_threads(2);
    EXPECT_EQ(h[0], h[1]);
    EXPECT_EQ(c[0], c[1]);
    EXPECT_LT(c[0].y(), 0.25) << "the body released at the surface must have sunk in";
}

}  // namespace
}  // namespace isph::rigid_body_test
