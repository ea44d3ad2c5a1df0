#pragma once
// Solvers of the pressure Poisson equation A p = b (A symmetric positive definite).
// "tolerance" is the relative residual |b - A p| / |b| (Eigen's convention), checked on the true
// recomputed residual at the end. The reference is the paper's diagonal-scaling (Jacobi) PCG.
#include <span>
#include <string>

#include "sparse_matrix.hpp"

namespace isph {

struct SolveReport {
    int iterations = 0;
    Real relative_residual = 0;  // |b - A p| / |b|, recomputed at the end
    bool converged = false;
};

/// Jacobi-preconditioned conjugate gradient, warm-started from `p` (in: guess, out: solution).
/// Dot products use fixed-order block sums, so the result is bit-identical for any thread count.
SolveReport solve_jacobi_pcg(const CsrMatrix& A, std::span<const Real> b, std::span<Real> p,
                             Real tolerance, int max_iterations);

/// The same CG with an incomplete Cholesky preconditioner (Eigen's IncompleteCholesky: AMD
/// ordering, diagonal scaling, set up on every call). Sequential factor and triangular solves,
/// fixed-order dots: bit-identical for any thread count. Falls back to Jacobi-PCG if the
/// factorisation fails.
SolveReport solve_ic_pcg(const CsrMatrix& A, std::span<const Real> b, std::span<Real> p,
                         Real tolerance, int max_iterations);

/// The solver named by solver.type: "jacobi-pcg" (the paper's, the reference) or "ic-pcg".
SolveReport solve_ppe(const std::string& solver, const CsrMatrix& A, std::span<const Real> b,
                      std::span<Real> p, Real tolerance, int max_iterations);

}  // namespace isph
