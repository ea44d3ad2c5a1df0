// The threaded V-cycle (MultigridCycle) on hypre's hierarchy: a symmetric positive-definite
// preconditioner (what CG needs), the same bits on 1 and 2 threads, a two-grid convergence
// factor near the textbook one, and CG iterations close to hypre's own cycle.
#include "sim/pressure/multigrid_cycle.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

#include "sim/pressure/amg_preconditioner.hpp"
#include "sim/pressure/ppe_solver.hpp"
#include "test_matrices.hpp"

namespace isph::multigrid_cycle_test {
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
        if (i > 0) {
            A.col.push_back(i - 1);
            A.val.push_back(off);
        }
        A.col.push_back(i);
        A.val.push_back(diag);
        if (i < n - 1) {
            A.col.push_back(i + 1);
            A.val.push_back(off);
        }
        A.row_ptr.push_back(static_cast<Index>(A.col.size()));
    }
    return A;
}

// linear interpolation from nc coarse points to the 2 nc + 1 fine ones: fine 2c+1 is coarse c,
// fine 2c sits halfway between coarse c-1 and c
CsrMatrix linear_interpolation(Index nc) {
    const Index n = 2 * nc + 1;
    CsrMatrix P;
    P.rows = n;
    P.row_ptr.push_back(0);
    for (Index i = 0; i < n; ++i) {
        if (i % 2 == 1) {
            P.col.push_back(i / 2);
            P.val.push_back(1.0);
        } else {
            if (i / 2 - 1 >= 0) {
                P.col.push_back(i / 2 - 1);
                P.val.push_back(0.5);
            }
            if (i / 2 < nc) {
                P.col.push_back(i / 2);
                P.val.push_back(0.5);
            }
        }
        P.row_ptr.push_back(static_cast<Index>(P.col.size()));
    }
    return P;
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
    const CsrMatrix P = linear_interpolation(nc);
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
    prm.solver = PpeSolver::AmgPcg;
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

// The textbook V-cycle the class shortcuts, one thread: every sweep over whole rows, the
// pre-smoothing from an explicitly zeroed iterate, the off-block values from a copy taken at each
// sweep's start, the restriction as sums over P's rows in order.
struct ReferenceCycle {
    struct Level {
        CsrMatrix A, P;
        std::vector<Index> block;
        std::vector<Real> inv_l1;
    };
    std::vector<Level> levels;
    Eigen::LDLT<Eigen::MatrixXd> coarse;

    explicit ReferenceCycle(const MultigridHierarchy& h) {
        for (std::size_t l = 0; l < h.A.size(); ++l) {
            Level L;
            L.A = h.A[l];
            if (l + 1 < h.A.size()) L.P = h.P[l];
            const Index n = L.A.rows, nb = std::max<Index>(1, n / MultigridCycle::kBlockRows);
            for (Index b = 0; b <= nb; ++b)
                L.block.push_back(static_cast<Index>(static_cast<long long>(n) * b / nb));
            L.inv_l1.assign(n, 1.0);
            for (Index b = 0; b < nb; ++b)
                for (Index i = L.block[b]; i < L.block[b + 1]; ++i) {
                    Real d = 0, off = 0;
                    for (Index k = L.A.row_ptr[i]; k < L.A.row_ptr[i + 1]; ++k) {
                        const Index j = L.A.col[k];
                        if (j == i)
                            d += L.A.val[k];
                        else if (j < L.block[b] || j >= L.block[b + 1])
                            off += std::abs(L.A.val[k]);
                    }
                    if (d + off > 0) L.inv_l1[i] = 1.0 / (d + off);
                }
            levels.push_back(std::move(L));
        }
        const CsrMatrix& C = levels.back().A;
        Eigen::MatrixXd dense = Eigen::MatrixXd::Zero(C.rows, C.rows);
        for (Index i = 0; i < C.rows; ++i)
            for (Index k = C.row_ptr[i]; k < C.row_ptr[i + 1]; ++k) dense(i, C.col[k]) += C.val[k];
        coarse.compute(dense);
    }
    static void sweep(const Level& L, const std::vector<Real>& b, std::vector<Real>& x,
                      bool forward) {
        const std::vector<Real> x_old = x;
        for (std::size_t blk = 0; blk + 1 < L.block.size(); ++blk) {
            const Index lo = L.block[blk], hi = L.block[blk + 1];
            for (Index q = 0; q < hi - lo; ++q) {
                const Index i = forward ? lo + q : hi - 1 - q;
                Real s = b[i];
                for (Index k = L.A.row_ptr[i]; k < L.A.row_ptr[i + 1]; ++k) {
                    const Index j = L.A.col[k];
                    s -= L.A.val[k] * (j >= lo && j < hi ? x[j] : x_old[j]);
                }
                x[i] += s * L.inv_l1[i];
            }
        }
    }
    std::vector<Real> cycle(std::size_t l, const std::vector<Real>& b) {
        const Level& L = levels[l];
        const Index n = L.A.rows;
        if (l + 1 == levels.size()) {
            Eigen::VectorXd x = coarse.solve(Eigen::Map<const Eigen::VectorXd>(b.data(), n));
            return {x.data(), x.data() + n};
        }
        std::vector<Real> x(n, 0.0), res(n), bc(levels[l + 1].A.rows, 0.0);
        sweep(L, b, x, true);
        for (Index i = 0; i < n; ++i) {
            res[i] = b[i];
            for (Index k = L.A.row_ptr[i]; k < L.A.row_ptr[i + 1]; ++k)
                res[i] -= L.A.val[k] * x[L.A.col[k]];
        }
        for (Index i = 0; i < n; ++i)  // R = P^T: coarse row c sums its fine rows in order
            for (Index k = L.P.row_ptr[i]; k < L.P.row_ptr[i + 1]; ++k)
                bc[L.P.col[k]] += L.P.val[k] * res[i];
        const std::vector<Real> xc = cycle(l + 1, bc);
        for (Index i = 0; i < n; ++i) {
            Real s = 0;
            for (Index k = L.P.row_ptr[i]; k < L.P.row_ptr[i + 1]; ++k)
                s += L.P.val[k] * xc[L.P.col[k]];
            x[i] += s;
        }
        sweep(L, b, x, false);
        return x;
    }
};

// The cycle's shortcuts (the pre-smoothing from zero reading rows only up to the diagonal, the
// finest level in the caller's vectors, the snapshot filled by the interpolation) keep every bit
// of the textbook cycle above, with 1 and 2 threads: on a 1D hierarchy whose finest level has
// 16383 rows (three blocks, run in parallel), halved down to 31 rows
TEST(MultigridCycle, ShortcutsKeepTheBitsOfTheTextbookCycle) {
    MultigridHierarchy h;
    Index n = 16383;
    // the finest level with five entries a row, so that a row's sum has terms to reorder; the
    // coarser ones need not be P^T A P for a comparison of bits
    CsrMatrix A;
    A.rows = n;
    A.row_ptr.push_back(0);
    for (Index i = 0; i < n; ++i) {
        for (Index j = std::max<Index>(0, i - 2); j <= std::min<Index>(n - 1, i + 2); ++j) {
            A.col.push_back(j);
            A.val.push_back(j == i ? 6.1
                                   : (std::abs(j - i) == 1 ? -1.7 - 0.1 * std::sin(i + j) : -0.9));
        }
        A.row_ptr.push_back(static_cast<Index>(A.col.size()));
    }
    h.A.push_back(A);
    Real scale = 1.0;
    while (n > 31) {
        const Index nc = (n - 1) / 2;
        h.P.push_back(linear_interpolation(nc));
        scale *= 0.5;
        h.A.push_back(tridiagonal(nc, -scale, 2.0 * scale));
        n = nc;
    }
    ASSERT_GE(h.A.front().rows, 2 * MultigridCycle::kBlockRows);
    ReferenceCycle ref(h);
    MultigridCycle mg;
    mg.setup(h);
    // a wave, and a right-hand side of -0 (the PPE's b = -(...) is -0 where its terms vanish),
    // whose result's zeros must have the textbook cycle's signs too
    const std::vector<Real> r0 = wave(h.A.front().rows, 0.37);
    const std::vector<Real> r1(r0.size(), -0.0);
    const int saved = omp_get_max_threads();
    for (const std::vector<Real>* rp : {&r0, &r1}) {
        const std::vector<Real>& r = *rp;
        const std::vector<Real> expected = ref.cycle(0, r);
        Real moved = 0;
        for (Real v : expected) moved = std::max(moved, std::abs(v));
        if (rp == &r0) {
            ASSERT_GT(moved, 1.0);  // the comparison below compares something
        }
        for (int threads : {1, 2}) {
            omp_set_num_threads(threads);
            int team = 0;  // the blocks must really have been shared out
#pragma omp parallel
            {
#pragma omp single
                team = omp_get_num_threads();
            }
            std::vector<Real> z(r.size(), -7.0);  // whatever the caller's z holds
            mg.apply(r, z);
            omp_set_num_threads(saved);
            ASSERT_EQ(team, threads);
            EXPECT_EQ(0, std::memcmp(z.data(), expected.data(), z.size() * sizeof(Real)))
                << threads << " threads, " << (rp == &r0 ? "the wave" : "-0");
        }
    }
    std::vector<Real> short_z(r0.size() - 1);
    EXPECT_THROW(mg.apply(r0, short_z), std::invalid_argument);
    std::vector<Real> both = r0;  // r and z in one array: the cycle would read what it wrote
    EXPECT_THROW(mg.apply(both, both), std::invalid_argument);
    MultigridCycle unset;
    std::vector<Real> none;
    EXPECT_THROW(unset.apply(none, none), std::logic_error);
}

}  // namespace
}  // namespace isph::multigrid_cycle_test
