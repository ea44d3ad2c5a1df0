// Stages 1 and 2 of the step (sim/step/particle_geometry.cpp) on the d0 lattice, where each of
// their outputs has a known value: the closest pair is d0, the summation density of eq. (2.8)
// is rho0 and the position divergence is D wherever the kernel's support is full, and the free
// surface of a column is exactly its outer row(s).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "run_scene.hpp"
#include "stage_scene.hpp"

namespace isph::particle_geometry_test {
namespace {

using test::StageScene2;

constexpr Real kW = 1.0, kH = 0.5, kD0 = 0.025;  // 40 x 20 particles

// the rows and columns of the block's lattice: x = (i + 1/2) d0
int column(const Vec<2>& x) { return static_cast<int>(std::floor(x[0] / kD0)); }
int row(const Vec<2>& x) { return static_cast<int>(std::floor(x[1] / kD0)); }

// a block of water standing free (no walls, no gravity): every side is a free surface
std::string free_block() {
    return R"({"dimension": 2, "d0": 0.025,
      "domain": {"min": [-0.5, -0.5], "max": [1.5, 1.0]},
      "fluid": [{"box": {"min": [0, 0], "max": [1.0, 0.5]}}],
      "physics": {"rho0": 1000.0, "nu": 1.0e-6, "g": [0.0, 0.0], "h_over_d0": 1.3},
      "time": {"end": 1.0, "output_interval": 1.0}})";
}

TEST(ParticleGeometry, ClosestPairIsTheLatticeSpacing) {
    StageScene2 sc(test::tank_scene(kW, kH, kD0));
    // fluid-fluid and fluid-wall pairs are all d0 apart on the lattice (the walls' dummies sit
    // on it too); the distance comes from x_i - x_j of coordinates ~1, so a few ulps of d0
    EXPECT_NEAR(sc.geometry(), kD0, 1e-12 * kD0);
    // one particle moved 0.3 d0 towards its right neighbour: that pair is now the closest
    std::size_t i = 0;
    while (!(sc.fluid(i) && column(sc.x(i)) == 20 && row(sc.x(i)) == 10)) ++i;
    sc.s.particles.x[i][0] += 0.3 * kD0;
    EXPECT_NEAR(sc.geometry(), 0.7 * kD0, 1e-12 * kD0);
}

// eq. (2.8), rho_i = rho_ref_i sum_j V W_ij (with the particle itself): rho0 where the support
// is full, and the kernel's cut at the free surface shows as a deficit there
TEST(ParticleGeometry, SummationDensityIsRho0WhereTheSupportIsFull) {
    StageScene2 sc(test::tank_scene(kW, kH, kD0));
    sc.geometry();
    const Real h = sc.prm.kernel.h, rho0 = sc.prm.rho0;
    Real worst = 0, top_max = 0;
    int inside = 0;
    for (std::size_t i = 0; i < sc.size(); ++i) {
        if (!sc.fluid(i)) continue;
        const Real rho = sc.ws.rho[i];
        if (sc.x(i)[1] < kH - 3 * h - kD0) {  // support clear of the surface (walls fill it)
            worst = std::max(worst, std::abs(rho / rho0 - 1));
            ++inside;
        }
        if (row(sc.x(i)) == 19) top_max = std::max(top_max, rho / rho0);
    }
    std::printf(
        "[ measure ] inside: max |rho/rho0 - 1| = %.3e over %d particles; top row "
        "rho/rho0 <= %.4f\n",
        worst, inside, top_max);
    ASSERT_GT(inside, 400);
    // the lattice sum of the quintic kernel at h = 1.3 d0 differs from its integral (1) by
    // a few 1e-5 (measured 4.5e-5); a dropped self term (V W(0) = 0.18) or a wrong factor is
    // far off
    EXPECT_LT(worst, 2e-4);
    // the top row has about half a support of water: its density is well below rho0
    // (measured 0.80 at most, in the middle; the corners' is lower)
    EXPECT_LT(top_max, 0.85);
    EXPECT_GT(top_max, 0.75);
}

// div r = -sum_j V r_ij^2 dW/dr / r = D for a full support: the integral of r dW/dr
TEST(ParticleGeometry, PositionDivergenceIsTheDimensionWhereTheSupportIsFull) {
    StageScene2 sc(test::tank_scene(kW, kH, kD0));
    sc.geometry();
    const Real h = sc.prm.kernel.h;
    Real worst = 0;
    for (std::size_t i = 0; i < sc.size(); ++i)
        if (sc.fluid(i) && sc.x(i)[1] < kH - 3 * h - kD0)
            worst = std::max(worst, std::abs(sc.ws.div_r[i] - 2.0));
    std::printf("[ measure ] inside: max |div r - 2| = %.3e\n", worst);
    // the lattice sum against the integral, as for the density (measured 1.2e-3 of D = 2,
    // 6e-4 relative); 10% off in the formula moves the second row across the threshold
    EXPECT_LT(worst, 2e-3);
}

// the gradient correction L = B^-1: I where the support is full, and not I at the surface,
// where B has lost half its vertical moment (a plain kernel sum there is what it corrects)
TEST(ParticleGeometry, GradientCorrectionIsTheIdentityWhereTheSupportIsFull) {
    StageScene2 sc(test::tank_scene(kW, kH, kD0));
    sc.geometry();
    const Real h = sc.prm.kernel.h;
    Real worst = 0, top_min = 1e9;
    for (std::size_t i = 0; i < sc.size(); ++i) {
        if (!sc.fluid(i)) continue;
        const Mat<2>& L = sc.ws.L[i];
        if (sc.x(i)[1] < kH - 3 * h - kD0)
            worst = std::max(worst, (L - Mat<2>::Identity()).cwiseAbs().maxCoeff());
        if (row(sc.x(i)) == 19 && column(sc.x(i)) > 5 && column(sc.x(i)) < 34)
            top_min = std::min(top_min, L(1, 1));
    }
    std::printf("[ measure ] inside: max |L - I| = %.3e; top row L_yy >= %.3f\n", worst, top_min);
    EXPECT_LT(worst, 2e-3);   // the lattice's B against the integral's I (measured 6e-4)
    EXPECT_GT(top_min, 1.5);  // half the support: B_yy ~ 1/2 (measured L_yy ~ 2)

    // the symmetric form of eq. (2.12) uses no correction: L = I exactly, everywhere
    StageScene2 sym(test::tank_scene(kW, kH, kD0), {"method.pressure_gradient=\"symmetric\""});
    sym.geometry();
    for (std::size_t i = 0; i < sym.size(); ++i)
        ASSERT_EQ(sym.ws.L[i], Mat<2>::Identity()) << "particle " << i;
}

// the div r criterion (threshold 1.6 in 2D; free_surface.hpp: the first layer reads 1.22-1.50,
// the second 1.74-1.82) finds exactly the top row of a column in a tank (the walls fill the
// support at the bed and the sides) and the outer ring of a free block, with the four
// particles diagonally inside its corners: their support is cut on two sides (div r 1.497)
TEST(ParticleGeometry, SurfaceOfAColumnInATankIsItsTopRow) {
    StageScene2 sc(test::tank_scene(kW, kH, kD0));
    sc.geometry();
    Index flagged = 0;
    for (std::size_t i = 0; i < sc.size(); ++i) {
        const bool expected = sc.fluid(i) && row(sc.x(i)) == 19;
        EXPECT_EQ(sc.ws.surface[i] != 0, expected)
            << "particle " << i << " at (" << sc.x(i)[0] << ", " << sc.x(i)[1] << "), div r "
            << sc.ws.div_r[i];
        flagged += sc.ws.surface[i];
    }
    EXPECT_EQ(flagged, 40);
    // the stage's return value is the same count
    EXPECT_EQ(find_density_and_surface<2>(sc.prm, sc.s.particles, sc.ws), 40);
}

TEST(ParticleGeometry, SurfaceOfAFreeBlockIsItsOuterRing) {
    StageScene2 sc(free_block());
    sc.geometry();
    Index flagged = 0;
    for (std::size_t i = 0; i < sc.size(); ++i) {
        const int c = column(sc.x(i)), r = row(sc.x(i));
        const bool corner = (c == 1 || c == 38) && (r == 1 || r == 18);
        const bool expected = c == 0 || c == 39 || r == 0 || r == 19 || corner;
        EXPECT_EQ(sc.ws.surface[i] != 0, expected) << "particle " << i << " at column " << c
                                                   << ", row " << r << ", div r " << sc.ws.div_r[i];
        flagged += sc.ws.surface[i];
    }
    EXPECT_EQ(flagged, 2 * 40 + 2 * 18 + 4);
    // the band within 2h of the surface (used by shifting and the clamp): 2h = 2.6 d0, so the
    // rows and columns 0-2 from each side, and none deeper
    for (std::size_t i = 0; i < sc.size(); ++i) {
        const int c = column(sc.x(i)), r = row(sc.x(i));
        const int depth = std::min({c, 39 - c, r, 19 - r});
        EXPECT_EQ(sc.ws.near_surface[i] != 0, depth <= 2) << "column " << c << ", row " << r;
    }
}

// the pairs of two walls in the list (rows of walls that list walls)
template <int D>
std::size_t wall_wall_pairs(const Particles<D>& pa, const NeighbourList<D>& nb) {
    std::size_t c = 0;
    for (Index i = 0; i < static_cast<Index>(pa.size()); ++i)
        if (pa.kind[i] == Kind::Wall)
            for (Index k = nb.begin(i); k < nb.end(i); ++k) c += pa.kind[nb.j[k]] == Kind::Wall;
    return c;
}

// Under the stabilised preset the walls leave each other out of their rows (walls_apart in
// sim/step/particle_geometry.cpp): no stage reads those pairs, so a run ends in the same bits as
// with them (Params::keep_wall_wall_pairs), walls' output pressures included. A paddle (a
// moving wall) and a beach (a slope) in a short tank, and a floating box between tank walls.
TEST(ParticleGeometry, WallRowsWithoutWallsChangeNoBit) {
    struct Case {
        std::string scene;
        std::vector<std::string> sets;
        Real t;
    };
    const std::vector<Case> cases = {
        {"wave_paddle.json",
         {"d0=0.02", "wave.H_over_d=0.4", "domain.max=[2.3, 1.6]", "fluid.0.box.max=[2.0, 0.3]",
          "walls.0.max=[2.0, 1.2]", "walls.1.min=[1.7, 0.0]", "walls.1.max=[2.0, 1.0]",
          "walls.1.toe_x=1.7", "probes=[]", "figure.times=[0.3]"},
         0.3},
        {"floating_box.json", {"d0=0.02", "figure.times=[0.2]"}, 0.2}};
    for (const Case& c : cases) {
        test::Run2 apart(c.scene, c.sets), full(c.scene, c.sets);
        full.prm.keep_wall_wall_pairs = true;
        apart.run_to(c.t);
        full.run_to(c.t);
        EXPECT_EQ(test::state_hash<2>(apart.s), test::state_hash<2>(full.s)) << c.scene;
        // the same last positions: the lists differ by the wall-wall pairs exactly
        const std::size_t ww = wall_wall_pairs<2>(full.s.particles, full.ws.nbrs);
        EXPECT_EQ(wall_wall_pairs<2>(apart.s.particles, apart.ws.nbrs), 0u) << c.scene;
        EXPECT_EQ(full.ws.nbrs.j.size() - apart.ws.nbrs.j.size(), ww) << c.scene;
        std::printf("[ measure ] %s to %.1f s: %zu pairs, %zu of them wall-wall (%.0f%%)\n",
                    c.scene.c_str(), c.t, full.ws.nbrs.j.size(), ww,
                    100.0 * ww / full.ws.nbrs.j.size());
        EXPECT_GT(ww, full.ws.nbrs.j.size() / 10) << c.scene;  // a tenth of the pairs at least
    }
}

}  // namespace
}  // namespace isph::particle_geometry_test
