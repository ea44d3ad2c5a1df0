#pragma once
// Cell-linked-list neighbour search (cells of the kernel support), rebuilt every step.
// The result is a CSR list with each row's j sorted ascending, so every SPH sum has a fixed
// order; the kernel of each pair (W, dW/dr / r) is evaluated where a loop reads it.
#include <cstdint>
#include <span>
#include <vector>

#include "sim/core/array_growth.hpp"
#include "sim/core/kernel_quintic.hpp"
#include "sim/core/types.hpp"

namespace isph {

// The pair geometry, as the SPH loops see it: r_ij = x_i - x_j, W(r) and dW/dr / r.
template <int D>
struct Pair {
    Vec<D> r_ij;  // x_i - x_j [m]
    Real W;       // W(r) [1/m^D]
    Real dW_r;    // dW/dr / r [1/m^(D+2)], <= 0; 0 for coincident particles (r = 0), never NaN
    /// grad_i W_ij = dW/dr r_ij / r
    Vec<D> grad_W() const { return r_ij * dW_r; }
};

/// The kernel of a pair, W(r) and dW/dr / r, as the SPH loops read it.
struct PairWeight {
    Real W;     // W(r) [1/m^D]
    Real dW_r;  // dW/dr / r [1/m^(D+2)]
};

/// One thread's kernel values of the row it works on (NeighbourList::row_kernel). Plain data,
/// so that the per-pair lookup is a thread-local load with no initialisation guard; its arrays
/// grow to the longest row and stay for the thread's life.
struct RowKernelCache {
    std::uint64_t build = 0;  // NeighbourList::build of the row held, 0: none
    Index row = -1;
    Index room = 0;
    PairWeight* w = nullptr;  // (room)
    Real* r = nullptr;        // |r_ij| (room)
};
inline thread_local RowKernelCache row_kernel_cache;

template <int D>
struct NeighbourList;
/// Fills the cache with row i of nb (the search's own kernel evaluation, the same bits).
template <int D>
void fill_row_kernel(const NeighbourList<D>& nb, Index i, RowKernelCache& c);

/// One row of the list as the SPH loops read it: its kernel found once (NeighbourList::row), so
/// that the loop over the row's pairs has no call and no test in it.
template <int D>
struct PairRow {
    const NeighbourList<D>& nb;
    Index i, first;       // the row and its first pair
    const PairWeight* w;  // the kernel of pairs first, first + 1, ...
    /// the geometry of pair k of the row
    Pair<D> pair(Index k) const {
        const PairWeight& q = w[k - first];
        return Pair<D>{nb.x[i] - nb.x[nb.j[k]], q.W, q.dW_r};
    }
    PairWeight weight(Index k) const { return w[k - first]; }
};

/// A pair is its neighbour index; r_ij is x_i - x_j from the positions the list was built on.
/// Its kernel (W, dW/dr / r) is either stored by the search (16 bytes a pair) or, with
/// store_kernel false, evaluated from |r_ij| by the search's own code a row at a time into a
/// thread-local buffer as the loops reach it. Either way the same operations on the same
/// numbers, so the same bits: storing trades memory (in 3D, 250 pairs a particle, half of a
/// run's peak) for the time of evaluating the kernel in each loop instead of once.
template <int D>
struct NeighbourList {
    bool store_kernel = true;       // set before a build; see above
    std::vector<Index> offset;      // row start per particle (n+1)
    OverwriteVector<Index> j;       // neighbour index, ascending within a row, self excluded (nnz)
    OverwriteVector<PairWeight> w;  // the kernel of each pair (nnz; empty if not stored)
    std::vector<Vec<D>> x;          // the positions the list was built on (n): a body moved
                                    // within the step leaves its pairs' r_ij as they were
    std::vector<Real> closest;      // min |r_ij| of each row [m], inf for an empty row (n)
    typename QuinticKernel<D>::Pairwise kernel{QuinticKernel<D>{1.0}};  // of the last build
    std::uint64_t build = 0;  // a number no other build of any list has (keys the cache)

    Index rows() const { return static_cast<Index>(offset.size()) - 1; }
    Index begin(Index i) const { return offset[i]; }
    Index end(Index i) const { return offset[i + 1]; }
    /// x_i - x_j of pair k of row i
    Vec<D> r_ij(Index i, Index k) const { return x[i] - x[j[k]]; }
    /// the kernel of row i's pairs, indexed from begin(i); valid until this thread asks for
    /// another row
    const PairWeight* row_kernel(Index i) const {
        if (store_kernel) return w.data() + offset[i];
        return evaluated_row_kernel(i);
    }
    /// the kernel of pair k of row i (stored: read as it was before evaluation was an option,
    /// with no row offset to add)
    PairWeight weight(Index i, Index k) const {
        if (store_kernel) [[likely]]
            return w[k];
        return evaluated_row_kernel(i)[k - offset[i]];
    }
    /// row i, for a loop over its pairs
    PairRow<D> row(Index i) const { return PairRow<D>{*this, i, offset[i], row_kernel(i)}; }
    /// the geometry of pair k of row i (a loop over a row takes row(i) once instead)
    Pair<D> pair(Index i, Index k) const {
        const PairWeight w = weight(i, k);
        return Pair<D>{r_ij(i, k), w.W, w.dW_r};
    }
    const PairWeight* evaluated_row_kernel(Index i) const {
        RowKernelCache& c = row_kernel_cache;
        if (c.row != i || c.build != build) [[unlikely]]
            fill_row_kernel<D>(*this, i, c);
        return c.w;
    }
    std::size_t bytes() const {
        return offset.capacity() * sizeof(Index) + j.capacity() * sizeof(Index) +
               w.capacity() * sizeof(PairWeight) + x.capacity() * sizeof(Vec<D>) +
               closest.capacity() * sizeof(Real);
    }
};

/// Scratch of the cell grid, kept to reuse its allocations.
template <int D>
struct CellGrid {
    Vec<D> origin = Vec<D>::Zero();
    Eigen::Matrix<Index, D, 1> dims = Eigen::Matrix<Index, D, 1>::Zero();
    Real cell = 0;
    std::vector<Index> cell_start;  // (ncells+1)
    std::vector<Index> sorted;      // particle indices grouped by cell, ascending within a cell
    std::vector<Vec<D>> x_sorted;   // x[sorted[k]]: the scans read candidates contiguously
    std::vector<Index> cell_of;     // (n)
};

/// Builds the neighbour list of all particles within the kernel support. `has_row` (empty: all)
/// says which particles get their row; the others are neighbours only, with an empty row (over
/// several ranks: the ghosts beyond the support of every owned particle, whose own sums no
/// owned value reads). The row of a particle marked in `apart` (empty: none) leaves out the other
/// marked particles, and theirs it (the walls' rows, when no stage sums a wall over walls).
template <int D>
void build_neighbours(std::span<const Vec<D>> x, const QuinticKernel<D>& kernel, CellGrid<D>& grid,
                      NeighbourList<D>& nbrs, std::span<const std::uint8_t> has_row = {},
                      std::span<const std::uint8_t> apart = {});

namespace detail {
/// The non-negative values of v in ascending order, sorted in place by bytes (least significant
/// first, as many bytes as the span max - min needs); the result is v itself or a thread-local
/// buffer. The search's sort of long (3D) rows, declared here so that spans no scene's rows reach
/// (more than 2^24) can be tested.
std::span<const Index> radix_ascending(std::span<Index> v);
}  // namespace detail

}  // namespace isph
