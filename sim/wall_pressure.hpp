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
#include <cstdint>

#include "params.hpp"
#include "particles.hpp"
#include "types.hpp"

namespace isph {

/// True for a dummy of a 3D tank's or box's edge or corner region (outside the wall's inner
/// box in more than one axis, so its normal is diagonal); a slope's dummies are never one.
template <int D>
bool edge_dummy(const Params<D>& prm, const Particles<D>& pa, Index w) {
    if constexpr (D != 3) return false;
    const std::int32_t id = pa.body[w];
    if (id < 0 || static_cast<std::size_t>(id) >= prm.walls.size() ||
        prm.walls[id].type == WallGeometry<D>::Type::Slope)
        return false;
    int axes = 0;
    for (int k = 0; k < D; ++k) axes += std::abs(pa.n_wall[w][k]) > 1e-9;
    return axes > 1;
}

template <int D>
Real mirror_pressure_jump(const Vec<D>& x_i, const Vec<D>& x_w, const Vec<D>& n_w,
                          const Vec<D>& u_star_i, const Vec<D>& u_w, const Vec<D>& grad_p_i,
                          Real rho_i, Real dt, bool edge = false) {
    const Vec<D> d = x_w - x_i;
    // a 3D edge or corner dummy (edge_dummy()) takes the lagged gradient only: with the Neumann
    // term too, the three walls of a corner over-corrected the corner particle's normal
    // velocity, 1.28x a step whatever dt (measured: still water at d0 = H/20 went from round-off
    // to 2% of sqrt(gH) by 0.45 s; with this rule the kinetic energy is 2e-17 of the potential
    // at 0.5 s). 2D corners are stable as they are.
    if (edge) return grad_p_i.dot(d);
    const Real dn = d.dot(n_w);
    const Vec<D> dt_vec = d - dn * n_w;
    return rho_i / dt * (u_star_i - u_w).dot(n_w) * dn + grad_p_i.dot(dt_vec);
}

}  // namespace isph
