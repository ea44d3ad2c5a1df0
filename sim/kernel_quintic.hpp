#pragma once
// Quintic spline kernel, eq. (2.11) (Morris, Fox & Zhu 1997), support radius 3h.
// alpha_d = 1/(120 h), 7/(478 pi h^2), 1/(120 pi h^3) in 1D/2D/3D. The paper prints 120/h for 1D
// and 3/(359 pi h^3) for 3D; the normalisation test shows that 1/(120 h) and 1/(120 pi h^3) are
// the values that integrate to one (3/359 is 0.28% too large).
#include <cmath>
#include <numbers>

#include "types.hpp"

namespace isph {

template <int D>
struct QuinticKernel {
    Real h;  // smoothing length [m]

    static constexpr Real norm_unit() {
        if constexpr (D == 1) return 1.0 / 120.0;
        else if constexpr (D == 2) return 7.0 / (478.0 * std::numbers::pi);
        else return 1.0 / (120.0 * std::numbers::pi);
    }
    // h^D by multiplication: std::pow here was a fifth of a 3D step (it runs once a pair)
    Real alpha_d() const {
        Real hd = h;
        if constexpr (D >= 2) hd *= h;
        if constexpr (D == 3) hd *= h;
        return norm_unit() / hd;
    }
    Real support() const { return 3.0 * h; }

    /// W(r), eq. (2.11).
    Real W(Real r) const {
        const Real R = r / h;
        if (R >= 3.0) return 0.0;
        const Real a = 3.0 - R, b = 2.0 - R, c = 1.0 - R;
        Real w = a * a * a * a * a;
        if (R < 2.0) w -= 6.0 * b * b * b * b * b;
        if (R < 1.0) w += 15.0 * c * c * c * c * c;
        return alpha_d() * w;
    }

    /// dW/dr (<= 0); the gradient is dW/dr * r_ij / r.
    Real dW(Real r) const {
        const Real R = r / h;
        if (R >= 3.0) return 0.0;
        const Real a = 3.0 - R, b = 2.0 - R, c = 1.0 - R;
        Real w = -5.0 * a * a * a * a;
        if (R < 2.0) w += 30.0 * b * b * b * b;
        if (R < 1.0) w -= 75.0 * c * c * c * c;
        return alpha_d() / h * w;
    }
};

}  // namespace isph
