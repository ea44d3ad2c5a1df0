#pragma once
// RAII off-screen Mesa context with its own RGBA8 colour buffer and an 8-bit stencil buffer (no
// depth buffer: the 3D view has its own off-screen framebuffer).
// With gl_renderer.cpp and gl_renderer_3d.cpp, osmesa_context.cpp is the only file that includes
// GL headers.
#include <string>
#include <vector>

struct osmesa_context;

namespace isph::render {

class OsmesaContext {
   public:
    /// Creates a compatibility-profile context rendering into a width x height buffer and makes
    /// it current on this thread. Throws std::runtime_error if Mesa refuses.
    OsmesaContext(int width, int height);
    ~OsmesaContext();
    OsmesaContext(const OsmesaContext&) = delete;
    OsmesaContext& operator=(const OsmesaContext&) = delete;

    /// Binds this context and its buffer on the calling thread (cheap; call before drawing).
    void make_current();

    int width() const { return width_; }
    int height() const { return height_; }
    /// GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".
    const std::string& renderer() const { return renderer_; }
    /// GL_VERSION, e.g. "4.5 (Compatibility Profile) Mesa 22.3.6".
    const std::string& version() const { return version_; }

   private:
    osmesa_context* ctx_ = nullptr;
    int width_ = 0, height_ = 0;
    std::vector<unsigned char> buffer_;  // width*height*4, GL's bottom-up row order
    std::string renderer_, version_;
};

}  // namespace isph::render
