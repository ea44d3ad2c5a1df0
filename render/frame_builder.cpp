#include "frame_builder.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <vector>

#include "colormap.hpp"

namespace isph::render {

FrameSettings frame_settings(const SceneSpec& spec) {
    FrameSettings f;
    f.title = spec.name;
    f.width = spec.render.width;
    f.height = spec.render.height;
    f.colormap = spec.render.colormap;
    const BoxSpec& view = spec.render.has_view ? spec.render.view : spec.domain;
    for (int d = 0; d < 2; ++d) {
        f.view_min[d] = static_cast<float>(view.min[d]);
        f.view_max[d] = static_cast<float>(view.max[d]);
    }
    f.particle_radius = static_cast<float>(0.5 * 1.05 * spec.d0);
    return f;
}

template <int D>
PressureRange auto_pressure_range(const Particles<D>& pa) {
    std::vector<double> p;
    for (std::size_t i = 0; i < pa.size(); ++i)
        if (pa.kind[i] == Kind::Fluid && std::isfinite(pa.p[i])) p.push_back(pa.p[i]);
    PressureRange r{0.0, 1.0};
    if (p.empty()) return r;
    // nearest rank: the smallest value with at least 99% of the samples at or below it
    const std::size_t k = static_cast<std::size_t>(std::ceil(0.99 * p.size())) - 1;
    std::nth_element(p.begin(), p.begin() + static_cast<std::ptrdiff_t>(k), p.end());
    if (p[k] > 0) r.vmax = p[k];
    return r;
}

template <int D>
PressureRange run_pressure_range(const RenderSpec& spec, const Particles<D>& pa) {
    if (!spec.auto_range) return {spec.vmin, spec.vmax};
    return auto_pressure_range(pa);
}

std::string time_label(double t) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "t = %.3f s", t);
    return buf;
}

template <int D>
Frame build_frame(const FrameSettings& settings, const SimState<D>& s, const PressureRange& range,
                  const BodyOutlines& bodies) {
    const Particles<D>& pa = s.particles;
    Frame f;
    f.width = settings.width;
    f.height = settings.height;
    f.view_min[0] = settings.view_min[0], f.view_min[1] = settings.view_min[1];
    f.view_max[0] = settings.view_max[0], f.view_max[1] = settings.view_max[1];
    f.title = settings.title;
    f.time_label = time_label(s.time);
    f.colorbar.colormap = settings.colormap;
    f.colorbar.vmin = range.vmin;
    f.colorbar.vmax = range.vmax;
    f.colorbar.label = "p [Pa]";

    // draw order: walls, then everything else (in 3D back to front along z, nearest last)
    std::vector<Index> order(pa.size());
    std::iota(order.begin(), order.end(), Index{0});
    std::stable_sort(order.begin(), order.end(), [&](Index a, Index b) {
        const bool wa = pa.kind[a] == Kind::Wall, wb = pa.kind[b] == Kind::Wall;
        if (wa != wb) return wa;
        if constexpr (D == 3) return pa.x[a][2] < pa.x[b][2];
        return false;
    });

    const double span = range.vmax - range.vmin;
    const float r = settings.particle_radius;
    f.discs.reserve(pa.size());
    const bool outlines = D == 2 && !bodies.empty();
    for (Index i : order) {
        if (outlines && pa.kind[i] == Kind::Solid) continue;  // drawn from the geometry below
        Rgba c = kWallColor;
        if (pa.kind[i] == Kind::Solid) c = kSolidColor;
        if (pa.kind[i] == Kind::Fluid)
            c = colormap_rgba(settings.colormap, span > 0 ? (pa.p[i] - range.vmin) / span : 0.0);
        f.discs.push_back({static_cast<float>(pa.x[i][0]), static_cast<float>(pa.x[i][1]), r, c});
    }
    if (outlines) {
        for (const auto& poly : bodies) {
            Polyline pl;
            pl.points = poly;
            pl.closed = true;
            pl.line = kBodyLine;
            pl.fill = kBodyFill;
            pl.width_px = 2.0f;
            f.outlines.push_back(std::move(pl));
        }
    }
    return f;
}

template PressureRange auto_pressure_range<2>(const Particles<2>&);
template PressureRange auto_pressure_range<3>(const Particles<3>&);
template PressureRange run_pressure_range<2>(const RenderSpec&, const Particles<2>&);
template PressureRange run_pressure_range<3>(const RenderSpec&, const Particles<3>&);
template Frame build_frame<2>(const FrameSettings&, const SimState<2>&, const PressureRange&,
                              const BodyOutlines&);
template Frame build_frame<3>(const FrameSettings&, const SimState<3>&, const PressureRange&,
                              const BodyOutlines&);

}  // namespace isph::render
