// The neighbour search's candidate scan: on this CPU's path (AVX-512 where it has it) the same
// indices, in the same order, as a plain test of every candidate, for runs of every length
// from 0 to 40 (whole vectors of 16, and each tail), with candidates exactly on the support's
// edge (not within: |r|^2 < rc^2 is strict), coincident with x_i, the particle itself, and NaN
// coordinates (never within). The scan stores whole vectors: nothing may land past the room it
// is given.
#include "candidate_scan.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace isph {
namespace {

template <int D>
void expect_scan_matches_a_plain_test() {
    std::mt19937 gen(7 + D);
    std::uniform_real_distribution<Real> u(-1.0, 1.0);
    const Real rc = 0.75;  // with xi[0] = 0.25, xi[0] + rc and its distance are exact
    const Real rc2 = rc * rc;
    std::vector<Real> xi(D);
    for (Real& c : xi) c = u(gen);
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
                default: break;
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
                    ? scan_candidates_portable<D>(xs.data(), ids.data(), kb, ke, xi.data(), self, rc2, out.data())
                    : scan_candidates<D>(xs.data(), ids.data(), kb, ke, xi.data(), self, rc2, out.data());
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

TEST(CandidateScan, TwoDimensionalScanKeepsThePlainTestsIndicesInOrder) {
    expect_scan_matches_a_plain_test<2>();
}

TEST(CandidateScan, ThreeDimensionalScanKeepsThePlainTestsIndicesInOrder) {
    expect_scan_matches_a_plain_test<3>();
}

// The vectorised path is the one this project's machines take; a CPU without AVX-512 runs the
// portable scan, which the tests above then hold to the plain test alone.
TEST(CandidateScan, ReportsWhichPathItTakes) {
#if defined(__x86_64__) && defined(__GNUC__)
    const bool avx512 = __builtin_cpu_supports("avx512f") != 0;
#else
    const bool avx512 = false;
#endif
    EXPECT_EQ(scan_candidates_vectorised(), avx512);
    if (!avx512) GTEST_SKIP() << "no AVX-512 here: only the portable scan was tested";
}

}  // namespace
}  // namespace isph
