// Goring's solitary-wave paddle (sim/model/wave_paddle.hpp) against its exact integral, the stroke
// S = sqrt(16 H d / 3) and the reference parameters of data/reference/
// solitary_goring_paddle_DERIVED.csv; and the moving wall it drives.
#include "sim/model/wave_paddle.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "run_scene.hpp"
#include "sim/boundaries/wall_leak.hpp"
#include "sim/state/diagnostics.hpp"

namespace isph::wave_paddle_test {
namespace {

struct GoringRow {
    double d, H, k, c, S, T;
};

std::vector<GoringRow> read_goring(const std::string& path) {
    std::ifstream in(path);
    std::vector<GoringRow> rows;
    std::string line;
    bool header = true;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        if (header) {
            header = false;
            continue;
        }
        std::stringstream ss(line);
        std::string cell;
        std::vector<std::string> c;
        while (std::getline(ss, cell, ',')) c.push_back(cell);
        if (c.size() < 8) continue;
        rows.push_back({std::stod(c[1]), std::stod(c[2]), std::stod(c[4]), std::stod(c[5]),
                        std::stod(c[6]), std::stod(c[7])});
    }
    return rows;
}

// the reference's parameters, printed to 4 decimals: k, c, S to 5e-4 relative, T_G to 1e-3
TEST(WavePaddle, ParametersMatchTheReferenceTable) {
    const auto rows =
        read_goring(std::string(ISPH_REFERENCE_DIR) + "/solitary_goring_paddle_DERIVED.csv");
    ASSERT_EQ(rows.size(), 7u) << "reference table not found under " << ISPH_REFERENCE_DIR;
    for (const GoringRow& r : rows) {
        const SolitaryWave w{r.H, r.d, 9.81};
        EXPECT_NEAR(w.k(), r.k, 5e-4 * r.k) << "H/d " << r.H / r.d;
        EXPECT_NEAR(w.celerity(), r.c, 5e-4 * r.c) << "H/d " << r.H / r.d;
        EXPECT_NEAR(w.stroke(), r.S, 5e-4 * r.S) << "H/d " << r.H / r.d;
        EXPECT_NEAR(w.stroke(), std::sqrt(16.0 * r.H * r.d / 3.0), 1e-12);
        EXPECT_NEAR(w.duration(), r.T, 1e-3 * r.T) << "H/d " << r.H / r.d;
    }
}

// RK4 at the solver's table step against the exact implicit integral, to 1e-9 m. The paddle
// starts at theta0 = -(3.8 + H/d) and by 2 T_G theta is past 9, so it has moved
// (S / 2) (1 + tanh(3.8 + H/d)) to 1e-6 S: within 0.1% of the stroke S, which it only reaches as
// t -> infinity
TEST(WavePaddle, IntegratedTrajectoryMatchesTheExactIntegralAndTheStroke) {
    for (double hd = 0.1; hd < 0.75; hd += 0.1) {
        const SolitaryWave w{hd * 0.3, 0.3, 9.81};
        const double T = 2.0 * w.duration();
        const PaddleTrajectory traj(w, T, static_cast<int>(T / 1e-4));
        double worst = 0;
        for (int n = 0; n <= 997; ++n) {
            const double t = T * n / 997.0;  // off the table's nodes: the interpolant is tested too
            worst = std::max(worst, std::abs(traj.displacement(t) - w.exact_displacement(t)));
        }
        EXPECT_LT(worst, 1e-9) << "H/d " << hd;
        EXPECT_NEAR(traj.displacement(T), 0.5 * w.stroke() * (1.0 + std::tanh(3.8 + hd)),
                    1e-6 * w.stroke())
            << "H/d " << hd;
        EXPECT_NEAR(traj.displacement(T), w.stroke(), 1e-3 * w.stroke()) << "H/d " << hd;
        // monotone: the piston only pushes
        for (int n = 1; n <= 500; ++n)
            ASSERT_GE(traj.displacement(T * n / 500.0), traj.displacement(T * (n - 1) / 500.0));
    }
}

// the law itself, read back from the interpolated trajectory: dX/dt (d + eta(X, t)) = c eta(X, t)
TEST(WavePaddle, PaddleMovesWithTheDepthAveragedVelocityOfTheWave) {
    for (double hd : {0.1, 0.4, 0.7}) {
        const SolitaryWave w{hd * 0.3, 0.3, 9.81};
        const double T = 2.0 * w.duration();
        const PaddleTrajectory traj(w, T, static_cast<int>(T / 1e-4));
        double worst = 0;
        for (int n = 1; n < 1000; ++n) {
            const double t = T * n / 1000.0 + 1.234e-5;
            const double X = traj.displacement(t), eta = w.eta(X, t);
            worst = std::max(worst, std::abs(traj.velocity(t) * (w.d + eta) - w.celerity() * eta));
        }
        // relative to the largest flux c H
        EXPECT_LT(worst / (w.celerity() * w.H), 1e-6) << "H/d " << hd;
        // at the crest (c (t - t_c) = X(t), by fixed point) the paddle moves at c H / (d + H)
        double tc = w.crest_time();
        for (int it = 0; it < 100; ++it) tc = w.crest_time() + traj.displacement(tc) / w.celerity();
        EXPECT_NEAR(traj.velocity(tc), w.celerity() * w.H / (w.d + w.H),
                    1e-6 * w.celerity() * w.H / (w.d + w.H));
    }
}

// scenes/wave_paddle.json shortened to a 2 m tank (beach from 1.7 m) at d0 = 0.02 m
std::vector<std::string> short_tank(double hd) {
    return {"d0=0.02",
            "wave.H_over_d=" + std::to_string(hd),
            "domain.max=[2.3, 1.6]",
            "fluid.0.box.max=[2.0, 0.3]",
            "walls.0.max=[2.0, 1.2]",
            "walls.1.min=[1.7, 0.0]",
            "walls.1.max=[2.0, 1.0]",
            "walls.1.toe_x=1.7",
            "probes=[]",
            "figure.times=[1.0]"};
}

// the 45-degree beach on the fluid's lattice: every node is fluid or wall, never both (no two
// particles closer than d0 near the beach), no fluid below the line, every slope dummy carries
// the line's normal and lies within the dummy layers' depth
TEST(WavePaddle, BeachKeepsTheLatticeWhole) {
    test::Run2 run("wave_paddle.json", short_tank(0.4));
    const Particles<2>& pa = run.s.particles;
    const double d0 = run.prm.d0, s2 = std::sqrt(0.5);
    const int layers = 4;  // ceil(3 h / d0) at h = 1.3 d0
    std::vector<std::size_t> near;
    int slope = 0;
    for (std::size_t i = 0; i < pa.size(); ++i) {
        const double above = -(pa.x[i][0] - 1.7) * s2 + pa.x[i][1] * s2;  // height over the line
        if (pa.kind[i] == Kind::Wall && pa.body[i] == 1) {
            ++slope;
            EXPECT_NEAR(pa.n_wall[i][0], -s2, 1e-15);
            EXPECT_NEAR(pa.n_wall[i][1], s2, 1e-15);
            EXPECT_LE(above, 1e-9 * d0);
            EXPECT_GT(above, -layers * d0);
        }
        if (pa.kind[i] == Kind::Fluid && pa.x[i][0] > 1.7) {
            EXPECT_GE(above, 0.5 * d0) << i;
        }
        if (pa.x[i][0] > 1.5) near.push_back(i);
    }
    EXPECT_GT(slope, 0);
    double closest = 1e300;
    for (std::size_t a = 0; a < near.size(); ++a)
        for (std::size_t b = a + 1; b < near.size(); ++b)
            if (pa.kind[near[a]] != Kind::Wall || pa.kind[near[b]] != Kind::Wall)
                closest = std::min(closest, (pa.x[near[a]] - pa.x[near[b]]).norm());
    EXPECT_GE(closest, d0 * (1 - 1e-9));
}

// the leak detector the runs report (run.json fluid_inside_walls_max): fluid in a tank's wall, in
// the paddle where it has moved to, under the beach's line, counts; fluid in the water or
// splashed over the tank's top does not
TEST(WavePaddle, FluidInsideAWallIsCounted) {
    test::Run2 run("wave_paddle.json", short_tank(0.4));
    EXPECT_EQ(fluid_inside_walls<2>(run.prm, run.s.particles, 0.0).count, 0);
    const double t = 1.0, X = run.prm.moving_walls[0].trajectory.displacement(t);
    ASSERT_GT(X, 0.05);
    Particles<2> pa;
    auto count = [&](double x, double y) {
        pa = Particles<2>();
        pa.add(Vec<2>(x, y), Vec<2>::Zero(), 0.1, 1000, Kind::Fluid, -1);
        return fluid_inside_walls<2>(run.prm, pa, t).count;
    };
    EXPECT_EQ(count(1.0, 0.1), 0);       // water
    EXPECT_EQ(count(1.0, -0.005), 1);    // in the bed
    EXPECT_EQ(count(2.05, 0.5), 1);      // in the right wall
    EXPECT_EQ(count(2.05, 1.3), 0);      // over the tank's top
    EXPECT_EQ(count(X - 0.02, 0.2), 1);  // in the paddle, where it is at t
    EXPECT_EQ(count(X + 0.01, 0.2), 0);  // in front of it
    EXPECT_EQ(count(1.9, 0.15), 1);      // under the beach (its line is at 0.2 there)
    EXPECT_EQ(count(1.9, 0.25), 0);      // on it
}

// the highest wave, the fastest paddle (0.92 m/s at the crest): through the whole stroke the
// paddle's particles are where its trajectory says, and no fluid gets behind its face
TEST(WavePaddle, MovingWallFollowsItsTrajectoryAndLetsNoFluidThrough) {
    test::Run2 run("wave_paddle.json", short_tank(0.7));
    ASSERT_EQ(run.prm.moving_walls.size(), 1u);
    const MovingWall<2>& w = run.prm.moving_walls[0];
    const SolitaryWave wave = solitary_wave(run.spec);
    ASSERT_GT(w.particles.size(), 0u);
    const double T = wave.duration() + 0.3;
    int steps = 0;
    double min_gap = 1e300;  // fluid x minus the paddle face, over all steps [m]
    while (run.s.time < T) {
        const StepReport r = advance<2>(run.prm, run.s, run.ws, T);  // one step
        ++steps;
        ASSERT_EQ(r.inside_walls, 0) << "step " << steps;
        const double X = w.trajectory.displacement(run.s.time);
        for (std::size_t k = 0; k < w.particles.size(); ++k)
            ASSERT_EQ(run.s.particles.x[w.particles[k]][0], w.x0[k][0] + X) << "step " << steps;
        const double face = X;  // the paddle's face starts at x = 0
        for (std::size_t i = 0; i < run.s.particles.size(); ++i)
            if (run.s.particles.kind[i] == Kind::Fluid)
                min_gap = std::min(min_gap, run.s.particles.x[i][0] - face);
        ASSERT_GT(min_gap, 0.0) << "fluid behind the paddle at step " << steps
                                << ", t = " << run.s.time;
    }
    // it has pushed (nearly) the whole stroke: X(T_G) = 0.9957 S at H/d 0.7
    EXPECT_GT(w.trajectory.displacement(run.s.time), 0.99 * wave.stroke());
    std::printf("[ paddle   ] H/d 0.7, %d steps, closest fluid to the face %.3f d0\n", steps,
                min_gap / run.prm.d0);
}

}  // namespace
}  // namespace isph::wave_paddle_test
