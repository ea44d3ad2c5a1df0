// sim/distributed/comm: the global values every rank must agree on to the bit, and the
// all-to-all routing the partition and the halo are built on, and the rank-order sums a body's
// stages take (sim/core/rank_sums.hpp). Run on 1, 2 and 3 ranks.
#include "sim/distributed/comm.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numeric>
#include <span>
#include <vector>

#include "sim/core/rank_sums.hpp"

namespace isph::distributed::comm_test {
namespace {

// a value per rank whose sum depends on the order it is added in
double part_of(int rank) { return rank % 2 == 0 ? 1e16 : 1.0 + 0.1 * rank; }

TEST(Comm, SumIsTheRankOrderSumOnEveryRank) {
    const Ranks me = world();
    const double s = sum_over_ranks(part_of(me.rank));
    double expected = 0;
    for (int q = 0; q < me.size; ++q) expected += part_of(q);
    EXPECT_EQ(s, expected);  // bits: the left-to-right sum over ranks
    // and every rank holds the same bits
    EXPECT_EQ(max_over_ranks(s), s);
    EXPECT_EQ(min_over_ranks(s), s);
}

// the RankSums side of a Decomposition: every rank's values, in rank order
class AllRanks final : public RankSums {
   public:
    std::size_t owned_count() const override { return 3; }
    std::vector<Real> from_all_ranks(std::span<const Real> mine) const override {
        return gather_to_all(mine);
    }
};

// what a body's sums use (sim/core/rank_sums.hpp): entry by entry, the left-to-right sum over
// the ranks and their largest value, the same bits on every rank; nothing without ranks
TEST(Comm, RankSumsAddInRankOrderAndTakeTheLargest) {
    const Ranks me = world();
    const AllRanks ranks;
    std::vector<Real> v = {part_of(me.rank), -1.0 * me.rank, 0.25};
    isph::sum_over_ranks(&ranks, v);
    std::vector<Real> expected(3, 0.0);
    for (int q = 0; q < me.size; ++q) {
        expected[0] += part_of(q);
        expected[1] += -1.0 * q;
        expected[2] += 0.25;
    }
    EXPECT_EQ(v, expected);
    for (const Real x : v) EXPECT_EQ(max_over_ranks(x), x);  // the same on every rank

    std::vector<Real> m = {-static_cast<Real>(me.rank), static_cast<Real>(me.rank),
                           -std::numeric_limits<Real>::infinity()};
    isph::max_over_ranks(&ranks, m);
    EXPECT_EQ(m, (std::vector<Real>{0.0, static_cast<Real>(me.size - 1),
                                    -std::numeric_limits<Real>::infinity()}));

    std::vector<Real> alone = {1.5, -2.0};
    isph::sum_over_ranks(nullptr, alone);
    isph::max_over_ranks(nullptr, alone);
    EXPECT_EQ(alone, (std::vector<Real>{1.5, -2.0}));
    EXPECT_EQ(counted(&ranks, 10), 3u);
    EXPECT_EQ(counted(&ranks, 2), 2u);
    EXPECT_EQ(counted(nullptr, 10), 10u);
}

TEST(Comm, VectorSumIntegerSumMaxMinAndOffsets) {
    const Ranks me = world();
    const std::vector<double> mine = {part_of(me.rank), -2.0 * me.rank, 0.5};
    const std::vector<double> s = sum_over_ranks(std::span<const double>(mine));
    ASSERT_EQ(s.size(), 3u);
    double e0 = 0;
    for (int q = 0; q < me.size; ++q) e0 += part_of(q);
    EXPECT_EQ(s[0], e0);
    EXPECT_EQ(s[1], -1.0 * me.size * (me.size - 1));
    EXPECT_EQ(s[2], 0.5 * me.size);
    EXPECT_EQ(sum_over_ranks(std::int64_t{me.rank + 1}), std::int64_t{me.size * (me.size + 1) / 2});
    EXPECT_EQ(max_over_ranks(me.rank * 1.5), (me.size - 1) * 1.5);
    EXPECT_EQ(min_over_ranks(me.rank * 1.5 + 2.0), 2.0);
    // rank q holds q + 1 elements: its block starts at 1 + 2 + ... + q
    EXPECT_EQ(offset_over_ranks(me.rank + 1), std::int64_t{me.rank * (me.rank + 1) / 2});
}

// each rank sends element i (value 1000 rank + i) to rank (i mod size): rank q receives, in
// source-rank order, each source's elements i = q, q + size, ...
TEST(Comm, RouteToDeliversInSourceRankThenIndexOrder) {
    const Ranks me = world();
    const int n = 7 + me.rank;  // the ranks hold different counts
    std::vector<int> dest(n);
    std::vector<double> value(n);
    for (int i = 0; i < n; ++i) {
        dest[i] = (n - 1 - i) % me.size;  // given out of order: the routing sorts by rank
        value[i] = 1000.0 * me.rank + i;
    }
    const Routing r = route_to(dest);
    const std::vector<double> got = exchange(r, std::span<const double>(value));
    std::vector<double> expected;
    for (int src = 0; src < me.size; ++src)
        for (int i = 0; i < 7 + src; ++i)
            if ((7 + src - 1 - i) % me.size == me.rank) expected.push_back(1000.0 * src + i);
    EXPECT_EQ(got, expected);
    EXPECT_EQ(r.received(), static_cast<std::int64_t>(expected.size()));
}

// pairs may send one element to several ranks, and a struct travels whole
TEST(Comm, RoutePairsSendsAnElementToSeveralRanks) {
    const Ranks me = world();
    struct Item {
        int source;
        double x[2];
    };
    const std::vector<Item> items = {{me.rank, {1.0, 2.0}}, {me.rank, {3.0, 4.0}}};
    std::vector<int> rank;
    std::vector<std::int32_t> index;
    for (int q = 0; q < me.size; ++q) {  // item 1 to everyone, item 0 to the next rank only
        rank.push_back(q);
        index.push_back(1);
    }
    rank.push_back((me.rank + 1) % me.size);
    index.push_back(0);
    const Routing r = route_pairs(rank, index);
    const std::vector<Item> got = exchange(r, std::span<const Item>(items));
    const int from_previous = (me.rank + me.size - 1) % me.size;
    std::vector<std::pair<int, double>> seen;
    for (const Item& it : got) seen.emplace_back(it.source, it.x[0]);
    std::vector<std::pair<int, double>> expected;
    for (int src = 0; src < me.size; ++src) {
        expected.emplace_back(src, 3.0);  // item 1 came first in every source's list
        if (src == from_previous) expected.emplace_back(src, 1.0);
    }
    EXPECT_EQ(seen, expected);
}

}  // namespace
}  // namespace isph::distributed::comm_test
