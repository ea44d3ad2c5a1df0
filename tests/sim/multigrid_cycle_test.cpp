// The threaded V-cycle (MultigridCycle) on hypre's hierarchy: a symmetric positive-definite
// preconditioner (what CG needs), the same bits on 1 and 2 threads, a two-grid convergence
// factor near the textbook one, and CG iterations close to hypre's own cycle.
#include "multigrid_cycle.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "amg_preconditioner.hpp"
#include "ppe_solver.hpp"
#include "test_matrices.hpp"

namespace isph {
namespace {

using test::nine_point;

std::vector<Real> wave(Index m, double k) {
    std::vector<Real> v(static_cast<std::size_t>(m));
    for (Index i = 0; i < m; ++i) v[i] = std::sin(k * i) + 0.3 * std::cos(0.011 * i * i);
    return v;
}

double dot(const std::vector<Real>& a, const std::vector<Real>& b) {
    double s = 0;
    for (std::size_t i = 0; i < a.size(); ++i) s += a[i] * b[i];
    return s;
}

// 130^2 = 16900 rows: four Gauss-Seidel blocks on the finest level, run on two threads.
// z = M^-1 r must be symmetric, (M^-1 r1, r2) = (r1, M^-1 r2), and positive, (M^-1 r, r) > 0, or
// CG's convergence is lost; and it must not depend on the thread count (the image hashes do)
TEST(MultigridCycle, SymmetricPositiveAndTheSameOnOneAndTwoThreads) {
    const CsrMatrix A = nine_point(130);
    ASSERT_GT(A.rows, 2 * MultigridCycle::kBlockRows);
    AmgOptions opt;
    opt.drop = 0;
    opt.agg_num_levels = 0;
    ASSERT_TRUE(opt.threaded_cycle);
    AmgPreconditioner M(opt);
    M.setup(A);
    const std::vector<Real> r1 = wave(A.rows, 0.37), r2 = wave(A.rows, 1.91);
    std::vector<Real> z1(A.rows), z2(A.rows), z1_one(A.rows);
    const int saved = omp_get_max_threads();
    omp_set_num_threads(2);
    M.apply(r1, z1);
    M.apply(r2, z2);
    omp_set_num_threads(1);
    M.apply(r1, z1_one);
    omp_set_num_threads(saved);
    const double a = dot(z1, r2), b = dot(r1, z2);
    EXPECT_LE(std::abs(a - b), 1e-12 * std::sqrt(dot(z1, z1) * dot(r2, r2))) << a << " vs " << b;
    EXPECT_GT(dot(z1, r1), 0.0);
    EXPECT_GT(dot(z2, r2), 0.0);
    EXPECT_EQ(0, std::memcmp(z1.data(), z1_one.data(), z1.size() * sizeof(Real)));
}

// tridiag(off, diag, off) of n rows
CsrMatrix tridiagonal(Index n, double off, double diag) {
    CsrMatrix A;
    A.rows = n;
    A.row_ptr.push_back(0);
    for (Index i = 0; i < n; ++i) {
        if (i > 0) { A.col.push_back(i - 1); A.val.push_back(off); }
        A.col.push_back(i); A.val.push_back(diag);
        if (i < n - 1) { A.col.push_back(i + 1); A.val.push_back(off); }
        A.row_ptr.push_back(static_cast<Index>(A.col.size()));
    }
    return A;
}

// A two-grid cycle on the 1D Poisson matrix tridiag(-1, 2, -1) with linear interpolation
// (Galerkin coarse matrix, solved exactly), one Gauss-Seidel sweep before and one after: as a
// stationary iteration x <- x + M^-1 (b - A x) it reduces the error by the smoothing factor of
// Gauss-Seidel on this matrix, 1/sqrt(5) = 0.447 a sweep, to the power of the sweeps: 0.2 a
// cycle (measured: 0.18). Bound 0.22. A wrong restriction or interpolation leaves at best the
// smoother's 0.447.
TEST(MultigridCycle, TwoGridConvergenceFactorOfOneDimensionalPoisson) {
    const Index nc = 255, n = 2 * nc + 1;
    MultigridHierarchy h;
    const CsrMatrix A = tridiagonal(n, -1.0, 2.0);
    CsrMatrix P;  // fine 2c+1 is coarse c; fine 2c sits halfway between coarse c-1 and c
    P.rows = n;
    P.row_ptr.push_back(0);
    for (Index i = 0; i < n; ++i) {
        if (i % 2 == 1) { P.col.push_back(i / 2); P.val.push_back(1.0); }
        else {
            if (i / 2 - 1 >= 0) { P.col.push_back(i / 2 - 1); P.val.push_back(0.5); }
            if (i / 2 < nc) { P.col.push_back(i / 2); P.val.push_back(0.5); }
        }
        P.row_ptr.push_back(static_cast<Index>(P.col.size()));
    }
    h.A = {A, tridiagonal(nc, -0.5, 1.0)};  // P^T A P
    h.P = {P};
    MultigridCycle mg;
    mg.setup(h);
    ASSERT_EQ(mg.levels(), 2);
    // error iteration e <- (I - M^-1 A) e from a rough and smooth mix
    std::vector<Real> e = wave(n, 2.3), Ae(n), z(n);
    for (Index i = 0; i < n; ++i) e[i] += std::sin(M_PI * (i + 1) / (n + 1));
    double prev = std::sqrt(dot(e, e)), factor = 0;
    for (int cycle = 0; cycle < 8; ++cycle) {
        A.multiply(e, Ae);
        mg.apply(Ae, z);
        for (Index i = 0; i < n; ++i) e[i] -= z[i];
        const double now = std::sqrt(dot(e, e));
        factor = now / prev;
        prev = now;
    }
    EXPECT_LT(factor, 0.22) << "asymptotic error reduction a cycle";
    EXPECT_GT(factor, 0.0);
}

// On a PPE-like matrix, CG with the threaded cycle reaches the tolerance in at most 1.5x the
// iterations of hypre's own cycle (its smoother is Gauss-Seidel across blocks too, but
// symmetric: two sweeps where ours makes one; measured 16 against 13), with the same solution
TEST(MultigridCycle, CgIterationsCloseToHypresCycle) {
    const CsrMatrix A = nine_point(140);
    std::vector<Real> b = wave(A.rows, 0.53);
    PpeParams prm;
    prm.solver = "amg-pcg";
    prm.tolerance = 1e-9;
    std::vector<Real> p_ours(A.rows, 0.0), p_hypre(A.rows, 0.0);
    PpeSolverCache ours, theirs;
    const SolveReport ro = solve_ppe(prm, A, b, p_ours, ours);
    prm.amg.threaded_cycle = false;
    const SolveReport rh = solve_ppe(prm, A, b, p_hypre, theirs);
    ASSERT_TRUE(ro.converged);
    ASSERT_TRUE(rh.converged);
    EXPECT_LE(ro.iterations, 1.5 * rh.iterations) << ro.iterations << " vs " << rh.iterations;
    double err = 0, nrm = 0;
    for (Index i = 0; i < A.rows; ++i) {
        err = std::max(err, std::abs(p_ours[i] - p_hypre[i]));
        nrm = std::max(nrm, std::abs(p_hypre[i]));
    }
    EXPECT_LE(err / nrm, 1e-7);
}

}  // namespace
}  // namespace isph
