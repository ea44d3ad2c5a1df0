#pragma once
// Where everything goes in the image: header text, the letterboxed world view, the colour bar
// and its ticks. Pure geometry in image pixels (x right, y down, origin at the top-left
// corner); the GL renderer and the text overlay both draw from one PlotLayout.
#include <array>
#include <functional>
#include <string>
#include <vector>

#include "frame.hpp"

namespace isph::render {

/// Axis-aligned box in image pixels, x0 <= x1 and y0 <= y1 (y down).
struct PixelBox {
    float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    float width() const { return x1 - x0; }
    float height() const { return y1 - y0; }
};

/// One colour-bar tick: its value, the pixel row of its mark and its label.
struct ColorbarTick {
    double value = 0;
    int row = 0;  // image row of the 1-px-high tick mark
    std::string label;
};

struct PlotLayout {
    int width = 0, height = 0;         // image size [px], both even
    int font_px = 0;                   // text em size [px]
    int margin = 0;                    // outer margin [px]
    int line_px = 1;                   // colour-bar border and tick thickness [px]
    bool has_header = false;           // a text band above the plot (title, time, bar label)
    int header_baseline = 0;           // image row of the header text baseline
    int title_x = 0;                   // left edge of the title [px]
    int time_label_right = 0;          // right edge of the time label [px], clear of the bar label
    PixelBox plot_area;                // space for the world view, left of the colour bar
    PixelBox view;                     // Frame::view_min/max mapped into plot_area, aspect kept;
                                       // a 3D frame: the plot area (to_pixel() is then unused)
    float px_per_m = 1;                // world -> pixel scale [px/m], the same on both axes
    float world_x0 = 0, world_y0 = 0;  // Frame::view_min [m], the view's lower-left corner
    bool has_colorbar = false;
    PixelBox colorbar;         // the gradient strip, integer pixel edges
    int tick_len = 0;          // tick mark length, right of the strip [px]
    int tick_label_x = 0;      // left edge of the tick labels [px]
    int colorbar_label_x = 0;  // left edge of the bar label in the header [px]
    std::vector<ColorbarTick> ticks;

    /// World point [m] -> image pixel coordinates (y flipped: world y up, image y down).
    std::array<float, 2> to_pixel(float x, float y) const {
        return {view.x0 + (x - world_x0) * px_per_m, view.y1 - (y - world_y0) * px_per_m};
    }
};

/// Width in pixels of a string at an em size, supplied by the text renderer.
using TextWidthFn = std::function<int(const std::string& text, int pixel_size)>;

/// Lays out `frame` in an image of width x height pixels (already even). Throws
/// std::invalid_argument if the view box of a 2D frame is empty or not finite.
PlotLayout plot_layout(const Frame& frame, int width, int height, const TextWidthFn& text_width);

/// `n` rounded up to the next even number (H.264 yuv420p needs even sizes); n must be >= 1.
int round_up_even(int n);

}  // namespace isph::render
