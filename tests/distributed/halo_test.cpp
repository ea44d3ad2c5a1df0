// sim/distributed/halo: on a partitioned lattice, every owned particle finds among its rank's
// owned particles and ghosts exactly the neighbours it has in the whole lattice (the counts and
// the sum of the neighbours' ids, against a serial search of the whole lattice), each ghost comes
// once, from another rank, with its owner's values; within_reach marks exactly the ghosts within
// one support of an owned particle. Run on 1, 2 and 3 ranks.
#include "sim/distributed/halo.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "lattice.hpp"

namespace isph::distributed::halo_test {
namespace {

using test::migrated;

// returns the largest rank's ghosts over its owned particles
template <int D>
double check_halo(PartitionMethod method, const std::vector<Vec<D>>& all, Real radius) {
    const Ranks me = world();
    const auto dealt = test::dealt_points<D>(all);
    const auto P = migrated(dealt, partition<D>(dealt.x, dealt.id, {method, 1.05}));
    const Routing halo = find_halo<D>(P.x, radius);
    EXPECT_LE(halo.received(), static_cast<std::int64_t>(all.size() - P.x.size()));
    const std::vector<Vec<D>> gx = exchange(halo, std::span<const Vec<D>>(P.x));
    const std::vector<std::int64_t> gid = exchange(halo, std::span<const std::int64_t>(P.id));
    // a field the ghosts must carry: a function of the owner's position
    std::vector<double> f(P.x.size());
    for (std::size_t i = 0; i < f.size(); ++i) f[i] = 3.0 * P.x[i][0] - P.x[i][D - 1] + 0.5;
    const std::vector<double> gf = exchange(halo, std::span<const double>(f));
    // the same counts by construction (one routing); no early return: the rest is collective
    EXPECT_EQ(gx.size(), gid.size());
    EXPECT_EQ(gf.size(), gid.size());

    // each ghost once, none owned here, each with its owner's position and value
    const std::set<std::int64_t> owned(P.id.begin(), P.id.end());
    const std::set<std::int64_t> ghosts(gid.begin(), gid.end());
    EXPECT_EQ(ghosts.size(), gid.size());
    int mismatched = 0;
    for (std::size_t k = 0; k < std::min({gid.size(), gx.size(), gf.size()}); ++k) {
        EXPECT_EQ(owned.count(gid[k]), 0u);
        const Vec<D> exact = all[gid[k]];
        if (gx[k] != exact || gf[k] != 3.0 * exact[0] - exact[D - 1] + 0.5) ++mismatched;
    }
    EXPECT_EQ(mismatched, 0);
    if (me.size == 1) {
        EXPECT_TRUE(gid.empty());
    }

    // every owned particle's neighbours, from owned + ghosts, against the whole lattice
    std::vector<Vec<D>> all_x = P.x;
    all_x.insert(all_x.end(), gx.begin(), gx.begin() + std::min(gx.size(), gid.size()));
    std::vector<std::int64_t> all_id = P.id;
    all_id.insert(all_id.end(), gid.begin(), gid.begin() + std::min(gx.size(), gid.size()));
    const std::int64_t total = static_cast<std::int64_t>(all.size());
    int wrong = 0;
    for (std::size_t i = 0; i < P.x.size(); ++i) {
        std::int64_t here = 0, here_ids = 0, whole = 0, whole_ids = 0;
        for (std::size_t j = 0; j < all_x.size(); ++j)
            if ((all_x[j] - P.x[i]).norm() <= radius) {
                ++here;
                here_ids += all_id[j];
            }
        for (std::int64_t g = 0; g < total; ++g)
            if ((all[g] - P.x[i]).norm() <= radius) {
                ++whole;
                whole_ids += g;
            }
        if (here != whole || here_ids != whole_ids) ++wrong;
    }
    EXPECT_EQ(wrong, 0) << "rank " << me.rank << ": owned particles missing neighbours";
    return max_over_ranks(static_cast<double>(gid.size()) / std::max<std::size_t>(1, P.id.size()));
}

// the support of the quintic kernel at h = 1.3 d0: 3.9 d0
constexpr Real kD0 = 0.01, kSupport = 3.9 * kD0;

// the halo is a shell: in 2D, fewer ghosts than owned particles once the parts are compact (a
// 3D lattice this small cut in three is thinner than its two shells)
TEST(Halo, RcbGhostsCompleteEveryNeighbourhood2D) {
    const double ratio =
        check_halo<2>(PartitionMethod::rcb, test::lattice_points<2>(40, kD0), kSupport);
    if (world().size > 1) {
        EXPECT_LT(ratio, 1.0);
    }
}
TEST(Halo, HsfcGhostsCompleteEveryNeighbourhood2D) {
    const double ratio =
        check_halo<2>(PartitionMethod::hsfc, test::lattice_points<2>(40, kD0), kSupport);
    if (world().size > 1) {
        EXPECT_LT(ratio, 1.0);
    }
}
TEST(Halo, RcbGhostsCompleteEveryNeighbourhood3D) {
    check_halo<3>(PartitionMethod::rcb, test::lattice_points<3>(14, kD0), kSupport);
}

// a dam break's particles: Hilbert-curve parts that hold stretches of the tank's walls far from
// the water, whose bounding boxes cover most of the tank; the ghosts must still be a thin shell
// (measured 0.1 ghosts an owned particle on 2 ranks; a box test sent every particle to every rank)
TEST(Halo, HsfcGhostsOfADamBreakAreAShellNotTheWholeTank) {
    const double ratio =
        check_halo<2>(PartitionMethod::hsfc, test::dam_break_points(40, kD0), kSupport);
    if (world().size > 1) {
        EXPECT_LT(ratio, 0.5);
    }
}

// which ghosts need a neighbour row: those within the radius of an owned particle, against a
// search of all pairs; a lattice cut at a slanted line into "owned" and "ghosts" (local)
template <int D>
void check_within_reach(int n) {
    const std::vector<Vec<D>> all = test::lattice_points<D>(n, kD0);
    std::vector<Vec<D>> owned, ghosts;
    for (const Vec<D>& x : all) (x[0] + 0.3 * x[1] < 0.5 * n * kD0 ? owned : ghosts).push_back(x);
    const std::vector<std::uint8_t> near = within_reach<D>(owned, ghosts, kSupport);
    ASSERT_EQ(near.size(), ghosts.size());
    int wrong = 0, inner = 0;
    for (std::size_t g = 0; g < ghosts.size(); ++g) {
        bool exact = false;
        for (const Vec<D>& o : owned) exact = exact || (o - ghosts[g]).norm() <= kSupport;
        wrong += exact != (near[g] != 0);
        inner += exact;
    }
    EXPECT_EQ(wrong, 0);
    // a band along the cut, not all and not none
    EXPECT_GT(inner, 0);
    EXPECT_LT(inner, static_cast<int>(ghosts.size()) / 2);
    EXPECT_TRUE(
        (within_reach<D>({}, ghosts, kSupport) == std::vector<std::uint8_t>(ghosts.size(), 0)));
}
TEST(Halo, WithinReachMarksTheGhostsWithinOneSupport2D) { check_within_reach<2>(40); }
TEST(Halo, WithinReachMarksTheGhostsWithinOneSupport3D) { check_within_reach<3>(14); }

}  // namespace
}  // namespace isph::distributed::halo_test
