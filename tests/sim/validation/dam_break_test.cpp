// Dam break against Martin & Moyce (1952), d0 = a/40 (reference/dam_break_martin_moyce.csv).
// Acceptance: surge front Z = x/a against T = t sqrt(2 g / a) within 5% RMS over 0.8 <= T <= 2.5
// after one best-fit time shift |dT| <= 0.3; closest pair >= 0.1 d0 throughout; no particle
// lost or inside a wall.
#include <gtest/gtest.h>

#include <cmath>

#include "run_scene.hpp"
#include "sim/state/front_error.hpp"
#include "sim/state/probes.hpp"

namespace isph::dam_break_test {
namespace {

TEST(DamBreak, SurgeFrontMatchesMartinMoyceAtA40) {
    const std::vector<FrontSample> ref =
        read_martin_moyce(std::string(ISPH_REFERENCE_DIR) + "/dam_break_martin_moyce.csv");
    ASSERT_GE(ref.size(), 10u) << "reference data not found under " << ISPH_REFERENCE_DIR;
    test::Run2 r("dam_break.json", {"time.end=0.3", "figure.times=[0.1, 0.2, 0.3]"});
    const double a = 0.2, g = 9.81, tank = 1.0;
    ASSERT_NEAR(r.prm.d0, a / 40, 1e-12);
    const double Tscale = std::sqrt(2 * g / a);
    const std::size_t n0 = r.s.particles.size();
    std::vector<FrontSample> sim{{0.0, 1.0}};
    for (int k = 1; k <= 110; ++k) {
        const double t = k * 0.0025;  // to T = 2.72
        r.run_to(t);
        const std::optional<Real> front = surge_front<2>(r.s.particles, r.prm.d0);
        ASSERT_TRUE(front.has_value());
        sim.push_back({t * Tscale, *front / a});
        for (std::size_t i = 0; i < r.s.particles.size(); ++i) {
            if (r.s.particles.kind[i] != Kind::Fluid) continue;
            const Vec<2>& x = r.s.particles.x[i];
            ASSERT_TRUE(x[0] >= 0 && x[0] <= tank && x[1] >= 0)
                << "fluid particle " << i << " inside a wall at t = " << t << ": (" << x[0] << ", "
                << x[1] << ")";
        }
    }
    EXPECT_EQ(r.s.particles.size(), n0);
    EXPECT_GE(r.closest_pair, 0.1 * r.prm.d0);

    const FrontFit fit = fit_front(sim, ref, 0.3);
    const double unshifted = fit.unshifted, best_err = fit.shifted, best = fit.shift;
    std::cout << "dam break a/40: front RMS error " << 100 * unshifted << "% unshifted, "
              << 100 * best_err << "% after time shift dT = " << best
              << " (simulated T + dT = experimental T); closest pair " << r.closest_pair / r.prm.d0
              << " d0\n";
    RecordProperty("front_rms_unshifted", std::to_string(unshifted));
    RecordProperty("front_rms_shifted", std::to_string(best_err));
    RecordProperty("time_shift", std::to_string(best));
    EXPECT_LE(best_err, 0.05);
    EXPECT_LE(std::abs(best), 0.3);
}

TEST(DamBreak, BitIdenticalForOneAndTwoThreads) {
    const int saved = omp_get_max_threads();
    std::uint64_t h[2];
    for (int t = 1; t <= 2; ++t) {
        omp_set_num_threads(t);
        test::Run2 r("dam_break.json");
        r.run_to(0.04);
        h[t - 1] = test::state_hash(r.s);
    }
    omp_set_num_threads(saved);
    EXPECT_EQ(h[0], h[1]);
}

}  // namespace
}  // namespace isph::dam_break_test

namespace isph::dam_break_test {
namespace {

// The PPE solvers are interchangeable: each solves the same system to the same tolerance, so the
// dam break run with the paper's Jacobi-PCG, the default amg-pcg (hierarchy kept for 10 solves)
// and the direct cholmod ends with the same pressure field and positions. Each step's solutions
// differ by ~1e-9 relative (the tolerance, set to the paper's 1e-9 here: at the 2D default 1e-6
// the solutions are 8e-4 rho g H apart); measured at t = 0.1 s: 1e-10 rho g H and 5e-10 d0.
// The bound, 1e-7 rho g H and 1e-7 d0, leaves room for growth over the 140 steps and is still far
// below the discretisation error (2.5% of rho g H in still water at a/20), so it fails on a solver
// that stops early or solves another system. Before the impact, so no splash amplifies round-off.
TEST(DamBreak, SolversGiveTheSameFlow) {
    const std::vector<std::string> base = {"d0=0.01", "time.end=0.1", "figure.times=[0.1]",
                                           "solver.tolerance=1e-9"};
    auto run = [&](const std::string& solver) {
        std::vector<std::string> o = base;
        o.push_back("solver.type=" + solver);
        test::Run2 r("dam_break.json", o);
        r.run_to(0.1);
        return r;
    };
    const test::Run2 ref = run("jacobi-pcg");
    const double rho_g_H = 1000.0 * 9.81 * 0.4;
    for (const std::string solver : {"amg-pcg", "cholmod"}) {
        const test::Run2 r = run(solver);
        ASSERT_EQ(r.s.particles.size(), ref.s.particles.size());
        double dp = 0, dx = 0;
        for (std::size_t i = 0; i < r.s.particles.size(); ++i) {
            if (r.s.particles.kind[i] != Kind::Fluid) continue;
            dp = std::max(dp, std::abs(r.s.particles.p[i] - ref.s.particles.p[i]));
            dx = std::max(dx, (r.s.particles.x[i] - ref.s.particles.x[i]).norm());
        }
        std::cout << solver << " vs jacobi-pcg at t = 0.1 s: max |dp| = " << dp / rho_g_H
                  << " rho g H, max |dx| = " << dx / r.prm.d0 << " d0\n";
        EXPECT_LE(dp, 1e-7 * rho_g_H) << solver;
        EXPECT_LE(dx, 1e-7 * r.prm.d0) << solver;
    }
}

}  // namespace
}  // namespace isph::dam_break_test
