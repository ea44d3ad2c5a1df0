#pragma once
// SceneSpec -> Params<D> (method names resolved, presets applied) and the initial SimState<D>
// (fluid on the d0 lattice with hydrostatic pressure, dummy walls).
#include "params.hpp"
#include "scene/scene_spec.hpp"
#include "sim_state.hpp"

namespace isph {

/// The stabilisation options a preset stands for, before the scene's own overrides.
struct ResolvedMethod {
    WallPressure wall_pressure;
    GradientForm gradient;
    bool laplacian_correction;
    FreeSurfaceParams free_surface;
    ShiftingParams shifting;
    CollisionParams collision;
    bool hydrostatic_bodies;
    bool clamp_negative_pressure;
    SurfacePressure surface_pressure;
};
ResolvedMethod resolve_method(const MethodSpec& m, int dimension);

template <int D>
Params<D> make_params(const SceneSpec& spec);

/// The solitary wave of the scene's `wave` section (g from physics.g).
SolitaryWave solitary_wave(const SceneSpec& spec);

/// The state at t = 0: fluid, walls, then the bodies' particles. Completes prm.bodies (which
/// particles each body has, their offsets and the inertia), so call it once per Params.
template <int D>
SimState<D> make_initial_state(const SceneSpec& spec, Params<D>& prm);

template <int D>
Vec<D> to_vec(const Vec3d& v) {
    Vec<D> r;
    for (int d = 0; d < D; ++d) r[d] = v[d];
    return r;
}

}  // namespace isph
