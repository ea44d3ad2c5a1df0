#include "render/plot_layout.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace isph::render::plot_layout_test {
namespace {

// a fixed-pitch stand-in for FreeType: every character is 0.6 em wide
int fake_width(const std::string& s, int px) { return static_cast<int>(s.size() * px * 6 / 10); }

Frame wide_frame() {
    Frame f;
    f.width = 960;
    f.height = 540;
    f.view_min[0] = 0, f.view_min[1] = 0;
    f.view_max[0] = 4, f.view_max[1] = 1;  // 4:1 world box into a ~16:9 area
    f.title = "scene";
    f.time_label = "t = 0.000 s";
    return f;
}

TEST(PlotLayout, KeepsAspectRatioAndCentres) {
    const Frame f = wide_frame();
    const PlotLayout L = plot_layout(f, 960, 540, fake_width);
    EXPECT_NEAR(L.view.width() / L.view.height(), 4.0, 1e-4);
    // width-limited: fills the area horizontally, centred vertically
    EXPECT_NEAR(L.view.x0, L.plot_area.x0, 1e-3);
    EXPECT_NEAR(L.view.x1, L.plot_area.x1, 1e-3);
    EXPECT_NEAR(L.view.y0 - L.plot_area.y0, L.plot_area.y1 - L.view.y1, 1e-3);
    EXPECT_LT(L.view.height(), L.plot_area.height());
}

TEST(PlotLayout, TallWorldIsHeightLimited) {
    Frame f = wide_frame();
    f.view_max[0] = 0.5;  // 1:2 box
    const PlotLayout L = plot_layout(f, 960, 540, fake_width);
    EXPECT_NEAR(L.view.height(), L.plot_area.height(), 1e-3);
    EXPECT_NEAR(L.view.width() / L.view.height(), 0.5, 1e-4);
    EXPECT_NEAR(L.view.x0 - L.plot_area.x0, L.plot_area.x1 - L.view.x1, 1e-3);
}

TEST(PlotLayout, WorldCornersMapToViewCorners) {
    Frame f = wide_frame();
    f.view_min[0] = -1, f.view_min[1] = 2;
    f.view_max[0] = 3, f.view_max[1] = 3;
    const PlotLayout L = plot_layout(f, 960, 540, fake_width);
    const auto lo = L.to_pixel(-1, 2);  // lower-left in the world = bottom-left in the image
    const auto hi = L.to_pixel(3, 3);
    EXPECT_NEAR(lo[0], L.view.x0, 1e-3);
    EXPECT_NEAR(lo[1], L.view.y1, 1e-3);
    EXPECT_NEAR(hi[0], L.view.x1, 1e-3);
    EXPECT_NEAR(hi[1], L.view.y0, 1e-3);
}

TEST(PlotLayout, ColorbarRightOfViewInsideImage) {
    const Frame f = wide_frame();
    const PlotLayout L = plot_layout(f, 960, 540, fake_width);
    ASSERT_TRUE(L.has_colorbar);
    EXPECT_GT(L.colorbar.x0, L.view.x1);
    EXPECT_LE(L.tick_label_x + fake_width("1.0", L.font_px), L.width);
    EXPECT_GT(L.colorbar.height(), 0.8f * L.plot_area.height());
    // ticks for [0, 1]: 0 at the bottom, 1 at the top, rows descending with value
    ASSERT_GE(L.ticks.size(), 2u);
    EXPECT_EQ(L.ticks.front().label, "0.0");
    EXPECT_EQ(L.ticks.back().label, "1.0");
    EXPECT_EQ(L.ticks.back().row, static_cast<int>(L.colorbar.y0));
    EXPECT_EQ(L.ticks.front().row, static_cast<int>(L.colorbar.y1) - L.line_px);
    for (std::size_t i = 1; i < L.ticks.size(); ++i) EXPECT_LT(L.ticks[i].row, L.ticks[i - 1].row);
    // the strip has integer edges, so each row gets exactly one colour
    EXPECT_EQ(L.colorbar.y0, std::floor(L.colorbar.y0));
    EXPECT_EQ(L.colorbar.x1, std::floor(L.colorbar.x1));
}

TEST(PlotLayout, HeaderTextDoesNotOverlap) {
    for (int w : {160, 320, 960}) {
        Frame f = wide_frame();
        f.width = w;
        f.height = w * 9 / 16;
        const PlotLayout L = plot_layout(f, f.width, f.height, fake_width);
        EXPECT_LT(L.time_label_right, L.colorbar_label_x) << w;
        EXPECT_LE(L.colorbar_label_x + fake_width(f.colorbar.label, L.font_px), L.width) << w;
    }
}

TEST(PlotLayout, NoColorbarGivesTheViewMoreRoom) {
    Frame f = wide_frame();
    const PlotLayout with = plot_layout(f, 960, 540, fake_width);
    f.colorbar.show = false;
    const PlotLayout without = plot_layout(f, 960, 540, fake_width);
    EXPECT_FALSE(without.has_colorbar);
    EXPECT_TRUE(without.ticks.empty());
    EXPECT_GT(without.plot_area.x1, with.plot_area.x1);
}

TEST(PlotLayout, DegenerateColourRangeGetsOneMiddleTick) {
    Frame f = wide_frame();
    f.colorbar.vmin = f.colorbar.vmax = 250.0;
    const PlotLayout L = plot_layout(f, 960, 540, fake_width);
    ASSERT_EQ(L.ticks.size(), 1u);
    EXPECT_EQ(L.ticks[0].label, "250");
    EXPECT_NEAR(L.ticks[0].row, 0.5 * (L.colorbar.y0 + L.colorbar.y1), 2.0);
}

TEST(PlotLayout, RejectsEmptyViewBox) {
    Frame f = wide_frame();
    f.view_max[0] = f.view_min[0];
    EXPECT_THROW(plot_layout(f, 960, 540, fake_width), std::invalid_argument);
    f.view_max[0] = NAN;
    EXPECT_THROW(plot_layout(f, 960, 540, fake_width), std::invalid_argument);
}

TEST(PlotLayout, RoundUpEven) {
    EXPECT_EQ(round_up_even(1), 2);
    EXPECT_EQ(round_up_even(160), 160);
    EXPECT_EQ(round_up_even(539), 540);
    EXPECT_THROW(round_up_even(0), std::invalid_argument);
}

}  // namespace
}  // namespace isph::render::plot_layout_test
