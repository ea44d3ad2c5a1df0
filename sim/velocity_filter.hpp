#pragma once
// Velocity filter against the approximate projection's grid-scale mode (bench/README.md, "What
// the mode is"). The corrected pressure gradient is not the adjoint of the difference
// divergence, so the step's velocity map u* -> u* - G Lap^-1 D u* has an eigenvalue slightly
// above one (about 1.006 in still water, an odd-even pattern just below the P = 0 surface),
// and long runs grow that mode from round-off. Approximate projections on grids have the same
// trouble and take it out with a filter (Almgren, Bell & Crutchfield, SIAM J. Sci. Comput. 22
// (2000) 1139); this is a fourth-order one for particles:
//     u <- u - eps R(R u),   R f_i = sum_j W_ij (f_j - f_i + G_i r_ij) / (W(0) + sum_j W_ij),
// a Shepard residual over fluid neighbours with the field's corrected gradient G_i taken out,
// so R is zero for any linear field on any support (a wall's or the surface's edge included).
// In a full support R of a Fourier mode is its lattice symbol, about W^(k)/W^(0) - 1, in
// [-1, 0] (-1.00003 for the checkerboard at h = 1.3 d0): an odd-even mode loses a fraction eps
// each time the filter acts (every step, or every interval-th), a wave of kh = 0.1 about 6e-6 eps. The step is stable for eps R^2 < 2; eps is kept in
// (0, 1]. Fluid particles and fluid neighbours only: walls and bodies have their own
// velocities, which the filter must not pull the fluid towards. Where the fluid side is too
// thin for the gradient correction (a splash) R is not zero for a linear field, and the filter
// leaves the particle alone.
#include <span>
#include <vector>

#include "neighbour_grid.hpp"
#include "params.hpp"
#include "particles.hpp"

namespace isph {

/// Scratch of the filter, kept between steps (sized only when the filter is on).
template <int D>
struct VelocityFilterScratch {
    std::vector<Mat<D>> L;       // fluid-only gradient correction B^-1 (n)
    std::vector<Vec<D>> moment;  // sum_j W_ij r_ij / sum_j W_ij over fluid neighbours [m] (n)
    std::vector<Real> shepard;   // 1 / (W(0) + sum_j W_ij) over fluid neighbours (n)
    std::vector<Vec<D>> r1, r2;  // R u and R(R u) [m/s] (n)
};

/// Applies u <- u - eps R(R u) to the fluid particles' velocities (eps = the filter's
/// coefficient). Gather-only: the same bits at any thread count.
template <int D>
void velocity_filter(const Params<D>& prm, const Particles<D>& pa, const NeighbourList<D>& nb,
                     VelocityFilterScratch<D>& scratch, std::span<Vec<D>> u);

}  // namespace isph
