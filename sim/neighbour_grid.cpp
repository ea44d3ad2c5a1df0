#include "neighbour_grid.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "parallel.hpp"

namespace isph {

template <int D>
void build_neighbours(std::span<const Vec<D>> x, const QuinticKernel<D>& kernel, CellGrid<D>& grid,
                      NeighbourList<D>& nbrs) {
    const Index n = static_cast<Index>(x.size());
    const Real rc = kernel.support();
    nbrs.offset.assign(static_cast<std::size_t>(n) + 1, 0);
    if (n == 0) { nbrs.j.clear(); nbrs.pair.clear(); return; }

    // grid over the particles' bounding box, cells of half the support radius: the 5^D cells
    // around a particle hold (2.5 rc)^D of candidates instead of the (3 rc)^D of support-sized
    // cells
    constexpr int kReach = 2;  // cells each side
    const Real cell = rc / kReach;
    Vec<D> lo = x[0], hi = x[0];
    for (Index i = 1; i < n; ++i) { lo = lo.cwiseMin(x[i]); hi = hi.cwiseMax(x[i]); }
    grid.cell = cell;
    grid.origin = lo;
    long long ncells = 1;
    for (int d = 0; d < D; ++d) {
        grid.dims[d] = static_cast<Index>(std::floor((hi[d] - lo[d]) / cell)) + 1;
        ncells *= grid.dims[d];
    }
    if (ncells > (1LL << 31) - 2)
        throw std::runtime_error("neighbour grid too large: particles spread over " +
                                 std::to_string(ncells) + " cells");
    auto cell_coord = [&](const Vec<D>& p) {
        Eigen::Matrix<Index, D, 1> c;
        for (int d = 0; d < D; ++d)
            c[d] = std::clamp<Index>(static_cast<Index>((p[d] - grid.origin[d]) / cell), 0,
                                     grid.dims[d] - 1);
        return c;
    };
    auto linear = [&](const Eigen::Matrix<Index, D, 1>& c) {
        Index l = 0;
        for (int d = D - 1; d >= 0; --d) l = l * grid.dims[d] + c[d];
        return l;
    };

    // counting sort by cell (stable: ascending particle index inside each cell)
    grid.cell_of.resize(static_cast<std::size_t>(n));
    for_each_index(n, [&](Index i) { grid.cell_of[i] = linear(cell_coord(x[i])); });
    grid.cell_start.assign(static_cast<std::size_t>(ncells) + 1, 0);
    for (Index i = 0; i < n; ++i) ++grid.cell_start[grid.cell_of[i] + 1];
    for (long long c = 0; c < ncells; ++c) grid.cell_start[c + 1] += grid.cell_start[c];
    grid.sorted.resize(static_cast<std::size_t>(n));
    {
        std::vector<Index> fill(grid.cell_start.begin(), grid.cell_start.end() - 1);
        for (Index i = 0; i < n; ++i) grid.sorted[fill[grid.cell_of[i]]++] = i;
    }

    // f(j) for every j within rc of particle i (in cell order)
    auto scan = [&](Index i, auto&& f) {
        const Eigen::Matrix<Index, D, 1> ci = cell_coord(x[i]);
        Eigen::Matrix<Index, D, 1> lo_c, hi_c;
        for (int d = 0; d < D; ++d) {
            lo_c[d] = std::max<Index>(0, ci[d] - kReach);
            hi_c[d] = std::min<Index>(grid.dims[d] - 1, ci[d] + kReach);
        }
        const Real rc2 = rc * rc;
        auto scan_row = [&](Eigen::Matrix<Index, D, 1> c) {
            // cells lo_c[0]..hi_c[0] along x are contiguous in the linear numbering
            c[0] = lo_c[0];
            const Index l0 = linear(c);
            const Index k_end = grid.cell_start[l0 + (hi_c[0] - lo_c[0]) + 1];
            for (Index k = grid.cell_start[l0]; k < k_end; ++k) {
                const Index j = grid.sorted[k];
                if (j != i && (x[i] - x[j]).squaredNorm() < rc2) f(j);
            }
        };
        Eigen::Matrix<Index, D, 1> c = lo_c;
        if constexpr (D == 2) {
            for (c[1] = lo_c[1]; c[1] <= hi_c[1]; ++c[1]) scan_row(c);
        } else {
            for (c[2] = lo_c[2]; c[2] <= hi_c[2]; ++c[2])
                for (c[1] = lo_c[1]; c[1] <= hi_c[1]; ++c[1]) scan_row(c);
        }
    };

    // pass 1 counts, pass 2 fills each row in place (no per-thread copy of the list: the pair
    // list is the largest array of a run, so it exists once)
    std::vector<Index> count(static_cast<std::size_t>(n));
    for_each_index(n, [&](Index i) {
        Index c = 0;
        scan(i, [&](Index) { ++c; });
        count[i] = c;
    });
    for (Index i = 0; i < n; ++i) nbrs.offset[i + 1] = nbrs.offset[i] + count[i];
    const std::size_t nnz = static_cast<std::size_t>(nbrs.offset[n]);
    nbrs.j.resize(nnz);
    nbrs.pair.resize(nnz);
    for_each_index(n, [&](Index i) {
        // the row's j ascending (a small int sort), then the pair geometry in that order
        thread_local std::vector<Index> js;
        js.clear();
        scan(i, [&](Index j) { js.push_back(j); });
        std::sort(js.begin(), js.end());
        Index k = nbrs.offset[i];
        for (const Index j : js) {
            const Vec<D> rij = x[i] - x[j];
            const Real r = std::sqrt(rij.squaredNorm());
            const Real dW = kernel.dW(r);
            nbrs.j[k] = j;
            nbrs.pair[k] = Pair<D>{rij, r, kernel.W(r), dW, r > 0 ? dW / r : 0.0};
            ++k;
        }
    });
}

template void build_neighbours<2>(std::span<const Vec<2>>, const QuinticKernel<2>&, CellGrid<2>&,
                                  NeighbourList<2>&);
template void build_neighbours<3>(std::span<const Vec<3>>, const QuinticKernel<3>&, CellGrid<3>&,
                                  NeighbourList<3>&);

}  // namespace isph
