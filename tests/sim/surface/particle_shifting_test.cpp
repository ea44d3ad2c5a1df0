// Fickian particle shifting (surface/particle_shifting.cpp, Lind et al. 2012):
//     dr_i = -D V sum_j (1 + R (W_ij / W(d0))^4) grad W_ij,  D = A h max|u| dt,  R = 0.2,
// capped at max_fraction d0; near the free surface only the part along the surface (normal
// sum_j grad W_ij taken out); towards a wall no closer than 3/4 d0 to the nearest wall
// particle's layer; walls and bodies never shift. Checked on a few particles against the formula
// itself, and on a lattice against what shifting is for: no shift on a uniform lattice, a
// displaced particle sent back towards its place, none sent out of the free surface.
#include "sim/surface/particle_shifting.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace isph::particle_shifting_test {
namespace {

constexpr Real kD0 = 0.01;

Params<2> shifting_params() {
    Params<2> prm;
    prm.d0 = kD0;
    prm.kernel = QuinticKernel<2>{1.3 * kD0};
    prm.volume = kD0 * kD0;
    prm.shifting = ShiftingParams{true, 2.0, 0.2};
    return prm;
}

struct Cloud {
    Params<2> prm = shifting_params();
    Particles<2> pa;
    NeighbourList<2> nb;
    CellGrid<2> grid;
    std::vector<std::uint8_t> near_surface;
    std::vector<Vec<2>> shift;

    Index add(const Vec<2>& x, Kind k = Kind::Fluid, const Vec<2>& n = Vec<2>::Zero()) {
        pa.add(x, Vec<2>::Zero(), 1000 * prm.volume, 1000, k, k == Kind::Fluid ? -1 : 0, n);
        return static_cast<Index>(pa.size()) - 1;
    }
    // nx x ny lattice at (a + 1/2) d0 above y0
    void lattice(int nx, int ny, Real y0 = 0) {
        for (int a = 0; a < nx; ++a)
            for (int b = 0; b < ny; ++b) add(Vec<2>((a + 0.5) * kD0, y0 + (b + 0.5) * kD0));
    }
    Index nearest(const Vec<2>& p) const {
        Index best = 0;
        for (Index i = 0; i < static_cast<Index>(pa.size()); ++i)
            if ((pa.x[i] - p).norm() < (pa.x[best] - p).norm()) best = i;
        return best;
    }
    void run(Real u_max, Real dt) {
        build_neighbours<2>(pa.x, prm.kernel, grid, nb);
        near_surface.resize(pa.size(), 0);
        shift.assign(pa.size(), Vec<2>::Constant(1e300));
        particle_shifting<2>(prm, pa, nb, near_surface, u_max, dt, shift);
    }
};

// three fluid particles: the shift of the first is the formula, term by term (round-off)
TEST(ParticleShifting, ShiftOfAFewParticlesIsTheFickianFormula) {
    Cloud c;
    const Index i = c.add(Vec<2>(0.1, 0.1));
    c.add(Vec<2>(0.1 + 0.8 * kD0, 0.1));  // inside W(d0): tensile term large
    c.add(Vec<2>(0.1 - 0.3 * kD0, 0.1 + 1.6 * kD0));
    const Real u_max = 0.7, dt = 1e-3;
    c.run(u_max, dt);
    const QuinticKernel<2>& k = c.prm.kernel;
    const Real D = c.prm.shifting.coefficient * k.h * u_max * dt;
    Vec<2> gradC = Vec<2>::Zero();
    for (Index j = 1; j < 3; ++j) {
        const Vec<2> r = c.pa.x[i] - c.pa.x[j];
        const Real w = k.W(r.norm()) / k.W(kD0);
        gradC += (1.0 + 0.2 * std::pow(w, 4)) * k.dW(r.norm()) * r / r.norm();
    }
    const Vec<2> expected = -D * c.prm.volume * gradC;
    ASSERT_LT(expected.norm(), c.prm.shifting.max_fraction * kD0);  // not capped
    EXPECT_NEAR((c.shift[i] - expected).norm(), 0.0, 1e-12 * expected.norm());
    // it pushes i away from its close neighbour (+x of it): dr_x < 0
    EXPECT_LT(c.shift[i][0], 0.0);
}

// a uniform lattice is what shifting aims at: no shift inside (a full support, >= 4 layers
// from the block's edge, 3h = 3.9 d0), to round-off of the pairwise cancelling sums
TEST(ParticleShifting, UniformLatticeIsNotShifted) {
    Cloud c;
    c.lattice(20, 20);
    c.run(1.0, 1e-3);
    Index inside = 0;
    for (Index i = 0; i < static_cast<Index>(c.pa.size()); ++i) {
        const Vec<2>& x = c.pa.x[i];
        if (x.minCoeff() < 4 * kD0 || x.maxCoeff() > 16 * kD0) continue;
        ASSERT_LT(c.shift[i].norm(), 1e-15) << "particle " << i;  // 1e-13 d0
        ++inside;
    }
    EXPECT_EQ(inside, 12 * 12);
}

// a particle displaced by delta from its lattice place is sent back: on the lattice the sum of
// grad W over the other particles is the continuum's zero less the "hole" it left, so
// dr ~ D V (1 + R (W(|delta|) / W(d0))^4) dW/dr(|delta|) delta / |delta|, against delta.
// Bounds 35% on the magnitude and 2 degrees on the direction: the lattice sum of grad W is zero
// only to the kernel's aliasing on the d0 lattice, which at h = 1.3 d0 is a quarter of the
// hole's term (measured: |dr| 27% below it, 0.7 degrees off -delta); the formula itself is
// checked to round-off above, this is its sign and direction on a lattice
TEST(ParticleShifting, DisplacedParticleIsShiftedBackTowardsItsLatticePlace) {
    Cloud c;
    c.lattice(20, 20);
    const Index i = c.nearest(Vec<2>(0.1, 0.1));
    const Vec<2> delta(0.15 * kD0, -0.1 * kD0);
    c.pa.x[i] += delta;
    const Real u_max = 1.0, dt = 1e-3;
    c.run(u_max, dt);
    const QuinticKernel<2>& k = c.prm.kernel;
    const Real D = c.prm.shifting.coefficient * k.h * u_max * dt;
    const Real r = delta.norm(), w = k.W(r) / k.W(kD0);
    const Vec<2> hole = D * c.prm.volume * (1.0 + 0.2 * std::pow(w, 4)) * k.dW(r) * delta / r;
    const Vec<2>& dr = c.shift[i];
    EXPECT_LT(dr.dot(delta), 0.0);  // back, not further out
    EXPECT_NEAR(dr.norm(), hole.norm(), 0.35 * hole.norm());
    EXPECT_GT(dr.dot(-delta) / (dr.norm() * r), std::cos(2.0 * 3.14159265358979 / 180.0));
    EXPECT_LT(dr.norm(), r);  // it does not overshoot its place at this D
}

// |dr| <= max_fraction d0: a shift that would be longer keeps its direction and is cut to the
// cap; below the cap dr is linear in D = A h max|u| dt
TEST(ParticleShifting, ShiftIsLinearInTheDiffusionCoefficientAndCapped) {
    Cloud c;
    c.lattice(20, 20);
    const Index i = c.nearest(Vec<2>(0.1, 0.1));
    c.pa.x[i] += Vec<2>(0.2 * kD0, 0.1 * kD0);
    c.run(0.5, 1e-3);
    const Vec<2> small = c.shift[i];
    c.run(1.0, 1e-3);
    EXPECT_NEAR((c.shift[i] - 2.0 * small).norm(), 0.0, 1e-12 * small.norm());
    c.prm.shifting.coefficient = 4.0;
    c.run(0.5, 1e-3);
    EXPECT_NEAR((c.shift[i] - 2.0 * small).norm(), 0.0, 1e-12 * small.norm());
    ASSERT_LT(small.norm(), 0.2 * kD0);
    // a thousand times the step: far beyond the cap
    c.prm.shifting.coefficient = 2.0;
    c.run(0.5, 1.0);
    EXPECT_NEAR(c.shift[i].norm(), 0.2 * kD0, 1e-12 * kD0);
    EXPECT_NEAR(c.shift[i].normalized().dot(small.normalized()), 1.0, 1e-12);
    c.prm.shifting.max_fraction = 0.05;
    c.run(0.5, 1.0);
    EXPECT_NEAR(c.shift[i].norm(), 0.05 * kD0, 1e-12 * kD0);
}

// at the free surface the support is cut: grad C points into the fluid, and a shift against it
// would send the particle out of the water. On a particle flagged near the surface only the part
// along the surface is kept (the normal n = sum_j grad W_ij taken out), so an undisplaced top
// particle stays put and a displaced one moves back along the surface only
TEST(ParticleShifting, NearSurfaceParticlesShiftOnlyAlongTheSurface) {
    Cloud c;
    c.lattice(30, 12);  // free surface at y = 0.12
    const Index top = c.nearest(Vec<2>(0.15, 0.115));
    const Index moved = c.nearest(Vec<2>(0.05, 0.115));  // 10 d0 away: out of top's support
    c.pa.x[moved][0] += 0.2 * kD0;
    // without the surface treatment both are sent out of the water (up)
    c.run(1.0, 1e-3);
    EXPECT_GT(c.shift[top][1], 1e-3 * kD0);
    EXPECT_GT(c.shift[moved][1], 1e-3 * kD0);
    // with it: within 2h of the surface (as detect_free_surface flags them)
    std::vector<std::uint8_t> flags(c.pa.size());
    for (std::size_t i = 0; i < c.pa.size(); ++i)
        flags[i] = c.pa.x[i][1] > 0.12 - 2 * c.prm.kernel.h;
    particle_shifting<2>(c.prm, c.pa, c.nb, flags, 1.0, 1e-3, c.shift);
    EXPECT_LT(c.shift[top].norm(), 1e-15);
    Vec<2> n = Vec<2>::Zero();
    for (Index k = c.nb.begin(moved); k < c.nb.end(moved); ++k) n += c.nb.pair(moved, k).grad_W();
    const Vec<2>& dr = c.shift[moved];
    EXPECT_NEAR(dr.dot(n.normalized()), 0.0, 1e-12 * dr.norm());
    EXPECT_LT(dr[0], -1e-3 * kD0);  // back towards its place
    // deeper particles keep the whole shift: one displaced up at mid-depth is sent back down
    const Index deep = c.nearest(Vec<2>(0.2, 0.045));
    c.pa.x[deep] += Vec<2>(0.0, 0.2 * kD0);
    build_neighbours<2>(c.pa.x, c.prm.kernel, c.grid, c.nb);
    particle_shifting<2>(c.prm, c.pa, c.nb, flags, 1.0, 1e-3, c.shift);
    EXPECT_LT(c.shift[deep][1], -1e-3 * kD0);
}

// walls and bodies do not shift; a fluid particle driven at a wall stops 3/4 d0 from the
// nearest wall particle's layer (the lattice distance is d0: at most a quarter d0 closer)
TEST(ParticleShifting, WallsAndBodiesStayAndFluidStopsShortOfAWall) {
    Cloud c;
    c.prm.shifting.max_fraction = 1.0;  // a cap of d0: only the wall rule limits the shift
    c.lattice(12, 8);                   // water on a bed at y = 0
    for (int a = 0; a < 12; ++a)
        for (int b = 0; b < 4; ++b)
            c.add(Vec<2>((a + 0.5) * kD0, -(b + 0.5) * kD0), Kind::Wall, Vec<2>(0, 1));
    const Index body = c.add(Vec<2>(0.065, 0.085), Kind::Solid);  // on the water, a cut support
    const Index i = c.nearest(Vec<2>(0.055, 0.005));              // first row, full support
    c.add(c.pa.x[i] + Vec<2>(0.0, 0.3 * kD0));  // a close neighbour above pushes i down
    c.run(20.0, 2e-3);
    for (Index w = 0; w < static_cast<Index>(c.pa.size()); ++w) {
        if (c.pa.kind[w] != Kind::Fluid) {
            EXPECT_EQ(c.shift[w], Vec<2>::Zero()) << w;
        }
    }
    EXPECT_EQ(c.shift[body], Vec<2>::Zero());
    // i is pushed down: a quarter d0 of its way to the wall layer at y = -d0/2, no more
    EXPECT_LT(c.shift[i][1], -0.2 * kD0);
    EXPECT_NEAR(c.pa.x[i][1] + c.shift[i][1] - (-0.5 * kD0), 0.75 * kD0, 1e-12 * kD0);
    // the rule did bind: with the wall particles taken for fluid (no wall to stop at) the same
    // particle goes further, to the cap
    for (Kind& k : c.pa.kind) k = k == Kind::Wall ? Kind::Fluid : k;
    c.run(20.0, 2e-3);
    EXPECT_LT(c.shift[i][1], -0.3 * kD0);
}

}  // namespace
}  // namespace isph::particle_shifting_test
