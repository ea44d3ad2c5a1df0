#pragma once
// Frame: a plain draw list (like MuJoCo's mjvScene). build_frame() fills it from the simulation;
// the GL renderer draws it. Nothing here knows about SPH.
#include <array>
#include <string>
#include <vector>

namespace isph::render {

using Rgba = std::array<unsigned char, 4>;

/// Anti-aliased filled disc in world coordinates [m].
struct Disc {
    float x, y;    // centre [m]
    float radius;  // [m]
    Rgba color;
};

/// Polyline in world coordinates; closed outlines may carry a light fill.
struct Polyline {
    std::vector<std::array<float, 2>> points;  // [m]
    bool closed = true;
    Rgba line{40, 40, 40, 255};
    Rgba fill{0, 0, 0, 0};      // alpha 0: no fill
    float width_px = 2.0f;
};

/// Axis-aligned filled rectangle in world coordinates (walls).
struct Rect {
    float x0, y0, x1, y1;  // [m]
    Rgba color;
};

struct Colorbar {
    bool show = true;
    std::string colormap = "viridis";  // viridis | cividis | jet
    double vmin = 0.0, vmax = 1.0;
    std::string label = "p [Pa]";
};

struct Frame {
    int width = 800, height = 450;   // pixels (the renderer makes both even for video)
    float view_min[2] = {0, 0};      // world box shown [m] (orthographic)
    float view_max[2] = {1, 1};
    Rgba background{255, 255, 255, 255};
    std::vector<Rect> rects;         // drawn first
    std::vector<Disc> discs;         // then particles
    std::vector<Polyline> outlines;  // then outlines
    Colorbar colorbar;               // at the right side
    std::string title;               // top-left text, e.g. the scene name
    std::string time_label;          // e.g. "t = 0.250 s"
};

}  // namespace isph::render
