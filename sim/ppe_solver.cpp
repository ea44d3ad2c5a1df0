#include "ppe_solver.hpp"

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCore>
#include <cmath>
#include <vector>

namespace isph {

namespace {
Real dot(std::span<const Real> a, std::span<const Real> b) {
    return fixed_order_sum(static_cast<Index>(a.size()), [&](Index i) { return a[i] * b[i]; });
}
}  // namespace

SolveReport solve_jacobi_pcg(const CsrMatrix& A, std::span<const Real> b, std::span<Real> p,
                             Real tolerance, int max_iterations) {
    const Index n = A.rows;
    SolveReport rep;
    if (n == 0) { rep.converged = true; return rep; }
    const Real bnorm = std::sqrt(dot(b, b));
    if (bnorm == 0) {
        for (Index i = 0; i < n; ++i) p[i] = 0;
        rep.converged = true;
        return rep;
    }
    std::vector<Real> inv_diag(n), r(n), z(n), d(n), q(n);
    for_each_index(n, [&](Index i) {
        Real diag = 0;
        for (Index k = A.row_ptr[i]; k < A.row_ptr[i + 1]; ++k)
            if (A.col[k] == i) diag = A.val[k];
        inv_diag[i] = diag > 0 ? 1.0 / diag : 1.0;
    });
    const Real target = tolerance * bnorm;
    int it = 0;
    Real true_r = 0;  // |b - A p|
    // the recursive residual drifts from the true one: when it reaches the target, the true
    // residual is recomputed and CG restarted from the current iterate if that is still too big
    for (int restart = 0; restart < 4; ++restart) {
        A.multiply(p, q);
        for_each_index(n, [&](Index i) {
            r[i] = b[i] - q[i];
            z[i] = inv_diag[i] * r[i];
            d[i] = z[i];
        });
        Real rnorm = std::sqrt(dot(r, r));
        true_r = rnorm;
        if (rnorm <= target || it >= max_iterations) break;
        Real rz = dot(r, z);
        bool breakdown = false;
        while (rnorm > target && it < max_iterations) {
            A.multiply(d, q);
            const Real dq = dot(d, q);
            if (!(dq > 0)) { breakdown = true; break; }  // not positive definite
            const Real a = rz / dq;
            for_each_index(n, [&](Index i) {
                p[i] += a * d[i];
                r[i] -= a * q[i];
                z[i] = inv_diag[i] * r[i];
            });
            const Real rz_new = dot(r, z);
            const Real beta = rz_new / rz;
            rz = rz_new;
            for_each_index(n, [&](Index i) { d[i] = z[i] + beta * d[i]; });
            rnorm = std::sqrt(dot(r, r));
            ++it;
        }
        if (breakdown) break;
    }
    A.multiply(p, q);
    true_r = std::sqrt(fixed_order_sum(n, [&](Index i) { return (b[i] - q[i]) * (b[i] - q[i]); }));
    rep.iterations = it;
    rep.relative_residual = true_r / bnorm;
    rep.converged = rep.relative_residual <= tolerance;
    return rep;
}

SolveReport solve_ic_pcg(const CsrMatrix& A, std::span<const Real> b, std::span<Real> p,
                         Real tolerance, int max_iterations) {
    const Index n = A.rows;
    SolveReport rep;
    if (n == 0) { rep.converged = true; return rep; }
    const Real bnorm = std::sqrt(dot(b, b));
    if (bnorm == 0) {
        for (Index i = 0; i < n; ++i) p[i] = 0;
        rep.converged = true;
        return rep;
    }
    // the lower triangle, for Eigen's incomplete Cholesky (with its AMD ordering and diagonal
    // scaling; sequential, so deterministic)
    using SpMat = Eigen::SparseMatrix<Real, Eigen::ColMajor, int>;
    std::vector<Eigen::Triplet<Real, int>> t;
    t.reserve(static_cast<std::size_t>(A.nnz()) / 2 + static_cast<std::size_t>(n));
    for (Index i = 0; i < n; ++i)
        for (Index k = A.row_ptr[i]; k < A.row_ptr[i + 1]; ++k)
            if (A.col[k] <= i) t.emplace_back(static_cast<int>(i), static_cast<int>(A.col[k]), A.val[k]);
    SpMat L(static_cast<int>(n), static_cast<int>(n));
    L.setFromTriplets(t.begin(), t.end());
    Eigen::IncompleteCholesky<Real, Eigen::Lower, Eigen::AMDOrdering<int>> ic;
    ic.compute(L);
    if (ic.info() != Eigen::Success) {  // not positive definite enough to factor
        return solve_jacobi_pcg(A, b, p, tolerance, max_iterations);
    }
    std::vector<Real> r(n), z(n), d(n), q(n);
    Eigen::Map<Eigen::VectorXd> r_map(r.data(), static_cast<Eigen::Index>(n));
    Eigen::Map<Eigen::VectorXd> z_map(z.data(), static_cast<Eigen::Index>(n));
    const Real target = tolerance * bnorm;
    int it = 0;
    for (int restart = 0; restart < 4; ++restart) {
        A.multiply(p, q);
        for_each_index(n, [&](Index i) { r[i] = b[i] - q[i]; });
        z_map = ic.solve(r_map);
        for_each_index(n, [&](Index i) { d[i] = z[i]; });
        Real rnorm = std::sqrt(dot(r, r));
        if (rnorm <= target || it >= max_iterations) break;
        Real rz = dot(r, z);
        bool breakdown = false;
        while (rnorm > target && it < max_iterations) {
            A.multiply(d, q);
            const Real dq = dot(d, q);
            if (!(dq > 0)) { breakdown = true; break; }
            const Real a = rz / dq;
            for_each_index(n, [&](Index i) {
                p[i] += a * d[i];
                r[i] -= a * q[i];
            });
            z_map = ic.solve(r_map);
            const Real rz_new = dot(r, z);
            const Real beta = rz_new / rz;
            rz = rz_new;
            for_each_index(n, [&](Index i) { d[i] = z[i] + beta * d[i]; });
            rnorm = std::sqrt(dot(r, r));
            ++it;
        }
        if (breakdown) break;
    }
    A.multiply(p, q);
    const Real true_r =
        std::sqrt(fixed_order_sum(n, [&](Index i) { return (b[i] - q[i]) * (b[i] - q[i]); }));
    rep.iterations = it;
    rep.relative_residual = true_r / bnorm;
    rep.converged = rep.relative_residual <= tolerance;
    return rep;
}

SolveReport solve_ppe(const std::string& solver, const CsrMatrix& A, std::span<const Real> b,
                      std::span<Real> p, Real tolerance, int max_iterations) {
    if (solver == "ic-pcg") return solve_ic_pcg(A, b, p, tolerance, max_iterations);
    return solve_jacobi_pcg(A, b, p, tolerance, max_iterations);
}

}  // namespace isph
