// sim/distributed/partition: Zoltan's parts of a lattice dealt round robin. Every particle ends
// on exactly one rank, the shares are balanced to the tolerance asked for, the parts are compact
// (each rank's box is about its share of the domain, not the whole of it), and the same input
// gives the same parts. Run on 1, 2 and 3 ranks.
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>

#include "lattice.hpp"

namespace isph::distributed::partition_test {
namespace {

using test::dealt_lattice;
using test::lattice_size;
using test::migrated;

constexpr int kN = 30;  // 900 points in 2D, 27,000 in 3D
constexpr Real kD0 = 0.01;

template <int D>
Real box_volume(const std::vector<Vec<D>>& x) {
    if (x.empty()) return 0;
    Vec<D> lo = x[0], hi = x[0];
    for (const Vec<D>& p : x) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
    }
    return (hi - lo).prod();
}

template <int D>
void check_parts(PartitionMethod method, int n) {
    const Ranks me = world();
    const auto L = dealt_lattice<D>(n, kD0);
    const PartitionOptions opt{method, 1.05};
    const std::vector<int> dest = partition<D>(L.x, L.id, opt);
    const auto P = migrated(L, dest);

    // every id once over all ranks: the count and the sum of ids are the lattice's
    const std::int64_t total = lattice_size<D>(n);
    std::int64_t id_sum = 0;
    for (const std::int64_t g : P.id) id_sum += g;
    EXPECT_EQ(sum_over_ranks(static_cast<std::int64_t>(P.id.size())), total);
    EXPECT_EQ(sum_over_ranks(id_sum), total * (total - 1) / 2);
    EXPECT_TRUE(std::adjacent_find(P.id.begin(), P.id.end(),
                                   [](auto a, auto b) { return a >= b; }) == P.id.end())
        << "a rank's particles are in ascending id";

    // balanced: the largest share within the tolerance (and one particle of rounding)
    const double share = static_cast<double>(total) / me.size;
    EXPECT_LE(max_over_ranks(static_cast<double>(P.id.size())), 1.05 * share + 1);

    // compact: before, each rank's box is the whole domain; after, about 1/size of it
    const Real whole = box_volume(std::vector<Vec<D>>{test::lattice_point<D>(0, n, kD0),
                                                      test::lattice_point<D>(total - 1, n, kD0)});
    EXPECT_NEAR(box_volume(L.x), whole, 0.25 * whole);
    if (me.size > 1) {
        EXPECT_LE(box_volume(P.x), 0.75 * whole) << "rank " << me.rank;
    }

    // the same input, the same parts
    EXPECT_EQ(partition<D>(L.x, L.id, opt), dest);
}

TEST(Partition, HsfcParts2DAreWholeBalancedCompactAndRepeatable) {
    check_parts<2>(PartitionMethod::hsfc, kN);
}
TEST(Partition, RcbParts2DAreWholeBalancedCompactAndRepeatable) {
    check_parts<2>(PartitionMethod::rcb, kN);
}
TEST(Partition, HsfcParts3DAreWholeBalancedCompactAndRepeatable) {
    check_parts<3>(PartitionMethod::hsfc, 20);
}
TEST(Partition, RcbParts3DAreWholeBalancedCompactAndRepeatable) {
    check_parts<3>(PartitionMethod::rcb, 20);
}

// weights move the cut: particles of weight 3 in the lattice's left half take three times the
// work, so the total weight, not the count, is balanced
TEST(Partition, WeightsAreBalancedNotCounts) {
    const Ranks me = world();
    const auto L = dealt_lattice<2>(kN, kD0);
    std::vector<double> w(L.x.size());
    for (std::size_t i = 0; i < w.size(); ++i) w[i] = L.x[i][0] < 0.5 * kN * kD0 ? 3.0 : 1.0;
    const std::vector<int> dest = partition<2>(L.x, L.id, {PartitionMethod::rcb, 1.05}, w);
    const Routing r = route_to(dest);
    const std::vector<double> mine = exchange(r, std::span<const double>(w));
    double weight = 0;
    for (const double v : mine) weight += v;
    EXPECT_LE(imbalance(weight), 1.05 + 3.0 * me.size / sum_over_ranks(weight));
    if (me.size > 1) {
        // by count the ranks differ: the left half's ranks hold fewer particles
        EXPECT_GT(imbalance(static_cast<double>(mine.size())), 1.2);
    }
}

TEST(Partition, MethodNamesAndBadIds) {
    EXPECT_EQ(parse_partition_method("hsfc"), PartitionMethod::hsfc);
    EXPECT_EQ(parse_partition_method("rcb"), PartitionMethod::rcb);
    EXPECT_THROW(parse_partition_method("metis"), std::invalid_argument);
    const std::vector<Vec<2>> x = {Vec<2>(0, 0)};
    const std::vector<std::int64_t> bad = {-1};
    EXPECT_THROW(partition<2>(x, bad, {}), std::out_of_range);  // before any collective call
}

}  // namespace
}  // namespace isph::distributed::partition_test
