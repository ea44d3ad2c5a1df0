// The neighbour search's candidate scan: on this CPU's path (AVX-512 where it has it) the same
// indices, in the same order, as a plain test of every candidate, for runs of every length
// from 0 to 40 (whole vectors of 16, and each tail), with candidates exactly on the support's
// edge (not within: |r|^2 < rc^2 is strict), coincident with x_i, the particle itself, and NaN
// coordinates (never within). The scan stores whole vectors: nothing may land past the room it
// is given.
#include "sim/core/candidate_scan.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <limits>
#include <random>
#include <vector>

namespace isph::candidate_scan_test {
namespace {

template <int D>
void expect_scan_matches_a_plain_test() {
    std::mt19937 gen(7 + D);
    std::uniform_real_distribution<Real> u(-1.0, 1.0);
    const Real rc = 0.75;  // with xi[0] = 0.25, xi[0] + rc and its distance are exact
    const Real rc2 = rc * rc;
    // x_i near the origin, within reach of it: the lanes past a run's end, which read as 0,
    // would be within the support if the scan did not cut them
    std::vector<Real> xi(D, 0.1);
    xi[0] = 0.25;
    const Index self = 12345;
    const Index sentinel = -777;
    std::size_t rows_with_each_kind = 0;
    for (Index len = 0; len <= 40; ++len) {
        for (Index kb : {0, 3}) {  // unaligned starts too
            const Index ke = kb + len;
            std::vector<Real> xs(static_cast<std::size_t>(D) * ke);
            std::vector<Index> ids(static_cast<std::size_t>(ke));
            bool edge = false, nan = false, itself = false;
            for (Index k = 0; k < ke; ++k) {
                Real* const p = xs.data() + D * k;
                for (int d = 0; d < D; ++d) p[d] = xi[d] + u(gen);
                ids[k] = 100 + 7 * k;
                switch (k % 9) {
                    case 2:  // on the edge along an axis: r^2 == rc2 exactly is not within
                        for (int d = 0; d < D; ++d) p[d] = xi[d];
                        p[0] = xi[0] + rc;
                        edge = edge || k >= kb;
                        break;
                    case 4:  // coincident with x_i: within (r = 0)
                        for (int d = 0; d < D; ++d) p[d] = xi[d];
                        break;
                    case 5:
                        ids[k] = self;  // x_i itself, wherever it stands: never its own neighbour
                        itself = itself || k >= kb;
                        break;
                    case 7:
                        p[D - 1] = std::numeric_limits<Real>::quiet_NaN();
                        nan = nan || k >= kb;
                        break;
                    default:
                        break;
                }
            }
            std::vector<Index> want;
            for (Index k = kb; k < ke; ++k) {
                Real d2 = 0;
                for (int d = 0; d < D; ++d) d2 += (xi[d] - xs[D * k + d]) * (xi[d] - xs[D * k + d]);
                if (d2 < rc2 && ids[k] != self) want.push_back(ids[k]);
            }
            for (const bool portable : {false, true}) {
                // the room promised: len + kScanPad, then sentinels that must survive
                std::vector<Index> out(static_cast<std::size_t>(len + kScanPad + 8), sentinel);
                const Index m = portable
                                    ? scan_candidates_portable<D>(xs.data(), ids.data(), kb, ke,
                                                                  xi.data(), self, rc2, out.data())
                                    : scan_candidates<D>(xs.data(), ids.data(), kb, ke, xi.data(),
                                                         self, rc2, out.data());
                ASSERT_EQ(m, static_cast<Index>(want.size())) << "len " << len << " kb " << kb;
                EXPECT_EQ(std::vector<Index>(out.begin(), out.begin() + m), want)
                    << "len " << len << " kb " << kb << (portable ? " portable" : "");
                for (std::size_t q = static_cast<std::size_t>(len + kScanPad); q < out.size(); ++q)
                    ASSERT_EQ(out[q], sentinel) << "written past the room, len " << len;
            }
            rows_with_each_kind += edge && nan && itself;
        }
    }
    EXPECT_GT(rows_with_each_kind, 50u);  // the special candidates were there to be tested
}

// Candidates whose squared distance is the support's squared radius to the last bit, off every
// axis: with rc2 = that distance as squared_distance sums it the candidate is out, one ulp above
// it is in. A scan that summed the 3D axes in another order would be off by an ulp for some of
// them and decide otherwise (the test counts how many; in 2D the two orders agree). Each at every
// place of a run of 40 (the first and second half of a vector, the tail).
template <int D>
void expect_scan_sums_like_squared_distance() {
    std::mt19937 gen(11 + D);
    std::uniform_real_distribution<Real> u(-0.5, 0.5);
    const Index len = 40;
    std::vector<Real> xi(D);
    for (Real& c : xi) c = u(gen);
    std::vector<Index> ids(static_cast<std::size_t>(len));
    for (Index k = 0; k < len; ++k) ids[k] = k;
    std::size_t decided_by_the_last_bit = 0;
    for (int trial = 0; trial < 200; ++trial) {
        std::vector<Real> p(D);
        for (Real& c : p) c = u(gen);
        const Real rc2_at = squared_distance<D>(xi.data(), p.data());
        const Index at = trial % len;
        // the others far away: only the candidate at `at` can be within reach
        std::vector<Real> xs(static_cast<std::size_t>(D) * len, 1e3);
        for (int d = 0; d < D; ++d) xs[D * at + d] = p[d];
        std::vector<Index> out(static_cast<std::size_t>(len + kScanPad));
        for (const bool portable : {false, true}) {
            auto scan = [&](Real rc2) {
                return portable ? scan_candidates_portable<D>(xs.data(), ids.data(), 0, len,
                                                              xi.data(), -1, rc2, out.data())
                                : scan_candidates<D>(xs.data(), ids.data(), 0, len, xi.data(), -1,
                                                     rc2, out.data());
            };
            EXPECT_EQ(scan(rc2_at), 0) << "trial " << trial << (portable ? " portable" : "");
            ASSERT_EQ(scan(std::nextafter(rc2_at, 1e9)), 1) << "trial " << trial;
            EXPECT_EQ(out[0], at);
        }
        // how often another summation order would have been caught
        Real other = (xi[D - 1] - p[D - 1]) * (xi[D - 1] - p[D - 1]);
        for (int d = D - 2; d >= 0; --d) other += (xi[d] - p[d]) * (xi[d] - p[d]);
        decided_by_the_last_bit += other != rc2_at;
    }
    if constexpr (D == 3) {
        EXPECT_GT(decided_by_the_last_bit, 20u);
    }
}

TEST(CandidateScan, DistancesAreSummedAsSquaredDistanceSumsThem) {
    expect_scan_sums_like_squared_distance<2>();
    expect_scan_sums_like_squared_distance<3>();
    std::cout << "candidate scan path on this CPU: "
              << (scan_candidates_vectorised() ? "AVX-512" : "portable") << "\n";
}

TEST(CandidateScan, TwoDimensionalScanKeepsThePlainTestsIndicesInOrder) {
    expect_scan_matches_a_plain_test<2>();
}

TEST(CandidateScan, ThreeDimensionalScanKeepsThePlainTestsIndicesInOrder) {
    expect_scan_matches_a_plain_test<3>();
}

}  // namespace
}  // namespace isph::candidate_scan_test
