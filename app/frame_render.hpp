#pragma once
// The frame of each output: the state drawn (render/frame_builder.hpp, render/gl_renderer.hpp)
// once, for the sinks that take the image (PNG, video) and for --print-hash. Keeps what the
// frames share over a run: the colour range, fixed on the first frame with a non-flat field
// so that one colour means one value in every frame, and the hash of every frame.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/output_density.hpp"
#include "render/frame_builder.hpp"
#include "render/image.hpp"
#include "render/plot_layout.hpp"
#include "sim/model/params.hpp"
#include "sim/scene/scene_spec.hpp"
#include "sim/state/sim_state.hpp"

namespace isph {

namespace render {
class GlRenderer;
}

template <int D>
class FrameRender {
   public:
    /// Makes the GL renderer of the scene's frame size when `enabled` (throws if it cannot);
    /// disabled, draw() renders nothing and settings() are the defaults.
    FrameRender(const SceneSpec& spec, bool enabled);
    ~FrameRender();

    bool enabled() const { return enabled_; }
    /// The renderer's image size [px] (the scene's rounded up to even); enabled only.
    int width() const;
    int height() const;

    /// The frame of the current state, kept until the next draw(); null when disabled.
    const render::Image* draw(const Params<D>& prm, const SimState<D>& s,
                              OutputDensity<D>& density);

    const render::FrameSettings& settings() const { return settings_; }
    const std::optional<render::PressureRange>& color_range() const { return range_; }
    /// Where the world view is in a frame [px], once a frame is drawn.
    const std::optional<render::PixelBox>& plot_area() const { return plot_area_; }
    /// image_hash() of every output's frame, and of the last one (empty if none).
    const std::vector<std::string>& frame_hashes() const { return hashes_; }
    const std::string& final_hash() const { return final_hash_; }
    /// "GL_RENDERER | GL_VERSION"; empty when disabled.
    std::string renderer_string() const;

    /// A resumed run: the colour range and the frame hashes its checkpoint kept.
    void resume(std::optional<render::PressureRange> range, std::vector<std::string> hashes);

   private:
    const SceneSpec& spec_;
    render::FrameSettings settings_;
    bool enabled_ = false;
    int width_ = 0, height_ = 0;
    std::string renderer_string_;
    // in 3D made for each frame and let go after it (FrameRender's constructor says why)
    std::unique_ptr<render::GlRenderer> renderer_;
    std::optional<render::PressureRange> range_;
    std::optional<render::PixelBox> plot_area_;
    std::vector<std::string> hashes_;
    std::string final_hash_;
    render::Image image_;
};

}  // namespace isph
