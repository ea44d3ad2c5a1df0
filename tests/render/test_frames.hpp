#pragma once
// Synthetic frames shared by the renderer tests (no simulation involved).
#include <cmath>

#include "render/colormap.hpp"
#include "render/frame.hpp"

namespace isph::render::testing {

/// 160x96: a floor rect, three discs, a filled triangle outline, a colour bar and text.
/// Do not change it without regenerating tests/golden/render_basic.json.
inline Frame basic_frame() {
    Frame f;
    f.width = 160;
    f.height = 96;
    f.view_min[0] = 0.0f, f.view_min[1] = 0.0f;
    f.view_max[0] = 2.0f, f.view_max[1] = 1.0f;
    f.background = {255, 255, 255, 255};
    f.rects.push_back({0.0f, 0.0f, 2.0f, 0.1f, {120, 120, 120, 255}});
    f.discs.push_back({0.5f, 0.5f, 0.12f, {220, 30, 30, 255}});
    f.discs.push_back({1.0f, 0.6f, 0.10f, {30, 180, 40, 255}});
    f.discs.push_back({1.5f, 0.4f, 0.12f, {30, 60, 220, 255}});
    Polyline tri;
    tri.points = {{1.2f, 0.75f}, {1.8f, 0.75f}, {1.5f, 0.95f}};
    tri.fill = {250, 200, 60, 255};
    tri.width_px = 1.5f;
    f.outlines.push_back(tri);
    f.colorbar.colormap = "viridis";
    f.colorbar.vmin = 0.0;
    f.colorbar.vmax = 1000.0;
    f.colorbar.label = "p [Pa]";
    f.title = "basic";
    f.time_label = "t = 0.250 s";
    return f;
}

/// A 960x540 frame with a 200 x 100 block of particles (20,000 discs, r = 2 px or so)
/// coloured along the colour map, like a dam-break snapshot.
inline Frame particle_block_frame() {
    Frame f;
    f.width = 960;
    f.height = 540;
    f.view_min[0] = -0.05f, f.view_min[1] = -0.05f;
    f.view_max[0] = 4.05f, f.view_max[1] = 2.05f;
    f.rects.push_back({-0.05f, -0.05f, 4.05f, 0.0f, {90, 90, 90, 255}});
    f.rects.push_back({-0.05f, -0.05f, 0.0f, 2.05f, {90, 90, 90, 255}});
    const float dx = 0.02f;
    for (int j = 0; j < 100; ++j) {
        for (int i = 0; i < 200; ++i) {
            const float x = (i + 0.5f) * dx, y = (j + 0.5f) * dx;
            const double p = 1.0 - (y / 2.0) + 0.05 * std::sin(7.0 * x);
            f.discs.push_back({x, y, 0.5f * dx, colormap_rgba("viridis", p)});
        }
    }
    Polyline body;
    for (int k = 0; k < 48; ++k) {
        const float a = 2.0f * 3.14159265f * k / 48;
        body.points.push_back({3.0f + 0.3f * std::cos(a), 1.5f + 0.3f * std::sin(a)});
    }
    body.fill = {200, 200, 200, 160};
    f.outlines.push_back(body);
    f.colorbar.vmin = 0.0;
    f.colorbar.vmax = 19620.0;
    f.title = "particle block";
    f.time_label = "t = 1.250 s";
    return f;
}

}  // namespace isph::render::testing
