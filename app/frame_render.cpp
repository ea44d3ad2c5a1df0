#include "frame_render.hpp"

#include <array>
#include <utility>

#include "render/gl_renderer.hpp"
#include "render/image_hash.hpp"
#include "sim/bodies/rigid_body.hpp"

namespace isph {

namespace {

// each moving wall's box where its trajectory has taken it (wall geometry only)
template <int D>
render::WallBoxes moving_wall_boxes(const SceneSpec& spec, const Params<D>& prm,
                                    const SimState<D>& s) {
    render::WallBoxes out;
    if (spec.render.walls != "geometry") return out;
    for (const MovingWall<D>& w : prm.moving_walls) {
        const Vec<D> shift = w.trajectory.displacement(s.time) * w.direction;
        const BoxSpec& b = spec.walls[static_cast<std::size_t>(w.wall_id)].box;
        render::WallBox box;
        for (int k = 0; k < D; ++k) {
            box.lo[k] = static_cast<float>(b.min[k] + shift[k]);
            box.hi[k] = static_cast<float>(b.max[k] + shift[k]);
        }
        out.push_back(box);
    }
    return out;
}

// each body's box at its current pose, in x-y (2D; a 3D frame draws the bodies' meshes)
template <int D>
render::BodyOutlines body_outlines(const Params<D>& prm, const SimState<D>& s) {
    render::BodyOutlines out;
    if (D != 2) return out;
    for (std::size_t b = 0; b < prm.bodies.size(); ++b) {
        std::vector<std::array<float, 2>> poly;
        for (const Vec<D>& c : body_corners<D>(prm.bodies[b], s.bodies[b]))
            poly.push_back({static_cast<float>(c[0]), static_cast<float>(c[1])});
        out.push_back(std::move(poly));
    }
    return out;
}

}  // namespace

// In 3D the GL context (llvmpipe's own memory and the view's supersampled target, about 100 MB
// at 1280 x 720) is made for each frame and let go after it: between frames the step's pairs and
// PPE matrix take its place on the heap, instead of standing on top of it (bench/README.md,
// "Memory of the 3D torpedo"). 2D keeps one context: its frames are cheap and many.
template <int D>
FrameRender<D>::FrameRender(const SceneSpec& spec, bool enabled) : spec_(spec) {
    if (!enabled) return;
    settings_ = render::frame_settings(spec);
    renderer_ = std::make_unique<render::GlRenderer>(settings_.width, settings_.height);
    enabled_ = true;
    width_ = renderer_->width();
    height_ = renderer_->height();
    renderer_string_ = renderer_->renderer_string();
}

template <int D>
FrameRender<D>::~FrameRender() = default;

template <int D>
int FrameRender<D>::width() const {
    return width_;
}

template <int D>
int FrameRender<D>::height() const {
    return height_;
}

template <int D>
std::string FrameRender<D>::renderer_string() const {
    return renderer_string_;
}

template <int D>
const render::Image* FrameRender<D>::draw(const Params<D>& prm, const SimState<D>& s,
                                          OutputDensity<D>& density) {
    if (!enabled_) return nullptr;
    if (!renderer_)
        renderer_ = std::make_unique<render::GlRenderer>(settings_.width, settings_.height);
    std::span<const Real> rho;
    if (settings_.color_by == render::ColorBy::Density) rho = density.get(s.particles);
    // fixed on the first frame with a non-flat field, so colours compare across frames
    if (!range_ || range_->fallback)
        range_ = render::run_color_range<D>(spec_.render, s.particles, rho,
                                            static_cast<int>(prm.bodies.size()));
    const render::Frame frame =
        render::build_frame<D>(settings_, s, *range_, body_outlines(prm, s), rho,
                               moving_wall_boxes(spec_, prm, s), prm.bodies);
    image_ = renderer_->draw(frame);
    // once the colour range is fixed (its tick labels set the colour bar's width)
    if (!plot_area_ || !range_->fallback) plot_area_ = renderer_->layout(frame).plot_area;
    final_hash_ = render::image_hash(image_);
    hashes_.push_back(final_hash_);
    if constexpr (D == 3) renderer_.reset();
    return &image_;
}

template <int D>
void FrameRender<D>::resume(std::optional<render::PressureRange> range,
                            std::vector<std::string> hashes) {
    range_ = range;
    hashes_ = std::move(hashes);
    if (!hashes_.empty()) final_hash_ = hashes_.back();
}

template class FrameRender<2>;
template class FrameRender<3>;

}  // namespace isph
