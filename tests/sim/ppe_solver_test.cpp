// Jacobi-PCG against Eigen's ConjugateGradient on an SPD Poisson matrix; residual reached;
// warm start; bit-identical for any thread count.
#include "ppe_solver.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCore>
#include <cstring>
#include <vector>

namespace isph {
namespace {

// 5-point Laplacian with Dirichlet boundary, n x n unknowns, as CSR (ascending columns)
CsrMatrix poisson(int n) {
    CsrMatrix A;
    A.rows = n * n;
    A.row_ptr.push_back(0);
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            const int r = i * n + j;
            auto add = [&](int c, double v) { A.col.push_back(c); A.val.push_back(v); };
            if (i > 0) add(r - n, -1);
            if (j > 0) add(r - 1, -1);
            add(r, 4.0 + 0.01 * ((i * 7 + j * 3) % 5));  // uneven diagonal: Jacobi matters
            if (j < n - 1) add(r + 1, -1);
            if (i < n - 1) add(r + n, -1);
            A.row_ptr.push_back(static_cast<Index>(A.col.size()));
        }
    return A;
}

std::vector<Real> rhs(int m) {
    std::vector<Real> b(m);
    for (int i = 0; i < m; ++i) b[i] = std::sin(0.37 * i) + 0.1 * (i % 11);
    return b;
}

TEST(PpeSolver, ReachesRelativeResidualAndAgreesWithEigen) {
    const CsrMatrix A = poisson(60);
    const std::vector<Real> b = rhs(A.rows);
    std::vector<Real> p(A.rows, 0.0);
    const SolveReport rep = solve_jacobi_pcg(A, b, p, 1e-9, 5000);
    EXPECT_TRUE(rep.converged);
    EXPECT_LE(rep.relative_residual, 1e-9);
    EXPECT_GT(rep.iterations, 10);

    Eigen::SparseMatrix<double> E(A.rows, A.rows);
    std::vector<Eigen::Triplet<double>> t;
    for (Index r = 0; r < A.rows; ++r)
        for (Index k = A.row_ptr[r]; k < A.row_ptr[r + 1]; ++k) t.emplace_back(r, A.col[k], A.val[k]);
    E.setFromTriplets(t.begin(), t.end());
    Eigen::ConjugateGradient<Eigen::SparseMatrix<double>, Eigen::Lower | Eigen::Upper> cg;
    cg.setTolerance(1e-12);
    cg.compute(E);
    const Eigen::VectorXd ref = cg.solve(Eigen::Map<const Eigen::VectorXd>(b.data(), A.rows));
    double err = 0, nrm = 0;
    for (Index i = 0; i < A.rows; ++i) { err = std::max(err, std::abs(p[i] - ref[i])); nrm = std::max(nrm, std::abs(ref[i])); }
    EXPECT_LE(err / nrm, 1e-8);
}

TEST(PpeSolver, WarmStartFromTheSolutionTakesNoIterations) {
    const CsrMatrix A = poisson(30);
    const std::vector<Real> b = rhs(A.rows);
    std::vector<Real> p(A.rows, 0.0);
    solve_jacobi_pcg(A, b, p, 1e-10, 5000);
    const SolveReport again = solve_jacobi_pcg(A, b, p, 1e-9, 5000);
    EXPECT_EQ(again.iterations, 0);
    EXPECT_TRUE(again.converged);
}

TEST(PpeSolver, ReportsNonConvergence) {
    const CsrMatrix A = poisson(40);
    const std::vector<Real> b = rhs(A.rows);
    std::vector<Real> p(A.rows, 0.0);
    const SolveReport rep = solve_jacobi_pcg(A, b, p, 1e-9, 5);
    EXPECT_FALSE(rep.converged);
    EXPECT_EQ(rep.iterations, 5);
    EXPECT_GT(rep.relative_residual, 1e-9);
}

TEST(PpeSolver, BitIdenticalForOneAndTwoThreads) {
    const CsrMatrix A = poisson(90);  // > one reduction block
    const std::vector<Real> b = rhs(A.rows);
    std::vector<Real> p1(A.rows, 0.0), p2(A.rows, 0.0);
    const int saved = omp_get_max_threads();
    omp_set_num_threads(1);
    solve_jacobi_pcg(A, b, p1, 1e-9, 5000);
    omp_set_num_threads(2);
    solve_jacobi_pcg(A, b, p2, 1e-9, 5000);
    omp_set_num_threads(saved);
    EXPECT_EQ(0, std::memcmp(p1.data(), p2.data(), p1.size() * sizeof(Real)));
}

}  // namespace
}  // namespace isph

namespace isph {
namespace {

// IC-PCG: the same solution as Jacobi-PCG to the tolerance, in fewer iterations (measured: 88
// against 161 on this 5-point matrix, where AMD ordering weakens IC(0); 29 against 145 on the
// dam break's SPH matrices), bit-identical for 1 and 2 threads, and chosen by name
TEST(PpeSolverIc, SameSolutionInFewerIterationsAndBitIdentical) {
    const CsrMatrix A = poisson(90);
    const std::vector<Real> b = rhs(A.rows);
    std::vector<Real> pj(A.rows, 0.0), p1(A.rows, 0.0), p2(A.rows, 0.0);
    const SolveReport jac = solve_jacobi_pcg(A, b, pj, 1e-10, 5000);
    const int saved = omp_get_max_threads();
    omp_set_num_threads(1);
    const SolveReport ic = solve_ic_pcg(A, b, p1, 1e-10, 5000);
    omp_set_num_threads(2);
    solve_ppe("ic-pcg", A, b, p2, 1e-10, 5000);
    omp_set_num_threads(saved);
    ASSERT_TRUE(jac.converged);
    ASSERT_TRUE(ic.converged);
    EXPECT_LE(ic.relative_residual, 1e-10);
    EXPECT_LT(3 * ic.iterations, 2 * jac.iterations) << ic.iterations << " vs " << jac.iterations;
    double err = 0, nrm = 0;
    for (Index i = 0; i < A.rows; ++i) {
        err = std::max(err, std::abs(p1[i] - pj[i]));
        nrm = std::max(nrm, std::abs(pj[i]));
    }
    EXPECT_LE(err / nrm, 1e-8);
    EXPECT_EQ(0, std::memcmp(p1.data(), p2.data(), p1.size() * sizeof(Real)));
}

}  // namespace
}  // namespace isph
