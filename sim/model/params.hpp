#pragma once
// Params<D>: everything the step needs that never changes after load (MuJoCo's mjModel).
// Method names from the scene are resolved to enums here, once.
#include <string>
#include <vector>

#include "sim/core/kernel_quintic.hpp"
#include "sim/core/types.hpp"
#include "sim/model/body_model.hpp"
#include "sim/model/ppe_settings.hpp"
#include "sim/model/wave_paddle.hpp"

namespace isph {

/// How wall (dummy) particles get their pressure.
enum class WallPressure {
    MirrorNeumann,  // pairwise mirror P_w = P_i + dP (projection Neumann condition); walls off the
                    // matrix (Adami, Hu & Adams 2012 style extrapolation; see wall_pressure.hpp)
    PpeUnknowns,    // the paper: dummies are PPE unknowns with the fluid's equation
};

/// Pressure gradient of the correction step.
enum class GradientForm {
    CorrectedDifference,  // kernel-gradient-corrected difference form (Randles & Libersky 1996)
    Symmetric,            // eq. (2.12) as written
};

enum class FreeSurfaceCriterion { DivR, Density };

/// Where eq. (2.3)'s density-invariance term alpha (rho0 - <rho>) / (rho0 dt^2) acts.
enum class DensityInvariance {
    Everywhere,       // the paper
    AwayFromSurface,  // not within 2h of the free surface, where <rho> is cut by the surface
};

/// Which normal a box wall's dummy gives the Neumann term of the mirror rule (wall_pressure.hpp).
enum class BoxNormals {
    NearestFace,  // the dummy's own: the normal of the box face nearest to it
    FluidSide,    // the fluid particle's: from the box's surface point nearest to the fluid
};
// Dirichlet value of a free-surface particle. Zero: P = 0 at the particle (the paper). HalfSpacing:
// a surface particle's centre lies half a spacing inside the surface it stands for, so it holds
// the pressure there, (d0/2) |grad P| with grad P lagged, where it points into the fluid
// (free_surface.hpp surface_pressure()); P = 0 then falls on the fluid's edge. With Zero every
// pressure in still water is rho g d0/2 low. Zero stays in both presets for now: made the
// stabilised default, HalfSpacing failed the solitary-wave and body tests (measured:
// docs/method.md, "Surface pressure").
enum class SurfacePressure { Zero, HalfSpacing };

struct FreeSurfaceParams {
    // the thresholds a scene gets when it gives none (the one place they are written): div r of
    // a full support is 2 in 2D and 3 in 3D; beta of the density criterion under the paper
    // preset, and for a scene that names that criterion without a threshold
    static constexpr Real kDivR2d = 1.6, kDivR3d = 2.4;
    static constexpr Real kDensityPaper = 0.97, kDensityNamed = 0.85;
    static constexpr int kMinNeighbours3d = 16;  // the stabilised preset in 3D (below)

    FreeSurfaceCriterion criterion = FreeSurfaceCriterion::DivR;
    Real threshold = kDivR2d;  // div r, or beta for rho < beta rho0
    // a particle with fewer fluid and body neighbours than this is at the surface whatever the
    // criterion says: both criteria count the walls, and in a 3D corner three walls fill 7/8 of
    // the support (div r up to 2.6 > 2.4), so a drop that lands there is taken for the inside
    // and its PPE row, one fluid neighbour against the walls, gives it a huge pressure. In 2D a
    // corner's walls fill 3/4 (div r <= 1.5 < 1.6) and the criterion finds the drop: 0 there
    // (measured: docs/method.md, "Free surface: min_neighbours")
    int min_neighbours = 0;
};

struct ShiftingParams {
    bool enabled = true;
    Real coefficient = 2.0;   // A in D = A h max|u| dt (Lind et al. 2012)
    Real max_fraction = 0.2;  // |dr| <= max_fraction d0
};

/// The fourth-order velocity filter (velocity_filter.hpp) against the approximate projection's
/// grid-scale surface mode: u <- u - coefficient R(R u) after the correction, on every
/// interval-th step. The mode grows by a fixed factor a step, so eps k every k steps damps as
/// eps every step, at 1/k of the cost. On in the stabilised preset in 2D as 0.4 every 4th step,
/// which leaves the released float's settling as quiet as without the filter, where 0.1 every
/// step delays it. Off in 3D, whose still-water mode at the tank's vertical edges it does not
/// touch (measured: docs/method.md, "Velocity filter"; bench/README.md, "The filter on by
/// default")
struct VelocityFilterParams {
    bool enabled = false;    // the preset decides (scene_builder.cpp, resolve_method)
    Real coefficient = 0.4;  // eps: the fraction of an odd-even mode taken out each time
    int interval = 4;        // applied on every interval-th step (s.step % interval == 0)
};

/// Particle collisions (particle_collision.hpp): pairs closer than distance d0 that approach.
struct CollisionParams {
    bool enabled = true;
    Real distance = 0.7;     // as a multiple of d0
    Real restitution = 0.2;  // e: 0 perfectly inelastic, 1 elastic
    // a fluid particle and a wall dummy collide closer than this (as a multiple of d0): in 3D a
    // particle between four dummies of a wall's face is s / sqrt 2 from each when it reaches
    // their plane (s the dummies' spacing; 0.707 d0 on the lattice), so at 0.7 it slips through
    // the first row untouched and 0.8 stops it in front of the row (docs/method.md, "Particle
    // collisions"). In 2D the gap between two dummies is d0 / 2 from each, and distance covers it
    Real wall_distance = 0.7;
    static constexpr Real kWallDistance3d = 0.8;  // the default in 3D (above)
};

// a sponge layer along an axis (sponge_layer.hpp): damping rate 0 at `start`, `rate` at `end`
// and beyond
struct SpongeLayer {
    Real start = 0;  // [m]
    Real end = 0;    // [m], != start; end < start: the layer lies towards -axis
    Real rate = 0;   // [1/s]
    int axis = 0;    // 0 x, 1 y, 2 z: the coordinate start and end are on
};

/// Where a wall is solid (for the leak check fluid_inside_walls()): a tank is solid outside its
/// inner box below its top, a box inside it (moved by its trajectory if it moves), a slope in its
/// box below its line.
template <int D>
struct WallGeometry {
    enum class Type { Tank, Box, Slope } type = Type::Tank;
    Vec<D> lo = Vec<D>::Zero(), hi = Vec<D>::Zero();
    Real toe_x = 0, angle = 0;  // slope [m], [rad]
    int moving = -1;            // index in Params::moving_walls, or -1
    // a box's faces flush with a tank's wall or bed (bits box_face_bit(axis, side)): no fluid
    // lies beyond them, so no dummy takes their normal
    unsigned closed_faces = 0;
    Real snapped = 0;  // the most a face was moved to put the wall on the d0 lattice [m]
};

/// A dummy-particle wall that follows a prescribed trajectory (the wave paddle, section 3.1): its
/// particles sit at x0 + X(t) e and move with dX/dt e, which the wall rule and the PPE take as
/// the wall's velocity.
template <int D>
struct MovingWall {
    std::int32_t wall_id = -1;     // index in the scene's walls
    std::vector<Index> particles;  // its Kind::Wall particles, in index order
    std::vector<Vec<D>> x0;        // their positions at X = 0 [m]
    Vec<D> direction = Vec<D>::UnitX();
    PaddleTrajectory trajectory;
};

template <int D>
struct Params;

/// How many fluid particles have been taken out since the build (domain.leave "remove"), for a
/// state of n particles: every wall and body particle index of the model (moving_walls, bodies)
/// is that much lower in the state.
template <int D>
Index fluid_removed(const Params<D>& prm, std::size_t n) {
    // a Params not built from a scene (particles_built < 0) has no model indices to shift
    return prm.particles_built < 0 ? 0 : prm.particles_built - static_cast<Index>(n);
}

/// Whether a position lies outside the domain box (check_state, remove_leaving_fluid).
template <int D>
bool outside_domain(const Params<D>& prm, const Vec<D>& x) {
    return (x.array() < prm.domain_min.array()).any() || (x.array() > prm.domain_max.array()).any();
}

template <int D>
struct Params {
    Real d0 = 0;                 // initial particle spacing [m]
    QuinticKernel<D> kernel{0};  // h = h_over_d0 d0
    Real rho0 = 1000;            // [kg/m^3]
    Real nu = 1e-6;              // [m^2/s]
    Vec<D> g = Vec<D>::Zero();   // [m/s^2]
    Real alpha = 0;              // eq. (2.3) relaxation coefficient [-]
    Real volume = 0;             // particle volume d0^D [m^D] (same for every particle)

    WallPressure wall_pressure = WallPressure::MirrorNeumann;
    GradientForm gradient = GradientForm::CorrectedDifference;
    bool laplacian_correction = true;  // consistent Laplacian on truncated support
    // the neighbour list stores each pair's kernel (true) or the loops evaluate it from |r_ij|
    // (NeighbourList::store_kernel; the same bits). In 3D the ~250 pairs a particle made the
    // stored kernel half of a run's memory, so 3D evaluates it, for more time a step; 2D's ~45
    // pairs keep it (bench/README.md, "Memory of the 3D torpedo")
    bool store_pair_kernel = D == 2;
    // amg-pcg frees the PPE matrix while it sets up a hierarchy on the sparsified copy, and
    // assembles it again after (the same bits): the setup is then no longer 3D's peak of memory.
    // In 2D the peak gains little from it and the extra assembly costs time (bench/README.md,
    // "Memory of the 3D torpedo")
    bool free_matrix_during_amg_setup = D == 3;
    // false: a wall's neighbour row leaves out the other walls whenever no stage reads a wall
    // summed over walls (walls_apart() in sim/step/particle_geometry.cpp), which leaves every bit
    // of a run as it was; true keeps them (a test compares the two)
    bool keep_wall_wall_pairs = false;
    // bodies: in the PPE a body particle below the waterline carries the fluid's hydrostatic
    // gradient (gravity rho0/rho_b g, none above the waterline) and the body's own weight is
    // applied in the rigid update; false: the paper's passive solid, whose pressure grows with
    // the body's own density and so drives a flow along its vertical faces (see rigid_body.hpp).
    // The scene's default: each body has its own choice, BodyModel::hydrostatic, which the
    // solver reads (a scene can mix the two models)
    bool hydrostatic_bodies = true;
    // the air cannot pull on the water: where the solve gives P < 0 within 2h of the free
    // surface (flow separating at a corner, the water leaving a falling box) the fluid takes
    // P = 0 instead; without it such a particle, sucked towards its P = 0 neighbours, is shot
    // out of the surface. Deeper in the water a negative pressure is left alone: it is part of
    // the incompressible solution (clamping it everywhere lets the dam break's particles pair
    // up). Off in both presets: near the surface of the dam break it also lets particles pair
    // up, and under the Scott Russell drop the water tears off the bed into a cavity (not
    // physical). An experiment (measured: docs/method.md, "Clamp negative pressure")
    bool clamp_negative_pressure = false;
    // ventilation of a body's open cavity: the air above the water reaches a body's surface
    // wherever the water beside it is within 2h of the free surface, so the water there takes no
    // tension: a fluid particle there with a body particle in its support takes P >= 0. Without
    // it the water under suction clings to an entering body and pulls it down, deeper than the
    // references (measured: docs/validation.md, "Water entry of a free-falling cylinder")
    bool body_ventilation = true;
    // a box wall (a block in the flow, the paddle) seen from a fluid particle: under FluidSide
    // every dummy of the box takes the normal of the box's surface point nearest to the fluid
    // particle, so the particle sees the face in front of it as a plane; under NearestFace the
    // dummies under a neighbouring face (round a convex edge, or the bottom row, whose nearest
    // face is the one on the floor) impose that face's Neumann condition on a particle that
    // is not in front of it
    BoxNormals box_normals = BoxNormals::FluidSide;
    // within 2h of the free surface the summation density is low because the surface cuts the
    // kernel, not because the water expanded: there the term pulls the water together, and in a
    // dam break's collapse that raises the energy (docs/validation.md). A scene's choice for now
    DensityInvariance density_invariance = DensityInvariance::Everywhere;
    FreeSurfaceParams free_surface;
    SurfacePressure surface_pressure = SurfacePressure::Zero;
    ShiftingParams shifting;
    CollisionParams collision;
    VelocityFilterParams velocity_filter;
    PpeParams ppe;

    Real cfl = 0.2;     // dt <= cfl h / max|u|
    Real dt_max = 1.0;  // [s]
    Real dt_fixed = 0;  // > 0: every step is this long, whatever the limits say [s]
    Real dt_floor = 0;  // the stable step below this stops the run (a blow-up) [s]

    Vec<D> domain_min = Vec<D>::Zero(), domain_max = Vec<D>::Zero();  // fluid must stay inside
    // domain.leave "remove": a fluid particle that leaves the domain is taken out of the run
    // (spray over a tank's side), else (the default) it stops the run; a body particle leaving
    // always stops it
    bool remove_leaving_fluid = false;
    // particles the scene was built with: fluid comes first, then walls, then bodies, so after
    // k fluid particles are taken out a wall's or body's particle index is its index in
    // moving_walls / bodies less k (fluid_removed())
    Index particles_built = -1;  // -1: not built by make_initial_state

    std::vector<BodyModel<D>> bodies;         // rigid bodies (section 2.3); empty: no body stage
    std::vector<MovingWall<D>> moving_walls;  // empty: every wall stands still
    std::vector<WallGeometry<D>> walls;       // every wall of the scene, in its order
    std::vector<SpongeLayer> sponges;         // empty: no wave is absorbed
};

}  // namespace isph
