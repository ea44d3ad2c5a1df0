#pragma once
// Cell-linked-list neighbour search (cells of the kernel support), rebuilt every step.
// The result is a CSR list with each row's j sorted ascending, so every SPH sum has a fixed
// order, and the pair geometry (r_ij = x_i - x_j, W, dW/dr / r) precomputed once.
#include <span>
#include <vector>

#include "kernel_quintic.hpp"
#include "types.hpp"

namespace isph {

// Only what cannot be had cheaply from the rest is stored (32 bytes a pair in 2D): the SPH loops
// stream this list at the memory's bandwidth, so every byte of it is time in each of them.
template <int D>
struct Pair {
    Vec<D> r_ij;  // x_i - x_j [m]
    Real W;       // W(r) [1/m^D]
    Real dW_r;    // dW/dr / r [1/m^(D+2)], <= 0; 0 for coincident particles (r = 0), never NaN
    /// grad_i W_ij = dW/dr r_ij / r
    Vec<D> grad_W() const { return r_ij * dW_r; }
};

template <int D>
struct NeighbourList {
    std::vector<Index> offset;   // row start per particle (n+1)
    std::vector<Index> j;        // neighbour index, ascending within a row, self excluded (nnz)
    std::vector<Pair<D>> pair;   // pair geometry (nnz)
    std::vector<Real> closest;   // min |r_ij| of each row [m], inf for an empty row (n)

    Index rows() const { return static_cast<Index>(offset.size()) - 1; }
    Index begin(Index i) const { return offset[i]; }
    Index end(Index i) const { return offset[i + 1]; }
    std::size_t bytes() const {
        return offset.capacity() * sizeof(Index) + j.capacity() * sizeof(Index) +
               pair.capacity() * sizeof(Pair<D>) + closest.capacity() * sizeof(Real);
    }
};

/// Scratch of the cell grid, kept to reuse its allocations.
template <int D>
struct CellGrid {
    Vec<D> origin;
    Eigen::Matrix<Index, D, 1> dims;
    Real cell = 0;
    std::vector<Index> cell_start;  // (ncells+1)
    std::vector<Index> sorted;      // particle indices grouped by cell, ascending within a cell
    std::vector<Vec<D>> x_sorted;   // x[sorted[k]]: the scans read candidates contiguously
    std::vector<Index> cell_of;     // (n)
};

/// Builds the neighbour list of all particles within the kernel support.
template <int D>
void build_neighbours(std::span<const Vec<D>> x, const QuinticKernel<D>& kernel, CellGrid<D>& grid,
                      NeighbourList<D>& nbrs);

}  // namespace isph
