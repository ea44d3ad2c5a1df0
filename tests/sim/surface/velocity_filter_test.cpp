// The velocity filter (sim/surface/velocity_filter.hpp): it leaves linear fields alone on any
// support, takes a fraction close to eps out of an odd-even mode a step, barely touches a long
// wave, and keeps still water still at the small time steps where the surface mode otherwise grows.
#include "sim/surface/velocity_filter.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <vector>

#include "run_scene.hpp"
#include "sim/scene/scene_builder.hpp"

namespace isph::velocity_filter_test {
namespace {

// a block of fluid on a lattice of spacing d0, with a free surface at the top, three layers of
// wall particles below it and, when asked, a rigid body's particles in its middle
struct Block {
    Params<2> prm;
    Particles<2> pa;
    NeighbourList<2> nb;
    CellGrid<2> grid;
    VelocityFilterScratch<2> scratch;
    int nx, ny;
    explicit Block(int nx_, int ny_, bool body = false) : nx(nx_), ny(ny_) {
        prm.d0 = 0.01;
        prm.kernel = QuinticKernel<2>{1.3 * prm.d0};
        prm.volume = prm.d0 * prm.d0;
        prm.velocity_filter = VelocityFilterParams{true, 0.1, 1};
        const Real m = 1000 * prm.volume;
        for (int a = 0; a < nx; ++a)
            for (int b = -3; b < ny; ++b) {
                const Vec<2> x((a + 0.5) * prm.d0, (b + 0.5) * prm.d0);
                const bool solid = body && std::abs(a - nx / 2) < 4 && std::abs(b - ny / 2) < 4;
                const Kind k = b < 0 ? Kind::Wall : solid ? Kind::Solid : Kind::Fluid;
                pa.add(x, Vec<2>::Zero(), m, 1000, k, k == Kind::Fluid ? -1 : 0,
                       k == Kind::Wall ? Vec<2>(Vec<2>::UnitY()) : Vec<2>(Vec<2>::Zero()));
            }
        // a drop of two particles well above the surface: a support too thin for the gradient
        // correction, where the filter must leave the velocity alone
        for (int a = 0; a < 2; ++a)
            pa.add(Vec<2>((nx / 2 + a) * prm.d0, (ny + 10) * prm.d0), Vec<2>::Zero(), m, 1000,
                   Kind::Fluid, -1);
        build_neighbours<2>(pa.x, prm.kernel, grid, nb);
    }
    // `spacings` d0 from every edge of the fluid: 4 is one full support (3h = 3.9 d0), 8 two,
    // as R(R u) needs
    bool interior(Index i, int spacings) const {
        const Vec<2>& x = pa.x[i];
        const Real e = spacings * prm.d0;
        return pa.kind[i] == Kind::Fluid && x[0] > e && x[0] < nx * prm.d0 - e && x[1] > e &&
               x[1] < ny * prm.d0 - e;
    }
    void filter() { velocity_filter<2>(prm, pa, nb, scratch, pa.u); }
};

// the largest change of a velocity, or infinity if any is not finite
template <int D>
double largest_change(const std::vector<Vec<D>>& before, const std::vector<Vec<D>>& after) {
    double worst = 0;
    for (std::size_t i = 0; i < before.size(); ++i) {
        const double d = (after[i] - before[i]).norm();
        if (!std::isfinite(d)) return std::numeric_limits<double>::infinity();
        worst = std::max(worst, d);
    }
    return worst;
}

// the filter's symbol at particle i of a full lattice for a mode f_j = f_i phase(x_j - x_i):
// R f_i = sigma f_i with sigma = sum_j W_ij (phase - 1) / (W(0) + sum_j W_ij) (the corrected
// gradient's part is zero there: the first moment vanishes by symmetry). Taken from the kernel
// sums alone, not from the filter's code
template <int D, class Phase>
double symbol(const QuinticKernel<D>& k, const NeighbourList<D>& nb, const std::vector<Vec<D>>& x,
              Index i, Phase&& phase) {
    double num = 0, den = k.W(0);
    for (Index q = nb.begin(i); q < nb.end(i); ++q) {
        const double w = k.W((x[nb.j[q]] - x[i]).norm());
        num += w * (phase(x[nb.j[q]] - x[i]) - 1.0);
        den += w;
    }
    return num / den;
}

TEST(VelocityFilter, LeavesALinearFieldAloneAtTheSurfaceWallsBodiesAndInADrop) {
    Block b(30, 20, true);
    auto field = [](const Vec<2>& x) {
        return Vec<2>(0.3 + 2.0 * x[0] - 5.0 * x[1], -0.1 + 7.0 * x[0] + 1.5 * x[1]);
    };
    for (std::size_t i = 0; i < b.pa.size(); ++i)
        b.pa.u[i] = b.pa.kind[i] == Kind::Fluid ? field(b.pa.x[i]) : Vec<2>(9.0, -9.0);
    const std::vector<Vec<2>> before = b.pa.u;
    b.filter();
    // round-off of sums of O(1) velocities times eps: far below any physical change; the walls'
    // and the body's own velocities (9, -9) are not pulled on and are not changed
    EXPECT_LT(largest_change<2>(before, b.pa.u), 1e-12);
}

// the same in 3D, on a 20 x 20 x 20 block with its free surface on top and three wall layers
// below; and there a checkerboard at the block's centre loses what the kernel's lattice sums say
TEST(VelocityFilter, LeavesALinearFieldAloneIn3DAndDampsItsCheckerboard) {
    Params<3> prm;
    prm.d0 = 0.01;
    prm.kernel = QuinticKernel<3>{1.3 * prm.d0};
    prm.volume = std::pow(prm.d0, 3);
    prm.velocity_filter = VelocityFilterParams{true, 0.1, 1};
    Particles<3> pa;
    const Real m = 1000 * prm.volume;
    auto field = [](const Vec<3>& x) {
        return Vec<3>(0.3 + 2.0 * x[0] - 5.0 * x[1] + 1.0 * x[2], -0.1 + 7.0 * x[0] + 1.5 * x[1],
                      0.2 - 3.0 * x[2] + 4.0 * x[1]);
    };
    const int n = 20;
    for (int a = 0; a < n; ++a)
        for (int b = -3; b < n; ++b)
            for (int c = 0; c < n; ++c) {
                const Vec<3> x((a + 0.5) * prm.d0, (b + 0.5) * prm.d0, (c + 0.5) * prm.d0);
                const bool wall = b < 0;
                pa.add(x, wall ? Vec<3>(9.0, -9.0, 9.0) : field(x), m, 1000,
                       wall ? Kind::Wall : Kind::Fluid, wall ? 0 : -1,
                       wall ? Vec<3>(Vec<3>::UnitY()) : Vec<3>(Vec<3>::Zero()));
            }
    NeighbourList<3> nb;
    CellGrid<3> grid;
    build_neighbours<3>(pa.x, prm.kernel, grid, nb);
    VelocityFilterScratch<3> scratch;
    const std::vector<Vec<3>> before = pa.u;
    velocity_filter<3>(prm, pa, nb, scratch, pa.u);
    EXPECT_LT(largest_change<3>(before, pa.u), 1e-12);

    auto parity = [&](const Vec<3>& x) {
        const Vec<3> a = x / prm.d0 - Vec<3>::Constant(0.5);
        return (std::lround(a[0]) + std::lround(a[1]) + std::lround(a[2])) % 2 == 0 ? 1.0 : -1.0;
    };
    for (std::size_t i = 0; i < pa.size(); ++i)
        pa.u[i] =
            pa.kind[i] == Kind::Fluid ? Vec<3>(0, parity(pa.x[i]), 0) : Vec<3>(Vec<3>::Zero());
    // (10, 10, 10): two supports (2 x 3h = 7.8 d0) from every edge of the fluid
    const Index centre = static_cast<Index>((10 * (n + 3) + (3 + 10)) * n + 10);
    ASSERT_LT((pa.x[centre] - Vec<3>::Constant(0.105)).norm(), 1e-12);
    const double u0 = pa.u[centre][1];
    velocity_filter<3>(prm, pa, nb, scratch, pa.u);
    const double lost = 1.0 - pa.u[centre][1] / u0;
    const double S = symbol<3>(prm.kernel, nb, pa.x, centre, [&](const Vec<3>& r) {
        return parity(pa.x[centre] + r) * parity(pa.x[centre]);
    });
    std::printf("[ measure ] 3D checkerboard: symbol %.6f, loses %.6f (eps 0.1)\n", S, lost);
    EXPECT_NEAR(lost, 0.1 * S * S, 1e-9);
    EXPECT_GT(lost, 0.09);  // and that is nearly eps: the checkerboard is nearly invisible to W
}

// a checkerboard and a wave of kh = 0.1 on a 40 x 40 block: at particles two supports from
// every edge each loses eps sigma^2 a step, sigma the filter's symbol from the lattice sums
TEST(VelocityFilter, TakesEpsOutOfAnOddEvenModeAndAlmostNothingOutOfALongWave) {
    Block odd(40, 40), wave(40, 40);
    const Real k = 0.1 / wave.prm.kernel.h;  // k h = 0.1
    auto parity = [&](const Vec<2>& x) {
        const long a = std::lround(x[0] / odd.prm.d0 - 0.5),
                   c = std::lround(x[1] / odd.prm.d0 - 0.5);
        return (a + c) % 2 == 0 ? 1.0 : -1.0;
    };
    for (std::size_t i = 0; i < odd.pa.size(); ++i) {
        if (odd.pa.kind[i] != Kind::Fluid) continue;
        odd.pa.u[i] = Vec<2>(0, parity(odd.pa.x[i]));  // the checkerboard
        wave.pa.u[i] = Vec<2>(std::sin(k * wave.pa.x[i][0]), 0);
    }
    const std::vector<Vec<2>> u_odd = odd.pa.u, u_wave = wave.pa.u;
    odd.filter();
    wave.filter();
    const double eps = 0.1;
    double odd_err = 0, wave_err = 0, odd_min = 1, odd_max = 0, wave_max = 0;
    int checked = 0;
    for (std::size_t i = 0; i < odd.pa.size(); ++i) {
        const Index ii = static_cast<Index>(i);
        if (!odd.interior(ii, 8)) continue;
        ++checked;
        const Vec<2> xi = odd.pa.x[i];
        const double S = symbol<2>(odd.prm.kernel, odd.nb, odd.pa.x, ii,
                                   [&](const Vec<2>& r) { return parity(xi + r) * parity(xi); });
        const double lost = 1.0 - odd.pa.u[i][1] / u_odd[i][1];
        odd_err = std::max(odd_err, std::abs(lost - eps * S * S));
        odd_min = std::min(odd_min, lost);
        odd_max = std::max(odd_max, lost);
        if (std::abs(u_wave[i][0]) > 0.5) {
            const double s = symbol<2>(wave.prm.kernel, wave.nb, wave.pa.x, ii,
                                       [&](const Vec<2>& r) { return std::cos(k * r[0]); });
            const double lw = 1.0 - wave.pa.u[i][0] / u_wave[i][0];
            wave_err = std::max(wave_err, std::abs(lw - eps * s * s) / (eps * s * s));
            wave_max = std::max(wave_max, lw);
        }
        if (!std::isfinite(odd.pa.u[i][1]) || !std::isfinite(wave.pa.u[i][0])) odd_err = 1e300;
    }
    std::printf(
        "[ measure ] one filter step, eps = 0.1, %d particles: the checkerboard loses "
        "%.6f-%.6f (off the lattice sums by %.1e), a wave of kh = 0.1 at most %.2e (off "
        "by %.1e of itself)\n",
        checked, odd_min, odd_max, odd_err, wave_max, wave_err);
    ASSERT_GT(checked, 400);
    EXPECT_LT(odd_err, 1e-12);      // round-off of O(1) sums
    EXPECT_GT(odd_min, 0.9 * eps);  // nearly eps: the checkerboard is nearly invisible to W
    // the wave loses eps sigma^2 with sigma ~ -c (kh)^2 (fourth order): 5.8e-7 at eps = 0.1
    EXPECT_LT(wave_err, 1e-6);
    EXPECT_LT(wave_max, 1e-6);
}

// the same bits at one thread and at two
TEST(VelocityFilter, OneAndTwoThreadsGiveTheSameBits) {
    std::vector<Vec<2>> out[2];
    for (int threads : {1, 2}) {
        omp_set_num_threads(threads);
        Block b(30, 20, true);
        for (std::size_t i = 0; i < b.pa.size(); ++i)
            b.pa.u[i] = Vec<2>(std::sin(37.0 * b.pa.x[i][0] + 11.0 * b.pa.x[i][1]),
                               std::cos(53.0 * b.pa.x[i][1] - 7.0 * b.pa.x[i][0]));
        b.filter();
        out[threads - 1] = b.pa.u;
    }
    omp_set_num_threads(2);
    ASSERT_EQ(out[0].size(), out[1].size());
    EXPECT_EQ(std::memcmp(out[0].data(), out[1].data(), out[0].size() * sizeof(Vec<2>)), 0);
    EXPECT_GT(largest_change<2>(out[0], std::vector<Vec<2>>(out[0].size(), Vec<2>::Zero())), 0.1);
}

// the step lends the filter arrays of other stages: one too short (each of the five in turn, and
// the velocities) is refused in every build (it was an assert, compiled out of the Release builds
// CI runs), before anything is written; full-length ones filter
TEST(VelocityFilter, RefusesLentArraysShorterThanTheParticles) {
    Block b(12, 8);
    for (std::size_t i = 0; i < b.pa.size(); ++i)
        b.pa.u[i] = Vec<2>(std::sin(37.0 * b.pa.x[i][0] + 11.0 * b.pa.x[i][1]),
                           std::cos(53.0 * b.pa.x[i][1] - 7.0 * b.pa.x[i][0]));
    const std::vector<Vec<2>> u0 = b.pa.u;
    const std::size_t n = b.pa.size();
    VelocityFilterScratch<2> full;
    for (int which = 0; which < 6; ++which) {
        VelocityFilterArrays<2> a = full.arrays(n);
        std::span<Vec<2>> u(b.pa.u);
        switch (which) {
            case 0:
                a.L = a.L.first(n - 1);
                break;
            case 1:
                a.moment = a.moment.first(n - 1);
                break;
            case 2:
                a.shepard = a.shepard.first(n - 1);
                break;
            case 3:
                a.r1 = a.r1.first(n - 1);
                break;
            case 4:
                a.r2 = a.r2.first(n - 1);
                break;
            default:
                u = u.first(n - 1);
                break;
        }
        EXPECT_THROW(velocity_filter<2>(b.prm, b.pa, b.nb, a, u), std::invalid_argument) << which;
        EXPECT_EQ(std::memcmp(u0.data(), b.pa.u.data(), n * sizeof(Vec<2>)), 0) << which;
    }
    EXPECT_NO_THROW(velocity_filter<2>(b.prm, b.pa, b.nb, full.arrays(n), b.pa.u));
    // the filter moves these velocities (by 3.8e-3 m/s at most), so the memcmp above could fail
    EXPECT_GT(largest_change<2>(u0, b.pa.u), 1e-3);
}

// scenes/still_water.json at H/20 with 2 ms steps: without the filter the surface mode grows
// by 1.2% of its energy a step (bench/still_water_mode.sh), and max |u| to 6 s (sampled each
// second) is 3.5e-2 m/s; with it, 2.1e-8 m/s (eps 0.1 every step) and 2.5e-8 (the stabilised
// default, eps 0.4 every 4th step)
double still_water_u_max(const std::vector<std::string>& filter) {
    std::vector<std::string> set = {"d0=0.05", "time.dt=0.002"};
    set.insert(set.end(), filter.begin(), filter.end());
    test::Run2 r("still_water.json", set);
    double u_max = 0;
    for (double t = 1.0; t <= 6.0 + 1e-12; t += 1.0) {
        r.run_to(t);
        for (std::size_t i = 0; i < r.s.particles.size(); ++i)
            if (r.s.particles.kind[i] == Kind::Fluid)
                u_max = std::max(u_max, r.s.particles.u[i].norm());
    }
    return u_max;
}
// the core issue's still-water bound is 1e-3 sqrt(g H); this one, 1e-5 sqrt(g H) = 3.1e-5 m/s,
// which the mode passes by 6 s without the filter (KeepsStillWaterStillOnlyWhenOn)
const double kStillBound = 1e-5 * std::sqrt(9.81 * 1.0);

TEST(VelocityFilter, KeepsStillWaterStillAtSmallTimeSteps) {
    const double u_max = still_water_u_max(
        {"method.velocity_filter.coefficient=0.1", "method.velocity_filter.interval=1"});
    std::printf(
        "[ measure ] still water H/20, dt 2 ms, to 6 s, eps 0.1 every step: max |u| %.2e m/s\n",
        u_max);
    EXPECT_LT(u_max, kStillBound);
}

// the stabilised preset's own filter, eps 0.4 every 4th step: the mode grows by a fixed factor
// a step, so it takes out what 0.1 every step does, at a quarter of the cost
TEST(VelocityFilter, KeepsStillWaterStillByDefault) {
    const double u_max = still_water_u_max({});
    std::printf("[ measure ] the same, the default (eps 0.4 every 4th step): max |u| %.2e m/s\n",
                u_max);
    EXPECT_LT(u_max, kStillBound);
}

// why the filter is on: without it the same run leaves the bound. This asserts the defect the
// filter is for: an operator pair that removed the mode itself would make it fail, and then
// this test should go, with the filter's default
TEST(VelocityFilter, KeepsStillWaterStillOnlyWhenOn) {
    const double u_max = still_water_u_max({"method.velocity_filter.enabled=false"});
    std::printf("[ measure ] the same without the filter: max |u| %.2e m/s\n", u_max);
    EXPECT_GT(u_max, kStillBound);
}

// the presets: the stabilised one filters in 2D, eps 0.4 every 4th step; not in 3D, whose
// still-water mode is another; the paper runs as written. A given object overrides them.
TEST(VelocityFilter, StabilisedPresetFiltersIn2DOnly) {
    MethodSpec m;
    const VelocityFilterParams two = resolve_method(m, 2).velocity_filter;
    EXPECT_TRUE(two.enabled);
    EXPECT_DOUBLE_EQ(two.coefficient, 0.4);
    EXPECT_EQ(two.interval, 4);
    EXPECT_FALSE(resolve_method(m, 3).velocity_filter.enabled);
    m.preset = "paper";
    EXPECT_FALSE(resolve_method(m, 2).velocity_filter.enabled);
    m.velocity_filter = VelocityFilterSpec{};  // "velocity_filter": {} turns it on, as in 2D
    const VelocityFilterParams given = resolve_method(m, 3).velocity_filter;
    EXPECT_TRUE(given.enabled);
    EXPECT_DOUBLE_EQ(given.coefficient, two.coefficient);
    EXPECT_EQ(given.interval, two.interval);
    m.preset = "stabilised";
    m.velocity_filter->enabled = false;
    EXPECT_FALSE(resolve_method(m, 2).velocity_filter.enabled);
}

// interval k: the filter acts on the steps whose count (steps already taken) is a multiple of
// k. With k = 2, each step is compared, from the same state, with a step of interval 1 and one
// without the filter: counts 0 and 2 are interval 1's to the bit, count 1 is no filter's, and
// each differs from the other. Jacobi-PCG keeps no solver state between steps (an AMG
// hierarchy would be the one run's own), so copying the state is the whole restart
TEST(VelocityFilter, ActsOnEveryIntervalthStepOnly) {
    const std::vector<std::string> base = {"d0=0.05", "time.dt=0.002", "solver.type=jacobi-pcg",
                                           "fluid.0.velocity=[1e-3,-1e-3]"};
    auto run = [&](const std::vector<std::string>& extra) {
        std::vector<std::string> set = base;
        set.insert(set.end(), extra.begin(), extra.end());
        return test::Run2("still_water.json", set);
    };
    test::Run2 every = run({"method.velocity_filter.interval=1"});
    test::Run2 second = run({"method.velocity_filter.interval=2"});
    test::Run2 none = run({"method.velocity_filter.enabled=false"});
    for (int count = 0; count < 3; ++count) {
        every.s = second.s;
        none.s = second.s;
        const Real t = 0.002 * (count + 1);
        for (test::Run2* r : {&every, &second, &none}) r->run_to(t);
        ASSERT_EQ(second.s.step, count + 1);
        const std::uint64_t h = test::state_hash<2>(second.s);
        const test::Run2& same = count % 2 == 0 ? every : none;
        const test::Run2& other = count % 2 == 0 ? none : every;
        EXPECT_EQ(h, test::state_hash<2>(same.s)) << "count " << count;
        EXPECT_NE(h, test::state_hash<2>(other.s)) << "count " << count;
    }
}

}  // namespace
}  // namespace isph::velocity_filter_test
