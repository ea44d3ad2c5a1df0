#pragma once
// Algebraic multigrid V-cycle as a CG preconditioner: hypre's BoomerAMG on one MPI rank
// (MPI_COMM_SELF). The hierarchy is set up from one matrix and can be kept for later matrices of
// the same size (the PPE of the next steps changes little); applying it is a fixed SPD operator,
// so CG stays valid either way. Debian's hypre has no OpenMP: its setup and its own V-cycle are
// sequential. By default the hierarchy is copied out and the cycle run on our threads
// (MultigridCycle, fixed blocks); either way the bits do not depend on the thread count.
#include <memory>
#include <span>

#include "sparse_matrix.hpp"

namespace isph {

/// BoomerAMG's settings (hypre's names and codes).
struct AmgOptions {
    double strong_threshold = 0.25;  // strength of connection (hypre: 0.25 in 2D, 0.5 in 3D)
    int coarsen_type = 10;           // 10 HMIS, 8 PMIS, 6 Falgout
    int interp_type = 6;             // 6 extended+i
    int p_max_elements = 4;          // interpolation truncation (0: none)
    int agg_num_levels = 1;          // levels of aggressive coarsening (cheap setup, see below)
    int relax_type = 6;              // 6 symmetric hybrid Gauss-Seidel (keeps M^-1 symmetric)
    // > 0: the hierarchy is built on a sparser copy of A that drops off-diagonals with
    // |a_ij| < drop sqrt(max_k |a_ik| max_k |a_jk|) and adds them to the diagonal (row sums kept,
    // so an M-matrix stays one); CG still runs on A itself
    // Defaults measured on a 12.5k-unknown dam-break PPE (bench/ppe_bench): no drop, no aggressive
    // level: 7 CG iterations, 0.050 s setup + 0.035 s; drop 0.3 with one aggressive level:
    // 18 iterations, 0.013 + 0.027 s (cold start, 2 threads)
    double drop = 0.3;
    // true: the V-cycle runs on our threads (MultigridCycle: l1 hybrid Gauss-Seidel in fixed
    // blocks) on hypre's hierarchy, which is then freed; false: hypre's own one-core cycle
    bool threaded_cycle = true;
};

/// The sparser SPD copy of A described at AmgOptions::drop.
CsrMatrix sparsify_lumped(const CsrMatrix& A, double drop);

class AmgPreconditioner {
public:
    explicit AmgPreconditioner(const AmgOptions& options);
    ~AmgPreconditioner();
    AmgPreconditioner(const AmgPreconditioner&) = delete;
    AmgPreconditioner& operator=(const AmgPreconditioner&) = delete;

    /// Builds the hierarchy of A (replacing any earlier one).
    void setup(const CsrMatrix& A);
    /// z = M^-1 r: one V-cycle from a zero guess on the hierarchy of the last setup().
    void apply(std::span<const Real> r, std::span<Real> z);

    Index rows() const;    // rows of the matrix of the last setup (0: none)

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace isph
