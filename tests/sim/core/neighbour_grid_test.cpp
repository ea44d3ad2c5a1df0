// The cell-list neighbour search against a brute-force all-pairs search: the same neighbours,
// rows ascending, pair geometry equal to the kernel's own W(r) and dW(r) to the bit, and each
// row's closest distance. Random clouds in 2D (rows of ~50, sorted by rank) and 3D (rows of
// ~250, sorted by bytes), with shuffled indices and coincident particles.
#include "sim/core/neighbour_grid.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <span>
#include <vector>

namespace isph::neighbour_grid_test {
namespace {

template <int D>
void expect_matches_brute_force(const std::vector<Vec<D>>& x, const QuinticKernel<D>& k,
                                bool check_sort_paths = true, bool store_kernel = true,
                                const std::vector<std::uint8_t>& apart = {}) {
    CellGrid<D> grid;
    NeighbourList<D> nb;
    nb.store_kernel = store_kernel;
    build_neighbours<D>(x, k, grid, nb, {}, apart);
    EXPECT_EQ(nb.w.size(), store_kernel ? nb.j.size() : 0u);
    const Index n = static_cast<Index>(x.size());
    ASSERT_EQ(nb.rows(), n);
    ASSERT_EQ(nb.closest.size(), x.size());
    const Real rc2 = k.support() * k.support();
    std::size_t longest = 0;
    for (Index i = 0; i < n; ++i) {
        std::vector<Index> want;
        for (Index j = 0; j < n; ++j)
            if (j != i && (x[i] - x[j]).squaredNorm() < rc2 &&
                (apart.empty() || !(apart[i] && apart[j])))
                want.push_back(j);
        const std::vector<Index> got(nb.j.begin() + nb.begin(i), nb.j.begin() + nb.end(i));
        ASSERT_EQ(got, want) << "row " << i;
        longest = std::max(longest, got.size());
        Real closest = std::numeric_limits<Real>::infinity();
        for (Index q = nb.begin(i); q < nb.end(i); ++q) {
            const Pair<D> p = nb.pair(i, q);
            const Real r = std::sqrt((x[i] - x[nb.j[q]]).squaredNorm());
            ASSERT_EQ(p.r_ij, x[i] - x[nb.j[q]]);
            ASSERT_EQ(p.W, k.W(r)) << "r/h = " << r / k.h;
            ASSERT_EQ(p.dW_r, r > 0 ? k.dW(r) / r : 0.0) << "r/h = " << r / k.h;
            closest = std::min(closest, r);
        }
        ASSERT_EQ(nb.closest[i], closest) << "row " << i;
    }
    // both sorting paths ran: rank (<= 128) in 2D, bytes in 3D
    if (!check_sort_paths) return;
    if constexpr (D == 2)
        EXPECT_LE(longest, 128u);
    else
        EXPECT_GT(longest, 128u);
}

template <int D>
std::vector<Vec<D>> jittered_cloud(int per_side, Real d0, std::uint32_t seed) {
    std::mt19937 g(seed);
    std::uniform_real_distribution<Real> u(-0.45, 0.45);
    std::vector<Vec<D>> x;
    Eigen::Matrix<int, D, 1> c = Eigen::Matrix<int, D, 1>::Zero();
    const int total = D == 2 ? per_side * per_side : per_side * per_side * per_side;
    for (int l = 0; l < total; ++l) {
        int r = l;
        for (int d = 0; d < D; ++d) {
            c[d] = r % per_side;
            r /= per_side;
        }
        Vec<D> p;
        for (int d = 0; d < D; ++d) p[d] = (c[d] + 0.5 + u(g)) * d0;
        x.push_back(p);
    }
    x.push_back(x[7]);  // a coincident pair: r = 0, dW/r must be 0, not NaN
    std::shuffle(x.begin(), x.end(), g);
    return x;
}

TEST(NeighbourGrid, TwoDimensionalRowsMatchBruteForce) {
    const Real d0 = 0.01;
    expect_matches_brute_force<2>(jittered_cloud<2>(40, d0, 3), QuinticKernel<2>{1.3 * d0});
}

TEST(NeighbourGrid, ThreeDimensionalRowsMatchBruteForce) {
    const Real d0 = 0.01;
    expect_matches_brute_force<3>(jittered_cloud<3>(14, d0, 5), QuinticKernel<3>{1.3 * d0});
}

// particles marked `apart` (the walls, when no stage sums a wall over walls) leave each other
// out of their rows and keep every other pair: in both sort paths, about half marked
TEST(NeighbourGrid, MarkedParticlesLeaveEachOtherOut) {
    const Real d0 = 0.01;
    auto marks = [](std::size_t n, std::uint32_t seed) {
        std::mt19937 g(seed);
        std::vector<std::uint8_t> a(n);
        for (std::uint8_t& m : a) m = g() % 2;
        return a;
    };
    const std::vector<Vec<2>> x2 = jittered_cloud<2>(40, d0, 3);
    expect_matches_brute_force<2>(x2, QuinticKernel<2>{1.3 * d0}, true, true, marks(x2.size(), 1));
    const std::vector<Vec<3>> x3 = jittered_cloud<3>(14, d0, 5);
    expect_matches_brute_force<3>(x3, QuinticKernel<3>{1.3 * d0}, true, false, marks(x3.size(), 2));
}

// Points on spheres (circles in 2D) of radius just below, at and just above the support around a
// few centres placed at different spots within their cells: the pairs at the support's edge, in
// every direction, are the ones a cell-level shortcut of the search could lose. The same rows as
// the brute force, to the last pair. `dirs` points on each shell: many (rows of hundreds, the
// bytes path) or few (rows up to 128, the rank path, of lengths not a multiple of 16).
template <int D>
std::vector<Vec<D>> shells_at_the_support(Real rc, Real d0, int dirs) {
    std::vector<Vec<D>> x;
    for (int c = 0; c < 3; ++c) {
        Vec<D> centre = Vec<D>::Constant(10 * d0 * (c + 1));
        // 0.19 and 0.38 of a cell (rc / 2 = 1.95 d0) off the first: different spots in a cell
        centre[0] += 0.37 * c * d0;
        centre[D - 1] += 0.21 * c * d0;
        x.push_back(centre);
        for (const Real f : {1 - 1e-12, 1 - 2e-16, 1.0, 1 + 2e-16, 1 + 1e-12})
            for (int k = 0; k < dirs; ++k) {
                Vec<D> e;
                if constexpr (D == 2) {
                    const Real a = 2 * M_PI * k / dirs;
                    e = Vec<D>(std::cos(a), std::sin(a));
                } else {  // a Fibonacci sphere
                    const Real z = 1 - (2 * k + 1.0) / dirs, rho = std::sqrt(1 - z * z);
                    const Real a = k * M_PI * (3 - std::sqrt(5.0));
                    e = Vec<D>(rho * std::cos(a), rho * std::sin(a), z);
                }
                x.push_back(centre + f * rc * e);
            }
    }
    return x;
}

// the kernel evaluated where the loops read it (NeighbourList::store_kernel false, 3D's
// default) has the stored kernel's bits, on one thread and on two
TEST(NeighbourGrid, EvaluatedKernelHasTheStoredBits) {
    const Real d0 = 0.01;
    expect_matches_brute_force<2>(jittered_cloud<2>(40, d0, 3), QuinticKernel<2>{1.3 * d0}, true,
                                  false);
    expect_matches_brute_force<3>(jittered_cloud<3>(14, d0, 5), QuinticKernel<3>{1.3 * d0}, true,
                                  false);
    const std::vector<Vec<3>> x = jittered_cloud<3>(14, d0, 7);
    const QuinticKernel<3> k{1.3 * d0};
    CellGrid<3> grid;
    NeighbourList<3> stored, evaluated;
    evaluated.store_kernel = false;
    build_neighbours<3>(x, k, grid, stored);
    build_neighbours<3>(x, k, grid, evaluated);
    ASSERT_EQ(stored.j, evaluated.j);
    ASSERT_EQ(stored.closest, evaluated.closest);
    for (const int threads : {1, 2}) {
        const int before = omp_get_max_threads();
        omp_set_num_threads(threads);
        const Index n = evaluated.rows();
        std::vector<std::uint8_t> same(static_cast<std::size_t>(n), 0);
#pragma omp parallel for schedule(dynamic, 7)
        for (Index i = 0; i < n; ++i) {
            bool ok = true;
            for (Index q = evaluated.begin(i); q < evaluated.end(i); ++q) {
                const Pair<3> a = stored.pair(i, q), b = evaluated.pair(i, q);
                ok = ok && a.W == b.W && a.dW_r == b.dW_r && a.r_ij == b.r_ij;
            }
            same[i] = ok;
        }
        omp_set_num_threads(before);
        EXPECT_EQ(std::count(same.begin(), same.end(), 0), 0) << threads << " threads";
    }
}

TEST(NeighbourGrid, PairsAtTheSupportsEdgeAreKeptInEveryDirection) {
    const Real d0 = 0.01;
    const QuinticKernel<2> k2{1.3 * d0};
    expect_matches_brute_force<2>(shells_at_the_support<2>(k2.support(), d0, 720), k2, false);
    // 23 a shell: the centres' rows are 115 long (<= 128, ranked), the shells' up to about 60
    expect_matches_brute_force<2>(shells_at_the_support<2>(k2.support(), d0, 23), k2);
    const QuinticKernel<3> k3{1.3 * d0};
    expect_matches_brute_force<3>(shells_at_the_support<3>(k3.support(), d0, 1000), k3, false);
}

// 3D rows (over 128) are sorted by bytes, as many as the span of their indices has. A clump of
// 344 particles (one pair coincident), half of it before and half behind 65400 particles alone
// on a line, has rows whose indices span more than 65536, so they are in order only once the
// third byte is sorted too: ascending and complete, still.
TEST(NeighbourGrid, RowsOfLargeIndicesComeOutAscending) {
    const Real d0 = 0.01;
    const QuinticKernel<3> k{1.3 * d0};
    const Real rc = k.support();
    const std::vector<Vec<3>> clump = jittered_cloud<3>(7, d0, 13);
    const Index half = static_cast<Index>(clump.size()) / 2;
    const Index alone = 65400;
    std::vector<Vec<3>> x(clump.begin(), clump.begin() + half);
    // 1.1 rc apart: out of each other's support and the clump's, on a grid of few cells
    for (Index i = 0; i < alone; ++i) x.push_back(Vec<3>(-1.1 * rc * (i + 1), 0, 0));
    x.insert(x.end(), clump.begin() + half, clump.end());
    CellGrid<3> grid;
    NeighbourList<3> nb;
    build_neighbours<3>(x, k, grid, nb);
    const Index n = static_cast<Index>(x.size());
    std::vector<Index> in_clump;
    for (Index i = 0; i < n; ++i)
        if (i < half || i >= half + alone) in_clump.push_back(i);
    for (Index i = half; i < half + alone; i += 997)
        EXPECT_EQ(nb.end(i), nb.begin(i)) << "row " << i;
    std::size_t longest = 0, spanning = 0;
    for (const Index i : in_clump) {
        std::vector<Index> want;
        for (const Index j : in_clump)
            if (j != i && (x[i] - x[j]).squaredNorm() < rc * rc) want.push_back(j);
        const std::vector<Index> got(nb.j.begin() + nb.begin(i), nb.j.begin() + nb.end(i));
        ASSERT_EQ(got, want) << "row " << i;
        longest = std::max(longest, got.size());
        spanning += got.size() > 128 && got.back() - got.front() >= 65536;
    }
    EXPECT_GT(longest, 128u);   // the radix path ran
    EXPECT_GT(spanning, 100u);  // on rows that need the third byte
}

// The long rows' byte sort, on spans no scene's rows reach: 1, 2, 3 and 4 bytes of max - min
// (the fourth needs a span over 2^24, 16.7 million indices apart), from a low of 0 and from
// high in the index range, with repeats and in a shuffled order; std::sort is the reference.
TEST(NeighbourGrid, RadixSortOrdersRowsOfEverySpan) {
    std::mt19937 rng(5);
    const std::vector<std::uint32_t> spans{200, 60000, 16000000, 20000000, 2147483647u};
    for (const std::uint32_t span : spans) {
        for (const Index lo : {Index{0}, static_cast<Index>(2147483647u - span)}) {
            std::uniform_int_distribution<Index> pick(lo, static_cast<Index>(lo + span));
            std::vector<Index> v{lo, static_cast<Index>(lo + span)};  // the span's two ends
            for (int q = 0; q < 298; ++q) v.push_back(pick(rng));
            for (int q = 0; q < 10; ++q)
                v.push_back(v[static_cast<std::size_t>(q * 7)]);  // repeats
            std::shuffle(v.begin(), v.end(), rng);
            std::vector<Index> want = v;
            std::sort(want.begin(), want.end());
            const std::span<const Index> got = detail::radix_ascending(v);
            EXPECT_EQ(std::vector<Index>(got.begin(), got.end()), want)
                << "span " << span << " from " << lo;
        }
    }
    std::vector<Index> one{42};
    EXPECT_EQ(detail::radix_ascending(one)[0], 42);
    std::vector<Index> none;
    EXPECT_TRUE(detail::radix_ascending(none).empty());
}

TEST(NeighbourGrid, IsolatedParticlesHaveEmptyRows) {
    const std::vector<Vec<2>> x{Vec<2>(0, 0), Vec<2>(1, 0)};
    CellGrid<2> grid;
    NeighbourList<2> nb;
    build_neighbours<2>(x, QuinticKernel<2>{0.01}, grid, nb);
    EXPECT_EQ(nb.end(0) - nb.begin(0), 0);
    EXPECT_EQ(nb.end(1) - nb.begin(1), 0);
    EXPECT_EQ(nb.closest[0], std::numeric_limits<Real>::infinity());
}

// The list is the run's largest array. A step with a few more pairs than the last must not
// double its room (std::vector's growth), which held 2.0M pairs of room for 1.0M in the 25k
// dam break column: room grows by a sixteenth, and the rebuilt list is still the right one.
TEST(NeighbourGrid, ListGrowsByASixteenthNotByDoubling) {
    const Real d0 = 0.01;
    const QuinticKernel<2> k{1.3 * d0};
    std::vector<Vec<2>> x = jittered_cloud<2>(40, d0, 11);
    CellGrid<2> grid;
    NeighbourList<2> nb;
    build_neighbours<2>(x, k, grid, nb);
    const std::size_t first = nb.j.size();
    for (Vec<2>& p : x) p *= 0.98;  // closer: about 4% more pairs
    build_neighbours<2>(x, k, grid, nb);
    const std::size_t grown = nb.j.size();
    ASSERT_GT(grown, first);
    EXPECT_LE(nb.j.capacity(), grown + grown / 16);
    expect_matches_brute_force<2>(x, k);
}

}  // namespace
}  // namespace isph::neighbour_grid_test
