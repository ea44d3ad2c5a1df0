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

}  // namespace isph
