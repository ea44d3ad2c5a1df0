// The assembled pressure Poisson equation (pressure/pressure_poisson.cpp) on manufactured
// solutions. The system is A p = b with A = -Laplacian of eq. (2.16) in div(1/rho grad P) form,
// so for a known pressure field p every row's A p - b is minus the Laplacian of p over rho (and
// its source): a quadratic p gives -(2 a + 2 c) / rho0, a linear one 0, and a hydrostatic column
// on mirror walls is an exact solution. The source is eq. (2.3) per unit density, the matrix is
// symmetric positive definite, and free-surface particles are Dirichlet rows.
#include "sim/pressure/pressure_poisson.hpp"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Dense>
#include <cmath>
#include <functional>
#include <vector>

#include "sim/boundaries/dummy_particles.hpp"

namespace isph::pressure_poisson_test {
namespace {

constexpr Real kD0 = 0.01, kRho0 = 1000;

// a block of nx x ny fluid particles at (a + 1/2) d0, the outer `rim` layers flagged as free
// surface (rim 4 > 3h / d0 = 3.9: every unknown row then has a full support); optionally a tank
// of dummies round its sides and bed (top open)
struct Block {
    Params<2> prm;
    Particles<2> pa;
    NeighbourList<2> nb;
    CellGrid<2> grid;
    std::vector<Vec<2>> u_star, grad_p;
    std::vector<Real> div_u, rho, p_surface;
    std::vector<std::uint8_t> surface, near_surface;
    Real dt = 1e-3;

    Block(int nx, int ny, int rim, bool tank = false, bool top_only = false) {
        prm.d0 = kD0;
        prm.kernel = QuinticKernel<2>{1.3 * kD0};
        prm.rho0 = kRho0;
        prm.volume = kD0 * kD0;
        prm.g = Vec<2>(0, -9.81);
        for (int a = 0; a < nx; ++a)
            for (int b = 0; b < ny; ++b) {
                pa.add(Vec<2>((a + 0.5) * kD0, (b + 0.5) * kD0), Vec<2>::Zero(), kRho0 * prm.volume,
                       kRho0, Kind::Fluid, -1);
                const bool edge =
                    top_only ? b >= ny - rim : a < rim || b < rim || a >= nx - rim || b >= ny - rim;
                surface.push_back(edge);
            }
        if (tank) {
            const std::size_t n0 = pa.size();
            seed_tank<2>(pa, Vec<2>::Zero(), Vec<2>(nx * kD0, ny * kD0), kD0,
                         wall_layers(prm.kernel.h, kD0), kRho0, 0);
            surface.resize(pa.size(), 0);
            EXPECT_GT(pa.size(), n0);
        }
        const std::size_t n = pa.size();
        build_neighbours<2>(pa.x, prm.kernel, grid, nb);
        u_star.assign(n, Vec<2>::Zero());
        grad_p.assign(n, Vec<2>::Zero());
        div_u.assign(n, 0.0);
        rho.assign(n, kRho0);
        near_surface.assign(n, 0);
    }
    PpeSystem assemble() const {
        PpeSystem sys;
        assemble_pressure_poisson<2>(
            prm,
            PpeInputs<2>{
                pa, nb, u_star, div_u, rho, surface, grad_p, dt, {}, p_surface, near_surface},
            sys);
        return sys;
    }
    /// A p - b per row, p the field P at the unknowns' positions.
    std::vector<Real> residual(const PpeSystem& sys,
                               const std::function<Real(const Vec<2>&)>& P) const {
        std::vector<Real> p(sys.particle_of_row.size()), Ap(p.size());
        for (std::size_t r = 0; r < p.size(); ++r) p[r] = P(pa.x[sys.particle_of_row[r]]);
        sys.A.multiply(p, Ap);
        for (std::size_t r = 0; r < p.size(); ++r) Ap[r] -= sys.b[r];
        return Ap;
    }
    /// Dirichlet values P(x) at the surface particles (the rest 0).
    void surface_values(const std::function<Real(const Vec<2>&)>& P) {
        p_surface.assign(pa.size(), 0.0);
        for (std::size_t i = 0; i < pa.size(); ++i)
            if (surface[i]) p_surface[i] = P(pa.x[i]);
    }
};

Eigen::MatrixXd dense(const CsrMatrix& A) {
    Eigen::MatrixXd M = Eigen::MatrixXd::Zero(A.rows, A.rows);
    for (Index r = 0; r < A.rows; ++r)
        for (Index k = A.row_ptr[r]; k < A.row_ptr[r + 1]; ++k) M(r, A.col[k]) = A.val[k];
    return M;
}

// p = 3 + 5x - 2y + 40x^2 + 25xy + 60y^2 [Pa, x in m]: lap p = 2 (40 + 60) = 200 Pa/m^2
Real quadratic(const Vec<2>& x) {
    return 3 + 5 * x[0] - 2 * x[1] + 40 * x[0] * x[0] + 25 * x[0] * x[1] + 60 * x[1] * x[1];
}
constexpr Real kLapQuadratic = 200;

// every unknown row of a full support (the surface rim carrying P's own values) gives
// A p - b = -lap p / rho0. Tolerance 0.2% (measured 0.05%): the lattice sum sum_j V (-dW/dr / r)
// r_ij (x) r_ij is the identity only to the quintic kernel's aliasing on the d0 lattice (the kernel
// moment is I within 2e-3, SphOperators.LatticeSumsOfKernelAndGradient), and eta^2 = 1e-4 h^2 takes
// at most 1e-4 h^2 / d0^2 = 1.7e-4 more
TEST(PressurePoisson, QuadraticPressureGivesItsLaplacianOnEveryRow) {
    Block blk(20, 20, 4);
    blk.surface_values(quadratic);
    const PpeSystem sys = blk.assemble();
    ASSERT_EQ(sys.A.rows, 12 * 12);
    const std::vector<Real> res = blk.residual(sys, quadratic);
    for (std::size_t r = 0; r < res.size(); ++r)
        ASSERT_NEAR(res[r], -kLapQuadratic / kRho0, 2e-3 * kLapQuadratic / kRho0) << "row " << r;
}

// a linear p: A p - b = 0 on every row to round-off, on a full support (by the lattice's
// symmetry, sum_j K_ij r_ij = 0) and on the truncated support at the block's edge, where the
// consistency term -c . grad P (c = sum_j K_ij (x_j - x_i)) with the lagged gradient takes
// out what the truncation leaves; without the term the edge rows are far off
TEST(PressurePoisson, LinearPressureIsExactOnFullAndTruncatedSupports) {
    const Vec<2> G(700.0, -9810.0);  // [Pa/m]
    auto P = [&](const Vec<2>& x) { return 50.0 + G.dot(x); };
    // full support: Dirichlet rim with P's values
    {
        Block blk(16, 16, 4);
        blk.surface_values(P);
        blk.prm.laplacian_correction = false;
        for (const Real r : blk.residual(blk.assemble(), P)) ASSERT_NEAR(r, 0.0, 1e-9);
    }
    // truncated support: no surface at all, every particle a row
    Block blk(16, 16, 0);
    blk.grad_p.assign(blk.pa.size(), G);
    blk.prm.laplacian_correction = true;
    const PpeSystem sys = blk.assemble();
    ASSERT_EQ(sys.A.rows, 16 * 16);
    const std::vector<Real> res = blk.residual(sys, P);
    // a row's terms are K |G| r ~ 20 x 100 Pa (sum K = the diagonal, ~ 2 / (rho0 d0^2) = 20):
    // 1e-7 is 5e-11 of them, round-off
    for (const Real r : res) ASSERT_NEAR(r, 0.0, 1e-7);
    blk.prm.laplacian_correction = false;
    const std::vector<Real> off = blk.residual(blk.assemble(), P);
    Real worst = 0;
    for (const Real r : off) worst = std::max(worst, std::abs(r));
    EXPECT_GT(worst, 100.0);  // measured 760: the edge rows' one-sided stencil
}

// free-surface particles are not unknowns; their value P = 0 (the paper) or, when given,
// p_surface enters the right-hand side with its pair weight: a constant field is then exact
TEST(PressurePoisson, SurfaceParticlesAreDirichletRows) {
    Block blk(16, 16, 4);
    for (std::size_t i = 0; i < blk.pa.size(); ++i) blk.pa.p[i] = 1e5 + i;  // never read
    const PpeSystem zero = blk.assemble();
    Index unknowns = 0;
    for (std::size_t i = 0; i < blk.pa.size(); ++i) {
        const Index r = zero.row_of_particle[i];
        if (blk.surface[i]) {
            EXPECT_EQ(r, -1) << "surface particle " << i;
        } else {
            ASSERT_GE(r, 0);
            EXPECT_EQ(zero.particle_of_row[r], static_cast<Index>(i));
            ++unknowns;
        }
    }
    EXPECT_EQ(zero.A.rows, unknowns);
    EXPECT_EQ(unknowns, 8 * 8);
    // P = 0 at the surface: no source, no surface value: b = 0 whatever the particles hold
    for (const Real b : zero.b) EXPECT_EQ(b, 0.0);
    // a constant 2 kPa inside and on the surface: A p - b = 0 (constant field, zero Laplacian)
    auto C = [](const Vec<2>&) { return 2000.0; };
    blk.surface_values(C);
    const PpeSystem held = blk.assemble();
    for (const Real r : blk.residual(held, C)) ASSERT_NEAR(r, 0.0, 1e-9);
    // with the surface at P = 0 instead the rows next to it see a drop: A p - b > 0 there only
    const std::vector<Real> cut = blk.residual(zero, C);
    Index touching = 0;
    for (std::size_t r = 0; r < cut.size(); ++r) {
        const Index i = zero.particle_of_row[r];
        bool near = false;
        for (Index k = blk.nb.begin(i); k < blk.nb.end(i); ++k)
            near |= blk.surface[blk.nb.j[k]] != 0;
        if (near) {
            EXPECT_GT(cut[r], 0.0);
            ++touching;
        } else {
            EXPECT_NEAR(cut[r], 0.0, 1e-9);
        }
    }
    EXPECT_GT(touching, 0);
}

// the source of eq. (2.3) per unit density: L p = div u* / dt + alpha (rho0 - <rho>) / (rho0 dt^2),
// so b = -(that) with A = -L (eq. (2.3) of the paper divided by rho0). Exact to round-off: the
// code evaluates this expression
TEST(PressurePoisson, SourceIsEq23PerUnitDensity) {
    Block blk(16, 16, 4);
    blk.prm.alpha = 0.35;
    for (std::size_t i = 0; i < blk.pa.size(); ++i) {
        const Vec<2>& x = blk.pa.x[i];
        blk.div_u[i] = 0.3 - 4.0 * x[0] + 2.0 * x[1];                           // [1/s]
        blk.rho[i] = kRho0 * (1.0 + 0.02 * std::sin(40 * x[0]) - 0.01 * x[1]);  // [kg/m^3]
    }
    const Real dt = blk.dt;
    auto check = [&](const PpeSystem& sys, bool alpha_near_surface) {
        for (Index r = 0; r < sys.A.rows; ++r) {
            const Index i = sys.particle_of_row[r];
            const Real a = alpha_near_surface || !blk.near_surface[i] ? blk.prm.alpha : 0.0;
            const Real source = blk.div_u[i] / dt + a * (kRho0 - blk.rho[i]) / (kRho0 * dt * dt);
            ASSERT_NEAR(sys.b[r], -source, 1e-12 * std::abs(source) + 1e-12) << "row " << r;
        }
    };
    check(blk.assemble(), true);
    // DensityInvariance::AwayFromSurface: no alpha term on rows within 2h of the surface
    for (std::size_t i = 0; i < blk.pa.size(); ++i) blk.near_surface[i] = blk.pa.x[i][1] > 0.1;
    blk.prm.density_invariance = DensityInvariance::AwayFromSurface;
    check(blk.assemble(), false);
    blk.prm.density_invariance = DensityInvariance::Everywhere;
    check(blk.assemble(), true);
}

// A is symmetric, its diagonal positive, its off-diagonal entries negative and its rows sum to
// >= 0 (> 0 exactly where a Dirichlet particle is in reach): an M-matrix, and LLT succeeds
TEST(PressurePoisson, MatrixIsSymmetricPositiveDefinite) {
    Block blk(20, 20, 4);  // 12 x 12 unknowns, the middle 6 x 6 out of the surface's reach
    const PpeSystem sys = blk.assemble();
    const Eigen::MatrixXd M = dense(sys.A);
    Index inner = 0;
    for (Index r = 0; r < sys.A.rows; ++r) {
        for (Index k = sys.A.row_ptr[r]; k + 1 < sys.A.row_ptr[r + 1]; ++k)
            ASSERT_LT(sys.A.col[k], sys.A.col[k + 1]);  // the solvers' CSR contract
        EXPECT_GT(M(r, r), 0.0);
        Real sum = 0;
        for (Index c = 0; c < sys.A.rows; ++c) {
            if (c != r) {
                EXPECT_LE(M(r, c), 0.0);
            }
            // K_ij is the same expression of r_ij^2 and dW/dr / r from both ends
            EXPECT_NEAR(M(r, c), M(c, r), 1e-14 * M(r, r));
            sum += M(r, c);
        }
        const Index i = sys.particle_of_row[r];
        bool dirichlet = false;
        for (Index k = blk.nb.begin(i); k < blk.nb.end(i); ++k)
            dirichlet |= blk.surface[blk.nb.j[k]] != 0;
        if (dirichlet) {
            EXPECT_GT(sum, 1e-6 * M(r, r));
        } else {
            EXPECT_NEAR(sum, 0.0, 1e-12 * M(r, r));
            ++inner;
        }
    }
    EXPECT_EQ(inner, 6 * 6);
    Eigen::LLT<Eigen::MatrixXd> llt(M);
    EXPECT_EQ(llt.info(), Eigen::Success);
}

// the manufactured solution end to end: with div u* = dt lap p / rho0 and the surface holding
// p's values, solving A x = b gives back p. Tolerance 2e-4 of max |p|: the Laplacian's
// truncation error (0.2% bound, above) integrated over the 0.08 m wide unknown block,
// ~0.2% lap L^2 / 8 = 3e-4 Pa against p ~ 5 Pa (measured 1.3e-5 of max |p|)
TEST(PressurePoisson, SolvingRecoversAManufacturedPressure) {
    Block blk(16, 16, 4);
    blk.surface_values(quadratic);
    blk.div_u.assign(blk.pa.size(), blk.dt * kLapQuadratic / kRho0);
    blk.prm.alpha = 0.5;  // rho = rho0: the density term is 0
    const PpeSystem sys = blk.assemble();
    const Eigen::MatrixXd M = dense(sys.A);
    const Eigen::VectorXd b = Eigen::Map<const Eigen::VectorXd>(sys.b.data(), sys.A.rows);
    const Eigen::VectorXd x = M.llt().solve(b);
    Real err = 0, pmax = 0;
    for (Index r = 0; r < sys.A.rows; ++r) {
        const Real p = quadratic(blk.pa.x[sys.particle_of_row[r]]);
        err = std::max(err, std::abs(x[r] - p));
        pmax = std::max(pmax, std::abs(p));
    }
    EXPECT_LT(err, 2e-4 * pmax) << "max error " << err << " Pa of " << pmax;
}

// still water in a tank of mirror walls (the stabilised rule): the hydrostatic
// P = rho0 g (H - y) is an exact solution of every row. u* = g dt after the predictor, the
// walls' Neumann term rho/dt (u* - u_w) . n dn and the lagged gradient's tangential part make
// each wall pair's P_w - P_i = rho0 g . (x_w - x_i), the top rows' truncated support is
// consistent through -c . grad P, and the source is 0 (div u* = 0, rho = rho0)
TEST(PressurePoisson, HydrostaticColumnOnMirrorWallsIsAnExactSolution) {
    Block blk(12, 16, 1, /*tank=*/true, /*top_only=*/true);
    const Real H = 16 * kD0;
    auto P = [&](const Vec<2>& x) { return kRho0 * 9.81 * (H - x[1]); };
    blk.prm.alpha = 0.5;
    blk.prm.wall_pressure = WallPressure::MirrorNeumann;
    for (std::size_t i = 0; i < blk.pa.size(); ++i) {
        if (blk.pa.kind[i] != Kind::Fluid) continue;
        blk.u_star[i] = blk.dt * blk.prm.g;
        blk.grad_p[i] = kRho0 * blk.prm.g;
    }
    blk.surface_values(P);
    const PpeSystem sys = blk.assemble();
    for (Index r = 0; r < sys.A.rows; ++r)
        ASSERT_EQ(blk.pa.kind[sys.particle_of_row[r]], Kind::Fluid);
    const std::vector<Real> res = blk.residual(sys, P);
    // a row's terms are K P ~ 1e3 (K ~ 1/(rho0 d0^2) = 10, P ~ 1.5 kPa): round-off 1e-10
    for (std::size_t r = 0; r < res.size(); ++r) ASSERT_NEAR(res[r], 0.0, 1e-8) << "row " << r;
}

// the paper's rule: every wall dummy with a fluid particle within the support 3h is an unknown
// with the fluid's equation; a deeper one (no fluid in reach) would be an isolated row and is
// held at P = 0 instead
TEST(PressurePoisson, PaperRuleMakesWallsInReachOfTheFluidUnknowns) {
    Block blk(10, 8, 1, /*tank=*/true, /*top_only=*/true);
    blk.prm.wall_pressure = WallPressure::PpeUnknowns;
    const PpeSystem sys = blk.assemble();
    const Real reach = blk.prm.kernel.support();
    Index walls_in_reach = 0, walls = 0, fluid_rows = 0;
    for (std::size_t w = 0; w < blk.pa.size(); ++w) {
        if (blk.pa.kind[w] == Kind::Fluid) {
            fluid_rows += !blk.surface[w];
            EXPECT_EQ(sys.row_of_particle[w] >= 0, !blk.surface[w]);
            continue;
        }
        bool in_reach = false;
        for (std::size_t i = 0; i < blk.pa.size(); ++i)
            in_reach |= blk.pa.kind[i] == Kind::Fluid && (blk.pa.x[i] - blk.pa.x[w]).norm() < reach;
        EXPECT_EQ(sys.row_of_particle[w] >= 0, in_reach) << "wall " << w;
        walls_in_reach += in_reach;
        ++walls;
    }
    EXPECT_EQ(sys.A.rows, fluid_rows + walls_in_reach);
    EXPECT_LT(walls_in_reach, walls);  // the deepest layer is out of reach
}

}  // namespace
}  // namespace isph::pressure_poisson_test
