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

    // grid over the particles' bounding box, one cell per support radius
    Vec<D> lo = x[0], hi = x[0];
    for (Index i = 1; i < n; ++i) { lo = lo.cwiseMin(x[i]); hi = hi.cwiseMax(x[i]); }
    grid.cell = rc;
    grid.origin = lo;
    long long ncells = 1;
    for (int d = 0; d < D; ++d) {
        grid.dims[d] = static_cast<Index>(std::floor((hi[d] - lo[d]) / rc)) + 1;
        ncells *= grid.dims[d];
    }
    if (ncells > (1LL << 31) - 2)
        throw std::runtime_error("neighbour grid too large: particles spread over " +
                                 std::to_string(ncells) + " cells");
    auto cell_coord = [&](const Vec<D>& p) {
        Eigen::Matrix<Index, D, 1> c;
        for (int d = 0; d < D; ++d)
            c[d] = std::clamp<Index>(static_cast<Index>((p[d] - grid.origin[d]) / rc), 0,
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

    // visit the 3^D cells around i; returns candidates within rc via f(j, r_ij, r)
    auto visit = [&](Index i, auto&& f) {
        const Eigen::Matrix<Index, D, 1> ci = cell_coord(x[i]);
        Eigen::Matrix<Index, D, 1> c;
        const int nstencil = D == 2 ? 9 : 27;
        for (int s = 0; s < nstencil; ++s) {
            int t = s;
            bool inside = true;
            for (int d = 0; d < D; ++d) {
                c[d] = ci[d] + (t % 3) - 1;
                t /= 3;
                if (c[d] < 0 || c[d] >= grid.dims[d]) inside = false;
            }
            if (!inside) continue;
            const Index l = linear(c);
            for (Index k = grid.cell_start[l]; k < grid.cell_start[l + 1]; ++k) {
                const Index j = grid.sorted[k];
                if (j == i) continue;
                const Vec<D> rij = x[i] - x[j];
                const Real r2 = rij.squaredNorm();
                if (r2 < rc * rc) f(j, rij, std::sqrt(r2));
            }
        }
    };

    // pass 1: count; pass 2: fill and sort each row by j
    std::vector<Index> count(static_cast<std::size_t>(n));
    for_each_index(n, [&](Index i) {
        Index c = 0;
        visit(i, [&](Index, const Vec<D>&, Real) { ++c; });
        count[i] = c;
    });
    for (Index i = 0; i < n; ++i) nbrs.offset[i + 1] = nbrs.offset[i] + count[i];
    const std::size_t nnz = static_cast<std::size_t>(nbrs.offset[n]);
    nbrs.j.resize(nnz);
    nbrs.pair.resize(nnz);
    for_each_index(n, [&](Index i) {
        Index k = nbrs.offset[i];
        visit(i, [&](Index j, const Vec<D>& rij, Real r) {
            nbrs.j[k] = j;
            const Real dW = kernel.dW(r);
            nbrs.pair[k] = Pair<D>{rij, r, kernel.W(r), dW, r > 0 ? dW / r : 0.0};
            ++k;
        });
        // insertion order follows cells; sort the row by j (rows are short)
        const Index b = nbrs.offset[i], e = nbrs.offset[i + 1];
        std::vector<Index> perm(static_cast<std::size_t>(e - b));
        for (Index q = 0; q < e - b; ++q) perm[q] = q;
        std::sort(perm.begin(), perm.end(),
                  [&](Index a, Index c) { return nbrs.j[b + a] < nbrs.j[b + c]; });
        std::vector<Index> js(perm.size());
        std::vector<Pair<D>> ps(perm.size());
        for (std::size_t q = 0; q < perm.size(); ++q) {
            js[q] = nbrs.j[b + perm[q]];
            ps[q] = nbrs.pair[b + perm[q]];
        }
        std::copy(js.begin(), js.end(), nbrs.j.begin() + b);
        std::copy(ps.begin(), ps.end(), nbrs.pair.begin() + b);
    });
}

template void build_neighbours<2>(std::span<const Vec<2>>, const QuinticKernel<2>&, CellGrid<2>&,
                                  NeighbourList<2>&);
template void build_neighbours<3>(std::span<const Vec<3>>, const QuinticKernel<3>&, CellGrid<3>&,
                                  NeighbourList<3>&);

}  // namespace isph
