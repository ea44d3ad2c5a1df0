#pragma once
// How big a scene is before anything is allocated: an upper bound of its particle count (the
// lattices of scene_builder.cpp and dummy_particles.cpp, counted in floating point so that an
// absurd d0 cannot overflow) and the memory a run of it needs. The driver refuses a scene that
// would not fit the machine (app/machine_limits.hpp), and says how much it needs.
#include "scene/scene_spec.hpp"

namespace isph {

struct SceneSize {
    double fluid = 0, wall = 0, solid = 0;  // particles (upper bounds)
    double particles() const { return fluid + wall + solid; }
    double bytes = 0;                       // peak memory of a run [B] (estimate)
    double bytes_per_particle = 0;
};

/// Peak bytes per particle of a run: 1.5 KB of per-particle arrays plus 88 B for each
/// neighbour pair (the pair list, the PPE matrix row and its copies). The neighbours are the
/// lattice nodes within the kernel's support 3h: 48 in 2D at h = 1.3 d0 (5.7 KB, as measured by
/// bench/isph-bench on the dam break) and 248 in 3D.
double bytes_per_particle(int dimension, double h_over_d0);

/// The particle counts and memory of `spec` (validated by the loader).
SceneSize estimate_size(const SceneSpec& spec);

}  // namespace isph
