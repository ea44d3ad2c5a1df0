#pragma once
// Wall-pressure rule for dummy particles (stabilised preset).
// A wall particle w seen from fluid particle i carries the mirror value P_w = P_i + dP_iw, where
// the normal part of dP is the projection's Neumann condition
//     dP/dn = rho_i / dt (u*_i - u_w) . n      (so that u^{n+1} . n = u_w . n at the wall)
// and the tangential part follows the fluid's (lagged) pressure gradient. In still water this is
// exactly rho g (y_i - y_w). It follows the idea of extrapolating the wall pressure from the fluid
// (Adami, Hu & Adams, JCP 231 (2012) 7057), made pairwise so that the PPE matrix couples fluid to
// fluid only and stays symmetric positive definite. In the correction step the value is floored
// at min(0, P_i + rho g . (x_w - x_i)): a wall only pushes (PressureSeen in isph_step.cpp); the
// PPE keeps the linear rule, so that its matrix and right-hand side do not depend on P.
#include <cmath>

#include "types.hpp"

namespace isph {

template <int D>
Real mirror_pressure_jump(const Vec<D>& x_i, const Vec<D>& x_w, const Vec<D>& n_w,
                          const Vec<D>& u_star_i, const Vec<D>& u_w, const Vec<D>& grad_p_i,
                          Real rho_i, Real dt) {
    const Vec<D> d = x_w - x_i;
    if constexpr (D == 3) {
        // a dummy of a 3D tank's edge or corner (its normal is diagonal) takes the lagged
        // gradient only: with the Neumann term too, the three walls of a corner over-corrected
        // the corner particle's normal velocity, 1.28x a step whatever dt (measured: still water
        // at d0 = H/20 went from round-off to 2% of sqrt(gH) by 0.45 s; with this rule the
        // kinetic energy is 1e-18 of the potential at 0.5 s). 2D corners are stable as they are.
        int axes = 0;
        for (int k = 0; k < D; ++k) axes += std::abs(n_w[k]) > 1e-9;
        if (axes > 1) return grad_p_i.dot(d);
    }
    const Real dn = d.dot(n_w);
    const Vec<D> dt_vec = d - dn * n_w;
    return rho_i / dt * (u_star_i - u_w).dot(n_w) * dn + grad_p_i.dot(dt_vec);
}

}  // namespace isph
