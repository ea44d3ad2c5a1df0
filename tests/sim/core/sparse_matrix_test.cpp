// CsrMatrix::multiply: each row's sum has the bits of adding its terms one at a time in column
// order, whatever the rows' lengths and the thread count (CG's products and residuals rest on
// it).
#include "sim/core/sparse_matrix.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>
#include <vector>

namespace isph::sparse_matrix_test {
namespace {

// rows of random lengths (0 to 60), and values of magnitudes up to 1e8 and down to 1e-8 and
// below, so a sum taken in another order gives other bits
CsrMatrix uneven(Index rows, Index cols, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_int_distribution<int> len(0, 60), column(0, cols - 1), expo(-8, 8);
    std::uniform_real_distribution<double> mant(-1.0, 1.0);
    CsrMatrix A;
    A.rows = rows;
    A.row_ptr.push_back(0);
    for (Index i = 0; i < rows; ++i) {
        const int m = len(rng);
        std::vector<Index> c(static_cast<std::size_t>(m));
        for (Index& j : c) j = column(rng);
        std::sort(c.begin(), c.end());
        for (Index j : c) {
            A.col.push_back(j);
            A.val.push_back(mant(rng) * std::pow(10.0, expo(rng)));
        }
        A.row_ptr.push_back(static_cast<Index>(A.col.size()));
    }
    return A;
}

std::vector<Real> serial_product(const CsrMatrix& A, const std::vector<Real>& x) {
    std::vector<Real> y(static_cast<std::size_t>(A.rows));
    for (Index i = 0; i < A.rows; ++i) {
        Real s = 0;
        for (Index k = A.row_ptr[i]; k < A.row_ptr[i + 1]; ++k) s += A.val[k] * x[A.col[k]];
        y[i] = s;
    }
    return y;
}

TEST(CsrMatrix, ProductHasTheBitsOfEachRowSummedInColumnOrder) {
    // odd and even row counts (an odd count splits unevenly on two threads), and tiny ones
    for (Index rows : {4001, 4002, 4003, 4004, 3, 1}) {
        const CsrMatrix A = uneven(rows, 5000, 17u + static_cast<unsigned>(rows));
        std::mt19937 rng(5);
        std::uniform_real_distribution<double> u(-1.0, 1.0);
        std::vector<Real> x(5000);
        for (Real& v : x)
            v = u(rng) * std::pow(10.0, std::uniform_int_distribution<int>(-6, 6)(rng));
        const std::vector<Real> want = serial_product(A, x);
        for (int threads : {1, 2}) {
            const int saved = omp_get_max_threads();
            omp_set_num_threads(threads);
            int team =
                0;  // the pass for two threads must have had them (OMP_THREAD_LIMIT=1 would not)
#pragma omp parallel
            {
#pragma omp single
                team = omp_get_num_threads();
            }
            std::vector<Real> y(static_cast<std::size_t>(rows), -1.0);
            A.multiply(x, y);
            omp_set_num_threads(saved);
            ASSERT_EQ(team, threads) << "the product could not be run on " << threads << " threads";
            EXPECT_EQ(0, std::memcmp(y.data(), want.data(), y.size() * sizeof(Real)))
                << rows << " rows, " << threads << " threads";
        }
        // the order matters for these values: summed backwards, some row comes out different
        bool order_matters = false;
        for (Index i = 0; i < rows && !order_matters; ++i) {
            Real s = 0;
            for (Index k = A.row_ptr[i + 1] - 1; k >= A.row_ptr[i]; --k)
                s += A.val[k] * x[A.col[k]];
            order_matters = s != want[i];
        }
        if (rows > 100) {
            EXPECT_TRUE(order_matters) << rows << " rows";
        }
    }
}

}  // namespace
}  // namespace isph::sparse_matrix_test
