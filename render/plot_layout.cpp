#include "plot_layout.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "colorbar.hpp"

namespace isph::render {
namespace {

int iround(double v) { return static_cast<int>(std::lround(v)); }

}  // namespace

int round_up_even(int n) {
    if (n < 1) throw std::invalid_argument("image size must be >= 1, got " + std::to_string(n));
    return n + (n & 1);
}

PlotLayout plot_layout(const Frame& frame, int width, int height, const TextWidthFn& text_width) {
    const float wx = frame.view_max[0] - frame.view_min[0];
    const float wy = frame.view_max[1] - frame.view_min[1];
    if (!frame.is_3d && !(std::isfinite(wx) && std::isfinite(wy) && wx > 0 && wy > 0)) {
        throw std::invalid_argument("Frame view box must have view_max > view_min on both axes");
    }

    PlotLayout L;
    L.width = width;
    L.height = height;
    // text scales with the image height so 540p and 1080p look alike; 9 px is the legible floor
    L.font_px = std::clamp(iround(0.035 * height), 9, 48);
    L.margin = std::max(3, iround(0.5 * L.font_px));
    L.line_px = std::max(1, iround(L.font_px / 18.0));
    const Colorbar& cb = frame.colorbar;
    L.has_colorbar = cb.show;
    L.has_header =
        !frame.title.empty() || !frame.time_label.empty() || (cb.show && !cb.label.empty());
    const int header_h = L.has_header ? iround(1.4 * L.font_px) : 0;
    L.header_baseline = L.margin + iround(0.95 * L.font_px);
    const int top = L.margin + header_h;
    const int bottom = height - L.margin;

    // colour bar column on the right: strip, tick marks, tick labels
    float plot_x1 = static_cast<float>(width - L.margin);
    if (cb.show) {
        const std::vector<double> values = nice_ticks(cb.vmin, cb.vmax, 6);
        const double step = tick_step(values);
        int label_w = 0;
        for (double v : values) {
            L.ticks.push_back({v, 0, format_tick(v, step)});
            label_w = std::max(label_w, text_width(L.ticks.back().label, L.font_px));
        }
        const int bar_w = std::max(8, iround(0.025 * width));
        L.tick_len = std::max(3, bar_w / 3);
        const int gap = std::max(2, L.font_px / 4);
        const int bar_x1 = width - L.margin - label_w - gap - L.tick_len;
        const int bar_y0 = top + L.font_px / 2;  // half a line of room for the top label
        const int bar_y1 = std::max(bar_y0 + 2, bottom - L.font_px / 2);
        L.colorbar = {static_cast<float>(bar_x1 - bar_w), static_cast<float>(bar_y0),
                      static_cast<float>(bar_x1), static_cast<float>(bar_y1)};
        L.tick_label_x = bar_x1 + L.tick_len + gap;
        for (ColorbarTick& t : L.ticks) {
            const double span = cb.vmax - cb.vmin;
            const double f = span == 0.0 ? 0.5 : (t.value - cb.vmin) / span;  // 0 bottom, 1 top
            t.row = std::clamp(iround(bar_y1 - f * (bar_y1 - bar_y0) - 0.5 * L.line_px), bar_y0,
                               bar_y1 - L.line_px);
        }
        plot_x1 = L.colorbar.x0 - 2.0f * L.margin;
    }
    L.plot_area = {static_cast<float>(L.margin), static_cast<float>(top), plot_x1,
                   static_cast<float>(bottom)};

    // header: title at the left, time label ending at the view's right edge or, if the bar
    // label (starting over the strip, kept inside the image) reaches further left, before it
    L.title_x = L.margin;
    L.time_label_right = static_cast<int>(plot_x1);
    if (cb.show && !cb.label.empty()) {
        const int w = text_width(cb.label, L.font_px);
        L.colorbar_label_x =
            std::max(0, std::min(static_cast<int>(L.colorbar.x0), width - L.margin - w));
        L.time_label_right = std::min(L.time_label_right, L.colorbar_label_x - L.margin);
    }

    // 3D: the perspective view fills the plot area (the camera decides what is in it)
    if (frame.is_3d) {
        L.view = L.plot_area;
        return L;
    }

    // letterbox: the largest scale at which the whole world box fits, centred in the area
    const float aw = std::max(1.0f, L.plot_area.width());
    const float ah = std::max(1.0f, L.plot_area.height());
    L.px_per_m = std::min(aw / wx, ah / wy);
    const float vw = wx * L.px_per_m, vh = wy * L.px_per_m;
    const float vx0 = L.plot_area.x0 + 0.5f * (aw - vw);
    const float vy0 = L.plot_area.y0 + 0.5f * (ah - vh);
    L.view = {vx0, vy0, vx0 + vw, vy0 + vh};
    L.world_x0 = frame.view_min[0];
    L.world_y0 = frame.view_min[1];
    return L;
}

}  // namespace isph::render
