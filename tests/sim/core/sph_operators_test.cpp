// SPH operators: lattice sums, corrected gradient exact for linear fields on full and truncated
// supports (beside a mirror wall: boundaries/wall_pressure_test.cpp), eq. (2.12) and the velocity
// divergence (2.13) of linear fields inside, consistent Laplacian, position divergence.
#include "sim/core/sph_operators.hpp"

#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "sim/core/neighbour_grid.hpp"

namespace isph::sph_operators_test {
namespace {

struct Lattice {
    std::vector<Vec<2>> x;
    double d0 = 0.01;
    QuinticKernel<2> k{1.3 * 0.01};
    NeighbourList<2> nb;
    CellGrid<2> grid;
    // n x m block, optionally cut at y > ycut (a free surface)
    Lattice(int n, int m, double ycut = 1e9) {
        for (int a = 0; a < n; ++a)
            for (int b = 0; b < m; ++b) {
                Vec<2> p((a + 0.5) * d0, (b + 0.5) * d0);
                if (p[1] < ycut) x.push_back(p);
            }
        build_neighbours<2>(x, k, grid, nb);
    }
    Index nearest(const Vec<2>& p) const {
        Index best = 0;
        for (Index i = 0; i < static_cast<Index>(x.size()); ++i)
            if ((x[i] - p).norm() < (x[best] - p).norm()) best = i;
        return best;
    }
};

TEST(SphOperators, NeighbourRowsAreSortedAndSymmetric) {
    Lattice L(12, 10);
    for (Index i = 0; i < L.nb.rows(); ++i)
        for (Index k = L.nb.begin(i); k + 1 < L.nb.end(i); ++k) EXPECT_LT(L.nb.j[k], L.nb.j[k + 1]);
    // every pair within 3h is found, in both rows
    std::size_t pairs = 0;
    for (std::size_t i = 0; i < L.x.size(); ++i)
        for (std::size_t j = 0; j < L.x.size(); ++j)
            if (i != j && (L.x[i] - L.x[j]).norm() < L.k.support()) ++pairs;
    EXPECT_EQ(pairs, L.nb.j.size());
}

TEST(SphOperators, LatticeSumsOfKernelAndGradient) {
    Lattice L(30, 30);
    const Index i = L.nearest(Vec<2>(0.15, 0.15));
    std::vector<Real> m(L.x.size(), 1000 * L.d0 * L.d0);
    // summation density of a full lattice: rho0 within 0.1%
    EXPECT_NEAR(sph::density<2>(i, L.nb, m, L.k.W(0)), 1000.0, 1.0);
    // position divergence is the dimension in the interior
    EXPECT_NEAR(sph::position_divergence<2>(i, L.nb, L.d0 * L.d0), 2.0, 2e-3);
    // kernel moment is the identity
    const Mat<2> B = sph::kernel_moment<2>(i, L.nb, L.d0 * L.d0);
    EXPECT_NEAR((B - Mat<2>::Identity()).norm(), 0.0, 2e-3);
}

// The density stage sums number density, position divergence and the kernel moment in one
// pass (row_geometry): each must keep the bits of its own function, on every row of a jittered
// 2D block with a free surface and of a 3D cloud, with and without the moment.
template <int D>
void expect_row_geometry_has_the_bits_of_its_sums(const std::vector<Vec<D>>& x, Real d0) {
    const QuinticKernel<D> k{1.3 * d0};
    CellGrid<D> grid;
    NeighbourList<D> nb;
    build_neighbours<D>(x, k, grid, nb);
    const Real V = D == 2 ? d0 * d0 : d0 * d0 * d0, W0 = k.W(0);
    for (Index i = 0; i < nb.rows(); ++i) {
        const sph::RowGeometry<D> g = sph::row_geometry<D, true>(i, nb, V, W0);
        const sph::RowGeometry<D> h = sph::row_geometry<D, false>(i, nb, V, W0);
        ASSERT_EQ(g.number_density, sph::number_density<D>(i, nb, V, W0)) << "row " << i;
        ASSERT_EQ(g.div_r, sph::position_divergence<D>(i, nb, V)) << "row " << i;
        ASSERT_EQ(g.B, sph::kernel_moment<D>(i, nb, V)) << "row " << i;
        ASSERT_EQ(h.number_density, g.number_density);
        ASSERT_EQ(h.div_r, g.div_r);
        ASSERT_EQ(h.B, Mat<D>::Zero());
    }
}

TEST(SphOperators, RowGeometryHasTheBitsOfItsThreeSums) {
    const Real d0 = 0.01;
    std::mt19937 gen(21);
    std::uniform_real_distribution<Real> u(-0.3, 0.3);
    std::vector<Vec<2>> x2;
    for (int a = 0; a < 20; ++a)
        for (int b = 0; b < 14; ++b)
            x2.emplace_back((a + 0.5 + u(gen)) * d0, (b + 0.5 + u(gen)) * d0);
    expect_row_geometry_has_the_bits_of_its_sums<2>(x2, d0);
    std::vector<Vec<3>> x3;
    for (int a = 0; a < 9; ++a)
        for (int b = 0; b < 9; ++b)
            for (int c = 0; c < 7; ++c)
                x3.emplace_back((a + 0.5 + u(gen)) * d0, (b + 0.5 + u(gen)) * d0,
                                (c + 0.5 + u(gen)) * d0);
    expect_row_geometry_has_the_bits_of_its_sums<3>(x3, d0);
}

TEST(SphOperators, CorrectedGradientIsExactForLinearFieldAtTheFreeSurface) {
    Lattice L(30, 30, 0.2);  // rows above y = 0.2 removed
    const double V = L.d0 * L.d0;
    auto P = [](const Vec<2>& p) { return 3.0 + 7.0 * p[0] - 11.0 * p[1]; };
    for (const Vec<2>& at : {Vec<2>(0.15, 0.195), Vec<2>(0.15, 0.175), Vec<2>(0.15, 0.10)}) {
        const Index i = L.nearest(at);
        const Mat<2> Lc = sph::gradient_correction<2>(sph::kernel_moment<2>(i, L.nb, V));
        const Vec<2> g = sph::pressure_gradient_corrected<2>(
            i, L.nb, V, Lc, P(L.x[i]), [&](Index j, Index) { return P(L.x[j]); });
        EXPECT_NEAR(g[0], 7.0, 1e-9);
        EXPECT_NEAR(g[1], -11.0, 1e-9);
    }
    // eq. (2.12) is not: on the surface layer it misses about half of the gradient
    const Index top = L.nearest(Vec<2>(0.15, 0.195));
    std::vector<Real> m(L.x.size(), 1000 * V), rho(L.x.size(), 1000.0);
    const Vec<2> gs = sph::pressure_gradient_symmetric<2>(
        top, L.nb, m, rho, P(L.x[top]), [&](Index j, Index) { return P(L.x[j]); });
    EXPECT_GT(std::abs(gs[1] + 11.0), 2.0);
}

TEST(SphOperators, ConsistentLaplacianVanishesForLinearFieldOnTruncatedSupport) {
    Lattice L(30, 30, 0.2);
    const double V = L.d0 * L.d0, eta2 = 1e-4 * L.k.h * L.k.h;
    const Vec<2> grad(0.0, -9810.0);  // hydrostatic
    auto P = [&](const Vec<2>& p) { return grad.dot(p); };
    const Index i = L.nearest(Vec<2>(0.15, 0.185));
    double lap = 0;
    Vec<2> c = Vec<2>::Zero();
    for (Index k = L.nb.begin(i); k < L.nb.end(i); ++k) {
        const Pair<2> q = L.nb.pair(i, k);
        const double K = sph::laplacian_weight(V, 1000, 1000, q.r_ij.squaredNorm(), q.dW_r, eta2);
        lap += K * (P(L.x[L.nb.j[k]]) - P(L.x[i]));
        c -= K * q.r_ij;
    }
    // uncorrected: a large spurious Laplacian (the layer under the surface gets too much pressure)
    EXPECT_GT(std::abs(lap), 1.0);
    EXPECT_NEAR(lap - c.dot(grad), 0.0, 1e-8 * std::abs(lap));
}

TEST(SphOperators, ViscousLaplacianOfQuadraticVelocity) {
    Lattice L(40, 40);
    const double V = L.d0 * L.d0, eta2 = 1e-4 * L.k.h * L.k.h;
    std::vector<Vec<2>> u(L.x.size());
    for (std::size_t i = 0; i < u.size(); ++i)
        u[i] = Vec<2>(L.x[i][1] * L.x[i][1], 0.0);  // lap = (2, 0)
    const Index i = L.nearest(Vec<2>(0.2, 0.2));
    const Vec<2> lap = sph::viscous_laplacian<2>(i, L.nb, V, 1.0, eta2, u);
    EXPECT_NEAR(lap[0], 2.0, 0.02);
    EXPECT_NEAR(lap[1], 0.0, 1e-9);
}

// eq. (2.12) inside a full lattice: V sum_j (P_j + P_i) grad W_ij = V sum_j (P_j - P_i) grad W_ij
// + 2 P_i V sum_j grad W_ij, the kernel moment (I to 2e-3) applied to grad P plus 2 P_i times the
// lattice's sum of grad W (0 by symmetry): grad P to 0.5% of |grad P| (measured 0.06%). What
// the P_i term is there for: the pair forces m_i m_j (P_i / rho_i^2 + P_j / rho_j^2) grad W_ij
// are antisymmetric, so the pressure forces sum to zero (momentum is conserved) for any P and
// rho on any cloud, a jittered one with a free surface here, to round-off (1e-12 of the sum of
// the forces' sizes)
TEST(SphOperators, SymmetricGradientOfALinearPressureAndItsMomentum) {
    Lattice L(30, 30);
    const double V = L.d0 * L.d0;
    auto P = [](const Vec<2>& p) { return 2000.0 + 7000.0 * p[0] - 9810.0 * p[1]; };
    const Index i = L.nearest(Vec<2>(0.15, 0.15));
    std::vector<Real> m(L.x.size(), 1000 * V), rho(L.x.size(), 1000.0);
    const Vec<2> g = sph::pressure_gradient_symmetric<2>(i, L.nb, m, rho, P(L.x[i]),
                                                         [&](Index j, Index) { return P(L.x[j]); });
    EXPECT_NEAR(g[0], 7000.0, 5e-3 * 9810.0);
    EXPECT_NEAR(g[1], -9810.0, 5e-3 * 9810.0);
    // momentum: sum_i (m_i / rho_i) grad P_i = 0 on a jittered block with any P and rho
    std::mt19937 gen(5);
    std::uniform_real_distribution<Real> jitter(-0.25, 0.25);
    std::vector<Vec<2>> x;
    for (int a = 0; a < 16; ++a)
        for (int b = 0; b < 12; ++b)
            x.emplace_back((a + 0.5 + jitter(gen)) * L.d0, (b + 0.5 + jitter(gen)) * L.d0);
    CellGrid<2> grid;
    NeighbourList<2> nb;
    build_neighbours<2>(x, L.k, grid, nb);
    std::vector<Real> p(x.size()), mj(x.size(), 1000 * V), rj(x.size());
    for (std::size_t k = 0; k < x.size(); ++k) {
        p[k] = 1000.0 + 800.0 * std::sin(60 * x[k][0]) * std::cos(45 * x[k][1]);
        rj[k] = 1000.0 * (1.0 + 0.03 * std::sin(90 * x[k][1]));
    }
    Vec<2> total = Vec<2>::Zero();
    Real size = 0;
    for (Index k = 0; k < nb.rows(); ++k) {
        const Vec<2> f = mj[k] / rj[k] *
                         sph::pressure_gradient_symmetric<2>(k, nb, mj, rj, p[k],
                                                             [&](Index j, Index) { return p[j]; });
        total += f;
        size += f.norm();
    }
    ASSERT_GT(size, 0.0);
    EXPECT_LT(total.norm(), 1e-12 * size);
}

// eq. (2.13) for u = u0 + G x: V sum_j (u_j - u_i) . r_ij dW/dr / r = tr(G B) with B the kernel
// moment, so div u = tr G inside to B's lattice error (2e-3 |G|; measured 3.5e-4); a rigid
// rotation (G antisymmetric) has r . G r = 0 pair by pair: no divergence on any support, the
// free surface's included, to round-off (measured 2e-18 1/s)
TEST(SphOperators, VelocityDivergenceOfALinearVelocity) {
    Lattice L(30, 30, 0.2);  // rows above y = 0.2 removed
    const double V = L.d0 * L.d0;
    Mat<2> G;
    G << 3.0, 1.5, -2.0, -0.7;  // div u = 2.3 [1/s]
    const Vec<2> u0(0.4, -0.1);
    auto div_of = [&](const Mat<2>& grad, Index i) {
        auto u = [&](Index j) -> Vec<2> { return u0 + grad * L.x[j]; };
        return sph::velocity_divergence<2>(i, L.nb, V, u(i), [&](Index j, Index) { return u(j); });
    };
    const Index inside = L.nearest(Vec<2>(0.15, 0.10));
    EXPECT_NEAR(div_of(G, inside), 2.3, 2e-3 * G.norm());
    // compression is negative
    EXPECT_NEAR(div_of(-G, inside), -2.3, 2e-3 * G.norm());
    Mat<2> rot;
    rot << 0.0, -4.0, 4.0, 0.0;  // omega = 4 rad/s
    for (const Vec<2>& at : {Vec<2>(0.15, 0.10), Vec<2>(0.15, 0.195), Vec<2>(0.005, 0.195)})
        EXPECT_NEAR(div_of(rot, L.nearest(at)), 0.0, 1e-12);
}

}  // namespace
}  // namespace isph::sph_operators_test
