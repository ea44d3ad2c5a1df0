#pragma once
// Adaptive time step: dt = min(cfl h / max|u|, 0.1 sqrt(h / |g|), 0.125 h^2 / nu, dt_max), then
// shortened so that the run lands exactly on the next output time (never a sliver of a step:
// the remaining interval is split evenly when it is less than two steps).
#include <cmath>
#include <limits>

#include "params.hpp"

namespace isph {

struct DtLimits {
    Real cfl, force, viscous;
};

template <int D>
DtLimits dt_limits(const Params<D>& prm, Real u_max) {
    const Real h = prm.kernel.h;
    const Real inf = std::numeric_limits<Real>::infinity();
    const Real gn = prm.g.norm();
    return DtLimits{u_max > 0 ? prm.cfl * h / u_max : inf, gn > 0 ? 0.1 * std::sqrt(h / gn) : inf,
                    prm.nu > 0 ? 0.125 * h * h / prm.nu : inf};
}

/// The step from time t, given the stable step and the next time that must be hit exactly.
inline Real land_on(Real t, Real dt_stable, Real t_next) {
    const Real rest = t_next - t;
    if (rest <= dt_stable * (1 + 1e-9)) return rest;
    if (rest < 2 * dt_stable) return 0.5 * rest;
    return dt_stable;
}

template <int D>
Real stable_dt(const Params<D>& prm, Real u_max) {
    const DtLimits l = dt_limits(prm, u_max);
    return std::min({l.cfl, l.force, l.viscous, prm.dt_max});
}

}  // namespace isph
