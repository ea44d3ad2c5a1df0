#pragma once
// Compressed sparse row matrix with a deterministic parallel product (rows are independent).
#include <algorithm>
#include <span>
#include <vector>

#include "parallel.hpp"
#include "types.hpp"

namespace isph {

struct CsrMatrix {
    Index rows = 0;
    std::vector<Index> row_ptr;  // (rows+1)
    std::vector<Index> col;      // ascending within a row (nnz)
    std::vector<Real> val;       // (nnz)

    Index nnz() const { return rows ? row_ptr[rows] : 0; }

    /// y = A x (rows_by_fours: each row's terms added in column order from zero)
    void multiply(std::span<const Real> x, std::span<Real> y) const;
};

/// Row sums of A four rows at a time: done(i, s) with s = start(i), then s = term(s, k) over
/// row i's entries k in column order. One row's terms wait on each other (an add takes 3-4
/// cycles); four rows' do not, so four sums advance together. Each row still takes its own
/// terms in its own order, so every s has the bits of one row at a time. Rows [4 g, 4 g + 4).
template <class Start, class Term, class Done>
inline void rows_by_fours(const CsrMatrix& A, Index g, Start&& start, Term&& term, Done&& done) {
    const Index i = 4 * g;
    const Index* rp = A.row_ptr.data();
    if (i + 4 > A.rows) {
        for (Index r = i; r < A.rows; ++r) {
            Real s = start(r);
            for (Index k = rp[r]; k < rp[r + 1]; ++k) s = term(s, k);
            done(r, s);
        }
        return;
    }
    const Index k0 = rp[i], k1 = rp[i + 1], k2 = rp[i + 2], k3 = rp[i + 3], k4 = rp[i + 4];
    const Index m = std::min(std::min(k1 - k0, k2 - k1), std::min(k3 - k2, k4 - k3));
    Real s0 = start(i), s1 = start(i + 1), s2 = start(i + 2), s3 = start(i + 3);
    for (Index q = 0; q < m; ++q) {
        s0 = term(s0, k0 + q);
        s1 = term(s1, k1 + q);
        s2 = term(s2, k2 + q);
        s3 = term(s3, k3 + q);
    }
    for (Index k = k0 + m; k < k1; ++k) s0 = term(s0, k);
    for (Index k = k1 + m; k < k2; ++k) s1 = term(s1, k);
    for (Index k = k2 + m; k < k3; ++k) s2 = term(s2, k);
    for (Index k = k3 + m; k < k4; ++k) s3 = term(s3, k);
    done(i, s0);
    done(i + 1, s1);
    done(i + 2, s2);
    done(i + 3, s3);
}

/// groups of four rows of an n-row matrix
inline Index row_groups(Index n) { return (n + 3) / 4; }

inline void CsrMatrix::multiply(std::span<const Real> x, std::span<Real> y) const {
    const Index* c = col.data();
    const Real* v = val.data();
    const Real* xp = x.data();
    for_each_row(row_groups(rows), [&](Index g) {
        rows_by_fours(
            *this, g, [](Index) { return Real(0); },
            [&](Real s, Index k) { return s + v[k] * xp[c[k]]; }, [&](Index i, Real s) { y[i] = s; });
    });
}

}  // namespace isph
