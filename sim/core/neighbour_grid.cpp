#include "sim/core/neighbour_grid.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <new>
#include <stdexcept>

#include "sim/core/array_growth.hpp"
#include "sim/core/candidate_scan.hpp"
#include "sim/core/parallel.hpp"

namespace isph {

namespace detail {

// longer rows (3D, about 250; counting ranks would take m^2 compares): a least-significant-digit
// radix sort by bytes, as many as the span of the row's indices has; no comparisons to mispredict
std::span<const Index> radix_ascending(std::span<Index> v) {
    thread_local std::vector<Index> tmp;
    const std::size_t m = v.size();
    if (m == 0) return v;
    if (tmp.size() < m) tmp.resize(2 * m);
    // the digits of x - lo: a row's indices span less than the largest index (a fluid row far
    // from the walls, a few layers of the lattice), so often one byte fewer
    Index lo = v[0], hi = v[0];
    for (const Index x : v) {
        lo = std::min(lo, x);
        hi = std::max(hi, x);
    }
    const auto span = static_cast<std::uint32_t>(hi - lo);
    Index* a = v.data();
    Index* b = tmp.data();
    for (int shift = 0; shift < 32 && (shift == 0 || (span >> shift) > 0); shift += 8) {
        std::array<Index, 256> count{};
        auto digit = [&](Index x) { return (static_cast<std::uint32_t>(x - lo) >> shift) & 255; };
        for (std::size_t q = 0; q < m; ++q) ++count[digit(a[q])];
        Index sum = 0;
        for (Index& c : count) {
            const Index here = c;
            c = sum;
            sum += here;
        }
        for (std::size_t q = 0; q < m; ++q) b[count[digit(a[q])]++] = a[q];
        std::swap(a, b);
    }
    return {a, m};
}

}  // namespace detail

namespace {

/// The values of v (distinct) in ascending order. Up to 128 of them (a 2D row) by rank: each
/// value's place is the count of smaller ones, a branch-free vectorised loop, where std::sort's
/// comparisons, taken at random, mispredict. Larger rows (3D) by bytes (radix_ascending), which
/// is faster there than std::sort (measured: bench/README.md, "Measurements moved out of the
/// code"). Either way the same order. v must have room for kRankPad values past its end: the
/// counts run over whole vectors of 16 (no scalar remainder loop), the tail's counts unused.
constexpr std::size_t kRankPad = 16;
constexpr Index kRankMax = 128;

// the count for every value of v, 16 values at a time: each v[p] adds 1 to the counts of the
// larger ones among the 16, vectorised across them. Counting value by value ended in a
// horizontal sum per value that cost twice its compares (measured: bench/README.md, issue 6,
// `04cdeb8`). Compiled for AVX-512, AVX2 and the baseline, the CPU's choice made at load time:
// integer compares, so the same ranks on each.
#if defined(__x86_64__) && defined(__GNUC__) && defined(__gnu_linux__)  // needs ifunc
#define ISPH_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define ISPH_CLONES
#endif
ISPH_CLONES void rank_into(const Index* v, Index m, Index padded, Index* rank, Index* out) {
    for (Index b = 0; b < padded; b += kRankPad) {
        Index acc[kRankPad] = {};  // one block's counts, a vector register's worth
        const Index* const vb = v + b;
        for (Index p = 0; p < m; ++p) {
            const Index x = v[p];
#pragma omp simd
            for (std::size_t l = 0; l < kRankPad; ++l) acc[l] += x < vb[l];
        }
        for (std::size_t l = 0; l < kRankPad; ++l) rank[b + l] = acc[l];
    }
    for (Index q = 0; q < m; ++q) out[rank[q]] = v[q];
}

// How many of the candidates xs[kb, ke) (ids[kb, ke)) lie within the support of xi, i itself
// not counted: the search's first pass, over about twice the neighbours. Cloned like rank_into;
// the fill (scan_candidates) tests the same squared_distance, so the two agree at every vector
// width (and the fill checks that they do before it writes a row).
template <int D>
ISPH_CLONES Index count_within(const Real* xs, const Index* ids, Index kb, Index ke, const Real* xi,
                               Index i, Real rc2) {
    Index c = 0;
#pragma omp simd reduction(+ : c)
    for (Index k = kb; k < ke; ++k)
        c += static_cast<Index>((squared_distance<D>(xi, xs + D * k) < rc2) & (ids[k] != i));
    return c;
}

// The kernel of one row's pairs: r = sqrt(r2[q]) into r2[q], W and dW/dr / r into w[q] (0 at
// r = 0, with no division to guard: a guarded one keeps the loop scalar). The same clones as
// rank_into: every operation here (sqrt, /, *, +, -, compares) is correctly rounded in IEEE
// arithmetic at any vector width and the build forbids fused multiply-adds
// (-ffp-contract=off), so each clone gives the same bits; the baseline's two lanes were slow
// (measured: bench/README.md, issue 6, `b8d1a30`).
template <int D>
ISPH_CLONES void kernel_of_row(const typename QuinticKernel<D>::Pairwise& kernel, Real* r2, Index m,
                               PairWeight* w) {
#pragma omp simd
    for (Index q = 0; q < m; ++q) {
        const Real r = std::sqrt(r2[q]);
        r2[q] = r;
        const Real dW = kernel.derivative(r);
        w[q].W = kernel.value(r);
        const bool apart = r > 0;
        w[q].dW_r = (apart ? dW : 0.0) / (apart ? r : 1.0);
    }
}

std::span<const Index> ascending(std::span<Index> v) {
    const Index m = static_cast<Index>(v.size());
    if (m > kRankMax) return detail::radix_ascending(v);
    thread_local std::vector<Index> out(kRankMax), rank(kRankMax + kRankPad);
    const Index padded = static_cast<Index>((v.size() + kRankPad - 1) / kRankPad * kRankPad);
    rank_into(v.data(), m, padded, rank.data(), out.data());
    return {out.data(), v.size()};
}

std::uint64_t next_build() {
    static std::atomic<std::uint64_t> count{0};
    return ++count;
}

}  // namespace

template <int D>
void fill_row_kernel(const NeighbourList<D>& nb, Index i, RowKernelCache& c) {
    const Index k0 = nb.offset[i];
    const Index m = nb.offset[i + 1] - k0;
    if (c.room < m) {
        // the longest row so far, with room to spare
        const Index room = 2 * m;
        std::free(c.w);
        std::free(c.r);
        c.w = static_cast<PairWeight*>(std::malloc(sizeof(PairWeight) * room));
        c.r = static_cast<Real*>(std::malloc(sizeof(Real) * room));
        if (!c.w || !c.r) throw std::bad_alloc();
        c.room = room;
    }
    // the search's evaluation (build_neighbours, where the kernel is stored)
    const Real* const xi = nb.x[i].data();
    const Index* const jr = nb.j.data() + k0;
    for (Index q = 0; q < m; ++q) c.r[q] = squared_distance<D>(xi, nb.x[jr[q]].data());
    kernel_of_row<D>(nb.kernel, c.r, m, c.w);
    c.build = nb.build;
    c.row = i;
}

template <int D>
void build_neighbours(std::span<const Vec<D>> x, const QuinticKernel<D>& kernel, CellGrid<D>& grid,
                      NeighbourList<D>& nbrs, std::span<const std::uint8_t> has_row,
                      std::span<const std::uint8_t> apart) {
    const Index n = static_cast<Index>(x.size());
    if ((!has_row.empty() && has_row.size() != x.size()) ||
        (!apart.empty() && apart.size() != x.size()))
        throw std::invalid_argument("neighbour search: a mask's size is not the particle count");
    const Real rc = kernel.support();
    nbrs.offset.assign(static_cast<std::size_t>(n) + 1, 0);
    if (n == 0) {
        nbrs.j.clear();
        nbrs.w.clear();
        nbrs.x.clear();
        nbrs.closest.clear();
        return;
    }

    // grid over the particles' bounding box, cells of half the support radius: the 5^D cells
    // around a particle hold (2.5 rc)^D of candidates instead of the (3 rc)^D of support-sized
    // cells
    constexpr int kReach = 2;  // cells each side
    const Real cell = rc / kReach;
    Vec<D> lo = x[0], hi = x[0];
    for (Index i = 1; i < n; ++i) {
        lo = lo.cwiseMin(x[i]);
        hi = hi.cwiseMax(x[i]);
    }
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

    grid.x_sorted.resize(static_cast<std::size_t>(n));
    for_each_index(n, [&](Index k) { grid.x_sorted[k] = x[grid.sorted[k]]; });

    // row(k_begin, k_end) for each run of grid.sorted that covers the cells within kReach of
    // particle i (cells along x are contiguous in the linear numbering, so a run a cell row)
    auto cell_rows = [&](Index i, auto&& row) {
        const Eigen::Matrix<Index, D, 1> ci = cell_coord(x[i]);
        Eigen::Matrix<Index, D, 1> lo_c, hi_c;
        for (int d = 0; d < D; ++d) {
            lo_c[d] = std::max<Index>(0, ci[d] - kReach);
            hi_c[d] = std::min<Index>(grid.dims[d] - 1, ci[d] + kReach);
        }
        auto one = [&](Eigen::Matrix<Index, D, 1> c) {
            c[0] = lo_c[0];
            const Index l0 = linear(c);
            row(grid.cell_start[l0], grid.cell_start[l0 + (hi_c[0] - lo_c[0]) + 1]);
        };
        Eigen::Matrix<Index, D, 1> c = lo_c;
        if constexpr (D == 2) {
            for (c[1] = lo_c[1]; c[1] <= hi_c[1]; ++c[1]) one(c);
        } else {
            for (c[2] = lo_c[2]; c[2] <= hi_c[2]; ++c[2])
                for (c[1] = lo_c[1]; c[1] <= hi_c[1]; ++c[1]) one(c);
        }
    };
    const Real rc2 = rc * rc;

    // pass 1 counts, pass 2 fills each row in place (no per-thread copy of the list: the pair
    // list is the largest array of a run, so it exists once)
    const ScanCandidates scan = scan_candidates_for_this_cpu<D>();
    // row i's candidates within reach into js (in grid order); of a particle marked apart, only
    // the unmarked ones
    auto candidates = [&](Index i, std::vector<Index>& js) {
        const Vec<D> xi = x[i];
        Index m = 0;
        cell_rows(i, [&](Index kb, Index ke) {
            const std::size_t room = static_cast<std::size_t>(m + ke - kb) +
                                     std::max(kRankPad, static_cast<std::size_t>(kScanPad));
            if (js.size() < room) js.resize(2 * room);
            m += scan(grid.x_sorted.data()->data(), grid.sorted.data(), kb, ke, xi.data(), i, rc2,
                      js.data() + m);
        });
        if (apart.empty() || !apart[i]) return m;
        Index kept = 0;
        for (Index q = 0; q < m; ++q)
            if (!apart[js[q]]) js[kept++] = js[q];
        return kept;
    };
    std::vector<Index> count(static_cast<std::size_t>(n));
    for_each_index(n, [&](Index i) {
        if (!has_row.empty() && !has_row[i]) {
            count[i] = 0;
            return;
        }
        if (!apart.empty() && apart[i]) {
            thread_local std::vector<Index> js;
            count[i] = candidates(i, js);
            return;
        }
        const Vec<D> xi = x[i];
        Index c = 0;
        cell_rows(i, [&](Index kb, Index ke) {
            c += count_within<D>(grid.x_sorted.data()->data(), grid.sorted.data(), kb, ke,
                                 xi.data(), i, rc2);
        });
        count[i] = c;
    });
    for (Index i = 0; i < n; ++i) nbrs.offset[i + 1] = nbrs.offset[i] + count[i];
    const std::size_t nnz = static_cast<std::size_t>(nbrs.offset[n]);
    resize_for_overwrite(nbrs.j, nnz);
    if (nbrs.store_kernel)
        resize_for_overwrite(nbrs.w, nnz);
    else
        OverwriteVector<PairWeight>().swap(nbrs.w);
    nbrs.x.assign(x.begin(), x.end());
    nbrs.closest.resize(static_cast<std::size_t>(n));
    nbrs.kernel = typename QuinticKernel<D>::Pairwise(kernel);
    nbrs.build = next_build();
    std::atomic<bool> miscounted{false};
    for_each_index(n, [&](Index i) {
        // the row's candidates within reach (scan_candidates, in grid order), its j ascending (a
        // small int sort), then the row into the list and its kernel values in that order
        thread_local std::vector<Index> js;
        if (!has_row.empty() && !has_row[i]) {
            nbrs.closest[i] = std::numeric_limits<Real>::infinity();
            return;
        }
        const Vec<D> xi = x[i];
        const Index m = candidates(i, js);
        if (m != count[i]) {  // cannot happen (the same test); a row never overruns its place
            miscounted = true;
            return;
        }
        const std::span<const Index> row = ascending(std::span<Index>(js.data(), m));
        const Index* const jr = row.data();
        const Index k0 = nbrs.offset[i];
        std::copy(jr, jr + m, nbrs.j.data() + k0);
        if (!nbrs.store_kernel) {
            // the closest neighbour from the squared distances the kernel would take (sqrt is
            // monotonic and correctly rounded: the least root is the root of the least)
            Real r2_min = std::numeric_limits<Real>::infinity();
            for (Index q = 0; q < m; ++q)
                r2_min = std::min(r2_min, squared_distance<D>(xi.data(), x[jr[q]].data()));
            nbrs.closest[i] = std::sqrt(r2_min);
            return;
        }
        // the kernel in two loops: a gather of |r_ij|^2, then the square root and eq. (2.11)
        // over contiguous values, which the compiler vectorises (the same IEEE operations on
        // the same numbers as one pair at a time, so the same bits)
        thread_local std::vector<Real> r2;
        if (r2.size() < static_cast<std::size_t>(m)) r2.resize(2 * static_cast<std::size_t>(m));
        Real* const rr = r2.data();
        for (Index q = 0; q < m; ++q) rr[q] = squared_distance<D>(xi.data(), x[jr[q]].data());
        kernel_of_row<D>(nbrs.kernel, rr, m, nbrs.w.data() + k0);
        Real closest = std::numeric_limits<Real>::infinity();
        for (Index q = 0; q < m; ++q) closest = std::min(closest, rr[q]);
        nbrs.closest[i] = closest;
    });
    if (miscounted)
        throw std::logic_error("neighbour search: the fill found other pairs than the count");
}

template void fill_row_kernel<2>(const NeighbourList<2>&, Index, RowKernelCache&);
template void fill_row_kernel<3>(const NeighbourList<3>&, Index, RowKernelCache&);
template void build_neighbours<2>(std::span<const Vec<2>>, const QuinticKernel<2>&, CellGrid<2>&,
                                  NeighbourList<2>&, std::span<const std::uint8_t>,
                                  std::span<const std::uint8_t>);
template void build_neighbours<3>(std::span<const Vec<3>>, const QuinticKernel<3>&, CellGrid<3>&,
                                  NeighbourList<3>&, std::span<const std::uint8_t>,
                                  std::span<const std::uint8_t>);

}  // namespace isph
