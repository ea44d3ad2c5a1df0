#pragma once
// Frame -> Image: GL (OSMesa, off-screen) draws the geometry, then FreeType draws the text on
// the read-back pixels. The Frame is a plain draw list; nothing here knows about SPH.
#include <memory>
#include <string>

#include "frame.hpp"
#include "image.hpp"
#include "plot_layout.hpp"

namespace isph::render {

class OsmesaContext;
class TextOverlay;
class Renderer3d;

/// Off-screen renderer for one image size. Owns its GL context, shader and font, so create it
/// once and call draw() per frame. Not thread-safe; one instance per thread.
class GlRenderer {
   public:
    /// Image size in pixels; odd sizes are rounded up to even (yuv420p video needs even).
    /// Throws std::runtime_error if no GL context or font can be created.
    explicit GlRenderer(int width, int height);
    ~GlRenderer();
    GlRenderer(const GlRenderer&) = delete;
    GlRenderer& operator=(const GlRenderer&) = delete;

    /// Renders `frame` (its width/height rounded up to even must equal this renderer's size,
    /// else std::invalid_argument): rects, then discs, then outlines, then the colour bar,
    /// all clipped to the letterboxed view except the bar; then the text. A 3D frame
    /// (Frame::is_3d) shows instead its meshes, spheres and segments in perspective from its
    /// camera, filling the plot area (supersampled, see gl_renderer_3d.hpp), with the same
    /// colour bar and text. Deterministic: the same frame on the same renderer string gives
    /// the same pixels.
    Image draw(const Frame& frame);

    /// The layout draw() uses for `frame` (for tests and for placing annotations).
    PlotLayout layout(const Frame& frame);

    int width() const { return width_; }
    int height() const { return height_; }
    /// "GL_RENDERER | GL_VERSION", e.g. "llvmpipe (LLVM 15.0.6, 256 bits) | 4.5 (Compatibility
    /// Profile) Mesa 22.3.6": pixel-exact results are only expected for the same string.
    std::string renderer_string() const;

   private:
    void draw_geometry(const Frame& frame, const PlotLayout& layout);
    void draw_text(const Frame& frame, const PlotLayout& layout, Image& image);

    int width_ = 0, height_ = 0;
    std::unique_ptr<OsmesaContext> context_;
    std::unique_ptr<TextOverlay> text_;
    unsigned int program_ = 0;  // GLuint: the one anti-aliasing shader program of the 2D view
    std::unique_ptr<Renderer3d> view3d_;  // the 3D view's shaders, made on the first 3D frame
};

}  // namespace isph::render
