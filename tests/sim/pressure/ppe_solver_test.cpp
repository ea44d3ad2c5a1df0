// Jacobi-PCG against Eigen's ConjugateGradient on an SPD Poisson matrix; residual reached;
// warm start; bit-identical for any thread count.
#include "sim/pressure/ppe_solver.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCore>
#include <cstring>
#include <string>
#include <vector>

#include "test_matrices.hpp"

namespace isph::ppe_solver_test {
namespace {

// 5-point Laplacian with Dirichlet boundary, n x n unknowns, as CSR (ascending columns)
CsrMatrix poisson(int n) {
    CsrMatrix A;
    A.rows = n * n;
    A.row_ptr.push_back(0);
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            const int r = i * n + j;
            auto add = [&](int c, double v) {
                A.col.push_back(c);
                A.val.push_back(v);
            };
            if (i > 0) add(r - n, -1);
            if (j > 0) add(r - 1, -1);
            add(r, 4.0 + 0.01 * ((i * 7 + j * 3) % 5));  // uneven diagonal: Jacobi matters
            if (j < n - 1) add(r + 1, -1);
            if (i < n - 1) add(r + n, -1);
            A.row_ptr.push_back(static_cast<Index>(A.col.size()));
        }
    return A;
}

// solution of the solver named `solver` from p = 0 on `threads` OpenMP threads
std::vector<Real> solve_on_threads(const std::string& solver, const CsrMatrix& A,
                                   const std::vector<Real>& b, Real tol, int threads,
                                   SolveReport* report = nullptr) {
    std::vector<Real> p(A.rows, 0.0);
    const int saved = omp_get_max_threads();
    omp_set_num_threads(threads);
    const SolveReport rep = solve_ppe(*parse_solver(solver), A, b, p, tol, 20000);
    omp_set_num_threads(saved);
    if (report) *report = rep;
    return p;
}

std::vector<Real> rhs(int m) {
    std::vector<Real> b(m);
    for (int i = 0; i < m; ++i) b[i] = std::sin(0.37 * i) + 0.1 * (i % 11);
    return b;
}

// on the n x n 5-point matrix, `solver` reaches 1e-10 with Jacobi-PCG's solution (to 1e-8) in
// at most max_fraction of its iterations, with the same bits on 1 and 2 threads
void expect_same_solution_in_fewer_iterations(const std::string& solver, int n,
                                              double max_fraction) {
    const CsrMatrix A = poisson(n);
    const std::vector<Real> b = rhs(A.rows);
    std::vector<Real> pj(A.rows, 0.0);
    const SolveReport jac = solve_jacobi_pcg(A, b, pj, 1e-10, 10000);
    SolveReport rep;
    const std::vector<Real> p1 = solve_on_threads(solver, A, b, 1e-10, 1, &rep);
    const std::vector<Real> p2 = solve_on_threads(solver, A, b, 1e-10, 2);
    ASSERT_TRUE(jac.converged);
    ASSERT_TRUE(rep.converged) << solver;
    EXPECT_LE(rep.relative_residual, 1e-10) << solver;
    EXPECT_LT(rep.iterations, max_fraction * jac.iterations)
        << solver << ": " << rep.iterations << " vs " << jac.iterations;
    double err = 0, nrm = 0;
    for (Index i = 0; i < A.rows; ++i) {
        err = std::max(err, std::abs(p1[i] - pj[i]));
        nrm = std::max(nrm, std::abs(pj[i]));
    }
    EXPECT_LE(err / nrm, 1e-8) << solver;
    EXPECT_EQ(0, std::memcmp(p1.data(), p2.data(), p1.size() * sizeof(Real))) << solver;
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
        for (Index k = A.row_ptr[r]; k < A.row_ptr[r + 1]; ++k)
            t.emplace_back(r, A.col[k], A.val[k]);
    E.setFromTriplets(t.begin(), t.end());
    Eigen::ConjugateGradient<Eigen::SparseMatrix<double>, Eigen::Lower | Eigen::Upper> cg;
    cg.setTolerance(1e-12);
    cg.compute(E);
    const Eigen::VectorXd ref = cg.solve(Eigen::Map<const Eigen::VectorXd>(b.data(), A.rows));
    double err = 0, nrm = 0;
    for (Index i = 0; i < A.rows; ++i) {
        err = std::max(err, std::abs(p[i] - ref[i]));
        nrm = std::max(nrm, std::abs(ref[i]));
    }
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

// An indefinite A breaks CG down after one iteration (d.Ad = -300 < 0, worked by hand for
// diag(1, 2, -1), b = 1, p = 0): the report gives the residual of the iterate it returns,
// |(-4, -4, 6)| / |b| = sqrt(68 / 3), not the warm start's 1
TEST(PpeSolver, BreakdownReportsTheResidualOfTheIterateItReturns) {
    CsrMatrix A;
    A.rows = 3;
    A.row_ptr = {0, 1, 2, 3};
    A.col = {0, 1, 2};
    A.val = {1.0, 2.0, -1.0};
    const std::vector<Real> b(3, 1.0);
    std::vector<Real> p(3, 0.0);
    const SolveReport rep = solve_jacobi_pcg(A, b, p, 1e-9, 100);
    EXPECT_EQ(rep.iterations, 1);
    EXPECT_FALSE(rep.converged);
    EXPECT_NEAR(p[0], 5.0, 1e-14);
    EXPECT_NEAR(p[1], 2.5, 1e-14);
    EXPECT_NEAR(p[2], 5.0, 1e-14);
    EXPECT_NEAR(rep.relative_residual, std::sqrt(68.0 / 3.0), 1e-13);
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
}  // namespace isph::ppe_solver_test

namespace isph::ppe_solver_test {
namespace {

// IC-PCG: the same solution as Jacobi-PCG to the tolerance, in fewer iterations (measured: 88
// against 161 on this 5-point matrix, where AMD ordering weakens IC(0); 29 against 145 on the
// dam break's SPH matrices), bit-identical for 1 and 2 threads, and chosen by name
TEST(PpeSolverIc, SameSolutionInFewerIterationsAndBitIdentical) {
    expect_same_solution_in_fewer_iterations("ic-pcg", 90, 2.0 / 3.0);
}

}  // namespace
}  // namespace isph::ppe_solver_test

namespace isph::ppe_solver_test {
namespace {

double max_rel_diff(const std::vector<Real>& a, const std::vector<Real>& b) {
    double err = 0, nrm = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        err = std::max(err, std::abs(a[i] - b[i]));
        nrm = std::max(nrm, std::abs(b[i]));
    }
    return err / nrm;
}

// AMG-PCG: the same solution as Jacobi-PCG to the tolerance in far fewer iterations (the
// iteration count of multigrid does not grow with the grid; Jacobi's grows like n), and
// bit-identical for 1 and 2 threads
TEST(PpeSolverAmg, SameSolutionInFewIterationsAndBitIdentical) {
    expect_same_solution_in_fewer_iterations("amg-pcg", 150, 1.0 / 8.0);
}

// a hierarchy kept from an earlier system serves the next one, whose unknowns differ: the
// correctness part with a large change (a layer of rows gained, a block lost, values changed):
// the tolerance is met with the same solution as Jacobi-PCG, without a new setup; the cost part
// with a change like that of ten time steps (a layer of unknowns gained under the surface, a few
// scattered rows lost to it, entries shifted by 0.2%): at most twice a fresh hierarchy's
// iterations
TEST(PpeSolverAmg, KeptHierarchyServesChangedUnknowns) {
    const int n = 120;
    std::vector<Index> rows1, rows2;
    const CsrMatrix A1 = test::poisson_on(
        n, [&](int i, int) { return i < n - 10; }, rows1, 0.0);
    const CsrMatrix A2 = test::poisson_on(
        n, [&](int i, int j) { return i < n - 5 && !(i > 100 && j < 20); }, rows2, 0.02);
    std::vector<Index> rows3;
    const CsrMatrix A3 = test::poisson_on(
        n, [&](int i, int j) { return i < n - 9 && !(i > n - 14 && (i * 7 + j * 13) % 23 == 0); },
        rows3, 0.005);
    ASSERT_NE(A1.rows, A2.rows);
    PpeParams prm;
    prm.solver = PpeSolver::AmgPcg;
    prm.tolerance = 1e-9;
    prm.amg_reuse = 10;
    PpeSolverCache cache;
    const Index particles = n * n;
    std::vector<Real> b1 = rhs(A1.rows), p1(A1.rows, 0.0);
    const SolveReport first = solve_ppe(prm, A1, b1, p1, cache, RowIdentity{rows1, particles});
    ASSERT_TRUE(first.converged);
    EXPECT_TRUE(first.preconditioner_setup);

    const std::vector<Real> b2 = rhs(A2.rows);
    std::vector<Real> kept(A2.rows, 0.0), ref(A2.rows, 0.0);
    const SolveReport rk = solve_ppe(prm, A2, b2, kept, cache, RowIdentity{rows2, particles});
    solve_jacobi_pcg(A2, b2, ref, 1e-11, 20000);
    ASSERT_TRUE(rk.converged);
    EXPECT_FALSE(rk.preconditioner_setup);
    EXPECT_EQ(1, cache.memory.setups);
    EXPECT_LE(rk.relative_residual, 1e-9);
    EXPECT_LE(max_rel_diff(kept, ref), 1e-7);

    const std::vector<Real> b3 = rhs(A3.rows);
    std::vector<Real> kept3(A3.rows, 0.0), fresh3(A3.rows, 0.0);
    PpeSolverCache cache3, new_cache3;
    std::vector<Real> p1_again(A1.rows, 0.0);
    solve_ppe(prm, A1, b1, p1_again, cache3, RowIdentity{rows1, particles});
    const SolveReport rk3 = solve_ppe(prm, A3, b3, kept3, cache3, RowIdentity{rows3, particles});
    const SolveReport rf3 =
        solve_ppe(prm, A3, b3, fresh3, new_cache3, RowIdentity{rows3, particles});
    ASSERT_TRUE(rk3.converged);
    EXPECT_FALSE(rk3.preconditioner_setup);
    EXPECT_LE(rk3.iterations, 2 * rf3.iterations)
        << rk3.iterations << " vs fresh " << rf3.iterations;
}

// amg-pcg looks at its hierarchy only when CG first preconditions: a warm start that already
// meets the tolerance (still water) builds none and does not age a kept one; the report's
// residual is the true one, whether recomputed at the end or kept from the last restart
TEST(PpeSolverAmg, WarmStartThatMeetsTheToleranceBuildsNoHierarchy) {
    const CsrMatrix A = poisson(30);
    const std::vector<Real> b = rhs(A.rows);
    const auto true_residual = [&](const std::vector<Real>& p) {
        std::vector<Real> q(A.rows);
        A.multiply(p, q);
        Real s = 0, bb = 0;
        for (Index i = 0; i < A.rows; ++i) {
            s += (b[i] - q[i]) * (b[i] - q[i]);
            bb += b[i] * b[i];
        }
        return std::sqrt(s / bb);
    };
    PpeParams prm;
    prm.solver = PpeSolver::AmgPcg;
    prm.tolerance = 1e-9;
    std::vector<Real> p(A.rows, 0.0);
    solve_jacobi_pcg(A, b, p, 1e-11, 5000);
    PpeSolverCache cache;
    const SolveReport still = solve_ppe(prm, A, b, p, cache);
    EXPECT_TRUE(still.converged);
    EXPECT_EQ(still.iterations, 0);
    EXPECT_FALSE(still.preconditioner_setup);
    EXPECT_EQ(cache.memory.setups, 0);
    EXPECT_EQ(cache.memory.amg_age, 0);
    EXPECT_NEAR(still.relative_residual, true_residual(p), 1e-6 * true_residual(p));

    std::vector<Real> cold(A.rows, 0.0);
    const SolveReport first = solve_ppe(prm, A, b, cold, cache);
    EXPECT_TRUE(first.converged);
    EXPECT_GT(first.iterations, 0);
    EXPECT_TRUE(first.preconditioner_setup);
    EXPECT_EQ(cache.memory.setups, 1);
    EXPECT_EQ(cache.memory.amg_age, 1);
    EXPECT_NEAR(first.relative_residual, true_residual(cold), 1e-6 * true_residual(cold));
    // solved again from its own answer: no iteration, and the kept hierarchy does not age
    const SolveReport again = solve_ppe(prm, A, b, cold, cache);
    EXPECT_EQ(again.iterations, 0);
    EXPECT_EQ(cache.memory.amg_age, 1);
}

// CHOLMOD: the direct solve gives Jacobi-PCG's solution with a residual at round-off, and the
// same bits for 1 and 2 threads
TEST(PpeSolverCholmod, DirectSolveMatchesIterativeAndIsBitIdentical) {
    const CsrMatrix A = poisson(80);
    const std::vector<Real> b = rhs(A.rows);
    std::vector<Real> pj(A.rows, 0.0);
    solve_jacobi_pcg(A, b, pj, 1e-12, 10000);
    SolveReport rep;
    const std::vector<Real> p1 = solve_on_threads("cholmod", A, b, 1e-9, 1, &rep);
    const std::vector<Real> p2 = solve_on_threads("cholmod", A, b, 1e-9, 2);
    ASSERT_TRUE(rep.converged);
    EXPECT_EQ(rep.iterations, 0);
    EXPECT_LE(rep.relative_residual, 1e-13);
    EXPECT_LE(max_rel_diff(p1, pj), 1e-10);
    EXPECT_EQ(0, std::memcmp(p1.data(), p2.data(), p1.size() * sizeof(Real)));
}

// the sparser copy AMG is built on: symmetric, row sums kept, strong entries kept, weak dropped
TEST(PpeSolverAmg, SparsifiedCopyKeepsRowSumsAndSymmetry) {
    CsrMatrix A;  // 3 unknowns: a strong pair (0,1) and weak links to 2
    A.rows = 3;
    A.row_ptr = {0, 3, 6, 9};
    A.col = {0, 1, 2, 0, 1, 2, 0, 1, 2};
    A.val = {3.0, -2.0, -0.1, -2.0, 2.5, -0.05, -0.1, -0.05, 1.0};
    const CsrMatrix S = sparsify_lumped(A, 0.3);
    // |a_02| = 0.1 < 0.3 sqrt(2 * 0.1) = 0.134: dropped; |a_12| = 0.05 < 0.3 sqrt(2 * 0.05):
    // dropped
    ASSERT_EQ(S.rows, 3);
    EXPECT_EQ(S.nnz(), 5);
    for (Index i = 0; i < 3; ++i) {
        double sa = 0, ss = 0;
        for (Index k = A.row_ptr[i]; k < A.row_ptr[i + 1]; ++k) sa += A.val[k];
        for (Index k = S.row_ptr[i]; k < S.row_ptr[i + 1]; ++k) ss += S.val[k];
        EXPECT_NEAR(sa, ss, 1e-15) << "row " << i;
    }
    EXPECT_EQ(S.col[1], 1);
    EXPECT_DOUBLE_EQ(S.val[1], -2.0);  // the strong pair stays, both ways
    EXPECT_EQ(S.col[2], 0);
    EXPECT_DOUBLE_EQ(S.val[2], -2.0);
}

}  // namespace
}  // namespace isph::ppe_solver_test
