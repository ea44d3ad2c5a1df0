#pragma once
// The 3D half of GlRenderer (internal to it): a Frame's spheres, meshes and segments drawn in
// perspective with a depth buffer into the plot area. The view is drawn supersampled into an
// off-screen framebuffer and box-filtered down, so that sphere silhouettes, where spheres cut
// each other and the mesh edges are all anti-aliased. With gl_renderer.cpp and
// osmesa_context.cpp, gl_renderer_3d.cpp is the third file with GL calls (split off to keep
// gl_renderer.cpp short; nothing outside GlRenderer uses it).
#include "frame.hpp"
#include "plot_layout.hpp"

namespace isph::render {

/// Supersampling factor of the 3D view for an image size: 3, or less where 3x would make the
/// off-screen buffer wider or taller than 4096 px (2 for 1080p).
int supersampling(int width, int height);

class Renderer3d {
   public:
    /// Compiles the shaders; the GL context must be current. Throws std::runtime_error.
    Renderer3d();
    ~Renderer3d();
    Renderer3d(const Renderer3d&) = delete;
    Renderer3d& operator=(const Renderer3d&) = delete;

    /// Draws frame's 3D content into `area` (image pixels, integer edges) of the current
    /// context's default framebuffer, an image of width x height, over frame.background.
    /// Leaves framebuffer 0 bound, the viewport full, depth test and blending off, program 0.
    void draw(const Frame& frame, const PixelBox& area, int width, int height);

   private:
    void ensure_target(int w, int h);

    unsigned sphere_program_ = 0, mesh_program_ = 0, line_program_ = 0, resolve_program_ = 0;
    unsigned fbo_ = 0, color_ = 0, depth_ = 0;  // supersampled colour texture, depth-stencil
    int target_w_ = 0, target_h_ = 0;
};

}  // namespace isph::render
