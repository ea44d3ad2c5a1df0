#include "free_surface.hpp"

#include "parallel.hpp"

namespace isph {

template <int D>
void detect_free_surface(const Params<D>& prm, const Particles<D>& pa, const NeighbourList<D>& nb,
                         std::span<const Real> rho, std::span<const Real> div_r,
                         std::span<std::uint8_t> surface, std::span<std::uint8_t> near_surface) {
    const Index n = static_cast<Index>(pa.size());
    const FreeSurfaceParams& fs = prm.free_surface;
    for_each_index(n, [&](Index i) {
        if (pa.kind[i] == Kind::Wall) { surface[i] = 0; return; }
        surface[i] = fs.criterion == FreeSurfaceCriterion::DivR
                         ? div_r[i] < fs.threshold
                         : rho[i] < fs.threshold * pa.rho_ref[i];
    });
    const Real band = 2.0 * prm.kernel.h;
    for_each_index(n, [&](Index i) {
        std::uint8_t near = surface[i];
        for (Index k = nb.begin(i); k < nb.end(i) && !near; ++k)
            near = surface[nb.j[k]] && nb.pair[k].r < band;
        near_surface[i] = near;
    });
}

template void detect_free_surface<2>(const Params<2>&, const Particles<2>&, const NeighbourList<2>&,
                                     std::span<const Real>, std::span<const Real>,
                                     std::span<std::uint8_t>, std::span<std::uint8_t>);
template void detect_free_surface<3>(const Params<3>&, const Particles<3>&, const NeighbourList<3>&,
                                     std::span<const Real>, std::span<const Real>,
                                     std::span<std::uint8_t>, std::span<std::uint8_t>);

}  // namespace isph
