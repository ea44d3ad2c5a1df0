#pragma once
// Dummy wall particles (section 2.4): regularly placed on the d0 lattice with zero velocity, in
// enough layers to fill the 3h kernel support next to every wall. Each carries the unit normal
// into the fluid used by the wall-pressure rule.
#include "particles.hpp"

namespace isph {

/// Layers needed to fill the support: ceil(3h / d0).
int wall_layers(Real h, Real d0);

/// A tank around the fluid box [lo, hi]: bed below lo[1], side walls outside lo/hi in the other
/// dimensions up to hi[1], open top. Normals point from the dummy to its nearest point of the box.
template <int D>
void seed_tank(Particles<D>& pa, const Vec<D>& lo, const Vec<D>& hi, Real d0, int layers,
               Real rho0, std::int32_t wall_id);

/// A solid block of dummies filling [lo, hi]; normals point out of its nearest face.
template <int D>
void seed_block(Particles<D>& pa, const Vec<D>& lo, const Vec<D>& hi, Real d0, Real rho0,
                std::int32_t wall_id);

}  // namespace isph
