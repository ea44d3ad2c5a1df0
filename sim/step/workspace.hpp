#pragma once
// StepWorkspace<D>: scratch of one time step, reused between steps to keep allocations; never
// part of the state (everything here is recomputed from SimState, the AMG hierarchy from
// SimState::solver).
#include <algorithm>
#include <cstdint>
#include <span>
#include <vector>

#include "sim/core/neighbour_grid.hpp"
#include "sim/pressure/ppe_solver.hpp"
#include "sim/pressure/pressure_poisson.hpp"
#include "sim/step/rank_coupling.hpp"

namespace isph {

/// After the correction (step 7a of `advance`) the velocity filter works in L, u_star, div_u,
/// shift and collision_du: from there on, each holds the filter's leftovers until its own stage
/// writes it again (collisions and shifting later in the step, the rest in the next step).
template <int D>
struct StepWorkspace {
    CellGrid<D> grid;
    NeighbourList<D> nbrs;
    std::vector<std::uint8_t> wall_flags;    // 1: a wall, when walls are apart (n or 0)
    std::vector<Real> rho;                   // summation density, eq. (2.8) [kg/m^3] (n)
    std::vector<Real> div_r;                 // position divergence [-] (n)
    std::vector<std::uint8_t> surface;       // 1: free-surface particle, P = 0 (n)
    std::vector<std::uint8_t> near_surface;  // 1: a free-surface particle within 2h (n)
    std::vector<Real> p_surface;  // Dirichlet value of each surface particle [Pa] (n or 0)
    std::vector<Mat<D>> L;        // gradient correction B^-1 (n)
    std::vector<Vec<D>> u_star;   // intermediate velocity, eq. (2.15) [m/s] (n)
    std::vector<Real> div_u;      // div u*, eq. (2.13) [1/s] (n)
    PpeSystem ppe;                // eq. (2.3) assembled
    std::vector<Real> p_rows;     // PPE solution in row order (rows)
    // the AMG hierarchy, kept between steps; rebuilt on resume from SimState::solver
    std::shared_ptr<AmgPreconditioner> amg;
    std::vector<std::uint8_t> dry;  // 1: body particle above its waterline (n)
    std::vector<Vec<D>> g_body;     // gravity of each body particle in the predictor (n)
    std::vector<Real>
        waterline_share;  // a body particle's cell below the water's edge, less its wet flag (n)
    std::vector<Vec<D>> shift;         // particle shifting displacement [m] (n)
    std::vector<Vec<D>> collision_du;  // particle collision velocity change [m/s] (n)
    // the other ranks, when the simulation runs over several (sim/decomposed/); null on one
    RankCoupling<D>* ranks = nullptr;

    /// Frees the pair list and the PPE matrix, the step's largest arrays, which the next step
    /// makes again (stages 1 and 3): before a 3D frame, whose renderer would otherwise stand on
    /// top of them.
    void release_pairs_and_matrix() {
        std::fill(nbrs.offset.begin(), nbrs.offset.end(), 0);  // every row empty
        decltype(nbrs.j)().swap(nbrs.j);
        decltype(nbrs.w)().swap(nbrs.w);
        ppe.A.rows = 0;
        ppe.A.row_ptr.assign(1, 0);
        decltype(ppe.A.col)().swap(ppe.A.col);
        decltype(ppe.A.val)().swap(ppe.A.val);
    }

    /// The bodies' dry flags, or none in a scene without bodies (whose arrays stay empty).
    template <class Model>
    std::span<const std::uint8_t> dry_flags(const Model& prm) const {
        return prm.bodies.empty() ? std::span<const std::uint8_t>{}
                                  : std::span<const std::uint8_t>(dry);
    }
};

}  // namespace isph
