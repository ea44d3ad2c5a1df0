// Stages 1 and 2 of the step: the neighbours, the summation density and the free surface.
#include "sim/core/sph_operators.hpp"
#include "sim/state/diagnostics.hpp"
#include "sim/step/reductions.hpp"
#include "sim/step/stages.hpp"
#include "sim/surface/free_surface.hpp"

namespace isph {

namespace {

template <int D>
bool walls_apart(const Params<D>& prm) {
    // Under the mirror rule a wall is no PPE unknown, and the corrected gradient does not read
    // its summation density (the symmetric form of eq. 2.12 does). What reads a wall's row then
    // reads only its fluid and solid neighbours: the near-surface band, the walls' pressure for
    // output, and its density, divergence and surface flag, which no stage reads. Leaving the
    // walls out of each other's rows drops the wall-wall pairs, most of a tank's wall rows.
    return !prm.keep_wall_wall_pairs && prm.wall_pressure == WallPressure::MirrorNeumann &&
           prm.gradient == GradientForm::CorrectedDifference;
}

}  // namespace

template <int D>
Real find_neighbours(const Params<D>& prm, const Particles<D>& pa, StepWorkspace<D>& ws) {
    ws.nbrs.store_kernel = prm.store_pair_kernel;
    ws.wall_flags.clear();
    if (walls_apart(prm))
        for (const Kind k : pa.kind) ws.wall_flags.push_back(k == Kind::Wall);
    build_neighbours<D>(pa.x, prm.kernel, ws.grid, ws.nbrs,
                        ws.ranks ? ws.ranks->rows_needed() : std::span<const std::uint8_t>{},
                        ws.wall_flags);
    return closest_pair<D>(pa, ws.nbrs);
}

template <int D>
Index find_density_and_surface(const Params<D>& prm, const Particles<D>& pa, StepWorkspace<D>& ws) {
    const Index n = static_cast<Index>(pa.size());
    const Real W0 = prm.kernel.W(0);
    auto each = [&]<bool corrected>() {
        for_each_index(n, [&](Index i) {
            const sph::RowGeometry<D> g =
                sph::row_geometry<D, corrected>(i, ws.nbrs, prm.volume, W0);
            // eq. (2.8) in number-density form, rho_i = rho_ref_i sum_j V W_ij: the same for one
            // fluid, and not smeared across a body's surface (Hu & Adams 2006, multiphase SPH)
            ws.rho[i] = pa.rho_ref[i] * g.number_density;
            ws.div_r[i] = g.div_r;
            ws.L[i] = corrected ? sph::gradient_correction<D>(g.B) : Mat<D>::Identity();
        });
    };
    if (prm.gradient == GradientForm::CorrectedDifference)
        each.template operator()<true>();
    else
        each.template operator()<false>();
    detect_free_surface<D>(prm, pa, ws.nbrs, ws.rho, ws.div_r, ws.surface, ws.near_surface);
    if (prm.surface_pressure != SurfacePressure::HalfSpacing) ws.p_surface.clear();
    return count_set(ws.surface);
}

template Real find_neighbours<2>(const Params<2>&, const Particles<2>&, StepWorkspace<2>&);
template Real find_neighbours<3>(const Params<3>&, const Particles<3>&, StepWorkspace<3>&);
template Index find_density_and_surface<2>(const Params<2>&, const Particles<2>&,
                                           StepWorkspace<2>&);
template Index find_density_and_surface<3>(const Params<3>&, const Particles<3>&,
                                           StepWorkspace<3>&);

}  // namespace isph
