#include "render/gl_renderer.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "render/colormap.hpp"
#include "render/image_hash.hpp"
#include "render/png_writer.hpp"
#include "test_frames.hpp"
#include "test_paths.hpp"

namespace isph::render::gl_renderer_test {
namespace {

Rgba pixel(const Image& img, int x, int y) {
    const std::uint8_t* p = img.rgba.data() + (static_cast<std::size_t>(y) * img.width + x) * 4;
    return {p[0], p[1], p[2], p[3]};
}

Rgba pixel_at(const Image& img, const std::array<float, 2>& px) {
    return pixel(img, static_cast<int>(std::floor(px[0])), static_cast<int>(std::floor(px[1])));
}

int max_diff(Rgba a, Rgba b) {
    int d = 0;
    for (int k = 0; k < 3; ++k) d = std::max(d, std::abs(a[k] - b[k]));
    return d;
}

std::string str(Rgba c) {
    return "(" + std::to_string(c[0]) + "," + std::to_string(c[1]) + "," + std::to_string(c[2]) +
           "," + std::to_string(c[3]) + ")";
}

constexpr Rgba kWhite{255, 255, 255, 255};

class GlRendererTest : public ::testing::Test {
   protected:
    static void SetUpTestSuite() {
        renderer_ = new GlRenderer(160, 96);
        frame_ = testing::basic_frame();
        image_ = new Image(renderer_->draw(frame_));
        write_png(*image_, testing::output_path("gl_renderer_basic.png"));
    }
    static void TearDownTestSuite() {
        delete image_;
        delete renderer_;
    }
    static GlRenderer* renderer_;
    static Frame frame_;
    static Image* image_;
};
GlRenderer* GlRendererTest::renderer_ = nullptr;
Frame GlRendererTest::frame_;
Image* GlRendererTest::image_ = nullptr;

TEST_F(GlRendererTest, SizeAndOpaque) {
    EXPECT_EQ(image_->width, 160);
    EXPECT_EQ(image_->height, 96);
    ASSERT_EQ(image_->rgba.size(), 160u * 96u * 4u);
    for (std::size_t i = 3; i < image_->rgba.size(); i += 4) ASSERT_EQ(image_->rgba[i], 255);
}

TEST_F(GlRendererTest, DiscCentresHaveTheirColour) {
    const PlotLayout L = renderer_->layout(frame_);
    for (const Disc& d : frame_.discs) {
        const Rgba got = pixel_at(*image_, L.to_pixel(d.x, d.y));
        EXPECT_EQ(max_diff(got, d.color), 0) << str(got) << " vs " << str(d.color);
    }
}

TEST_F(GlRendererTest, DiscsAreRoundAndAntialiased) {
    const PlotLayout L = renderer_->layout(frame_);
    const Disc& d = frame_.discs[0];
    const auto c = L.to_pixel(d.x, d.y);
    const float r = d.radius * L.px_per_m;
    ASSERT_GT(r, 4.0f);
    // inside along the axes and the diagonals, background just outside
    for (int k = 0; k < 8; ++k) {
        const float a = 3.14159265f * k / 4;
        const std::array<float, 2> in{c[0] + (r - 1.5f) * std::cos(a),
                                      c[1] + (r - 1.5f) * std::sin(a)};
        const std::array<float, 2> out{c[0] + (r + 1.5f) * std::cos(a),
                                       c[1] + (r + 1.5f) * std::sin(a)};
        EXPECT_EQ(max_diff(pixel_at(*image_, in), d.color), 0) << "direction " << k;
        EXPECT_EQ(max_diff(pixel_at(*image_, out), kWhite), 0) << "direction " << k;
    }
    // the edge ring holds intermediate (blended) values: anti-aliased, not jagged
    int blended = 0;
    for (int k = 0; k < 64; ++k) {
        const float a = 2.0f * 3.14159265f * k / 64;
        const Rgba p = pixel_at(*image_, {c[0] + r * std::cos(a), c[1] + r * std::sin(a)});
        blended += p[1] > d.color[1] + 10 && p[1] < 245;
    }
    EXPECT_GT(blended, 16);
}

TEST_F(GlRendererTest, BackgroundRectAndFill) {
    const PlotLayout L = renderer_->layout(frame_);
    EXPECT_EQ(max_diff(pixel_at(*image_, L.to_pixel(0.15f, 0.8f)), kWhite), 0);  // empty water
    EXPECT_EQ(max_diff(pixel_at(*image_, L.to_pixel(1.0f, 0.05f)), {120, 120, 120, 255}), 0);
    EXPECT_EQ(max_diff(pixel_at(*image_, L.to_pixel(1.5f, 0.82f)), {250, 200, 60, 255}), 0);
    // just outside the triangle's slanted side: not filled
    EXPECT_EQ(max_diff(pixel_at(*image_, L.to_pixel(1.25f, 0.93f)), kWhite), 0);
    // letterbox margin left of the view is background even though the floor rect spans x = 0
    EXPECT_EQ(max_diff(pixel(*image_, 1, static_cast<int>(L.view.y1) - 2), kWhite), 0);
}

TEST_F(GlRendererTest, ColorbarGradientRunsBottomToTop) {
    const PlotLayout L = renderer_->layout(frame_);
    const int x = static_cast<int>(0.5f * (L.colorbar.x0 + L.colorbar.x1));
    const Rgba top = pixel(*image_, x, static_cast<int>(L.colorbar.y0));
    const Rgba bottom = pixel(*image_, x, static_cast<int>(L.colorbar.y1) - 1);
    const Rgb hi = colormap("viridis", 1.0), lo = colormap("viridis", 0.0);
    EXPECT_LE(max_diff(top, {hi.r, hi.g, hi.b, 255}), 8) << str(top);
    EXPECT_LE(max_diff(bottom, {lo.r, lo.g, lo.b, 255}), 8) << str(bottom);
    const int mid_row = static_cast<int>(0.5f * (L.colorbar.y0 + L.colorbar.y1));
    const Rgb mid = colormap("viridis", 0.5);
    EXPECT_LE(max_diff(pixel(*image_, x, mid_row), {mid.r, mid.g, mid.b, 255}), 8);
    // border to the left of the strip is dark ink
    EXPECT_LT(pixel(*image_, static_cast<int>(L.colorbar.x0) - 1, mid_row)[0], 60);
}

TEST_F(GlRendererTest, TextIsDrawn) {
    const PlotLayout L = renderer_->layout(frame_);
    auto dark_pixels = [&](int x0, int x1, int y0, int y1) {
        int n = 0;
        for (int y = y0; y < y1; ++y)
            for (int x = x0; x < x1; ++x) n += pixel(*image_, x, y)[0] < 128;
        return n;
    };
    const int header_top = L.header_baseline - L.font_px;
    EXPECT_GT(dark_pixels(0, 40, header_top, L.header_baseline + 3), 10);  // title
    EXPECT_GT(
        dark_pixels(L.time_label_right - 40, L.time_label_right, header_top, L.header_baseline + 3),
        10);  // time label
    EXPECT_GT(dark_pixels(L.colorbar_label_x, L.width, header_top, L.header_baseline + 3),
              10);  // colour-bar label
    // a gap of background between the time label and the bar label: they do not run together
    EXPECT_EQ(
        dark_pixels(L.time_label_right + 1, L.colorbar_label_x, header_top, L.header_baseline + 3),
        0);
    EXPECT_GT(dark_pixels(L.tick_label_x, L.width, static_cast<int>(L.colorbar.y0),
                          static_cast<int>(L.colorbar.y1)),
              20);  // tick numbers
}

TEST_F(GlRendererTest, SameFrameTwiceSameHash) {
    const std::string h = image_hash(*image_);
    EXPECT_EQ(image_hash(renderer_->draw(frame_)), h);
    GlRenderer other(160, 96);  // a second context renders the same pixels too
    EXPECT_EQ(image_hash(other.draw(frame_)), h);
}

TEST_F(GlRendererTest, RendererStringNamesMesa) {
    EXPECT_NE(renderer_->renderer_string().find("Mesa"), std::string::npos)
        << renderer_->renderer_string();
}

TEST(GlRenderer, OddSizesRoundUpToEven) {
    GlRenderer r(161, 97);
    EXPECT_EQ(r.width(), 162);
    EXPECT_EQ(r.height(), 98);
    Frame f = testing::basic_frame();
    f.width = 161;
    f.height = 97;
    const Image img = r.draw(f);
    EXPECT_EQ(img.width, 162);
    EXPECT_EQ(img.height, 98);
}

TEST(GlRenderer, RejectsMismatchedFrameAndUnknownColormap) {
    GlRenderer r(160, 96);
    Frame f = testing::basic_frame();
    f.width = 320;
    EXPECT_THROW(r.draw(f), std::invalid_argument);
    f = testing::basic_frame();
    f.colorbar.colormap = "hot";
    EXPECT_THROW(r.draw(f), std::invalid_argument);
}

TEST(GlRenderer, DarkBackgroundGetsLightText) {
    GlRenderer r(160, 96);
    Frame f = testing::basic_frame();
    f.background = {0, 0, 0, 255};
    const Image img = r.draw(f);
    const PlotLayout L = r.layout(f);
    int light = 0;
    for (int y = L.header_baseline - L.font_px; y < L.header_baseline + 2; ++y)
        for (int x = 0; x < 40; ++x) light += pixel(img, x, y)[0] > 128;
    EXPECT_GT(light, 10);
}

TEST(GlRenderer, TwentyThousandDiscsDrawFast) {
    GlRenderer r(960, 540);
    const Frame f = testing::particle_block_frame();
    ASSERT_EQ(f.discs.size(), 20000u);
    Image img = r.draw(f);  // warm-up: shader JIT, buffers
    write_png(img, testing::output_path("gl_renderer_20k.png"));
    std::vector<double> ms;
    for (int k = 0; k < 5; ++k) {
        const auto t0 = std::chrono::steady_clock::now();
        img = r.draw(f);
        ms.push_back(
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                .count());
    }
    std::sort(ms.begin(), ms.end());
    std::printf("[ timing ] 20000 discs at 960x540: median %.1f ms (min %.1f, max %.1f)\n", ms[2],
                ms[0], ms[4]);
    // generous bound for a shared 2-core machine; the target is well under 100 ms
    EXPECT_LT(ms[2], 250.0);
    // a particle centre inside the block has that particle's colour
    const PlotLayout L = r.layout(f);
    const Disc& d = f.discs[50 * 200 + 100];
    EXPECT_LE(max_diff(pixel_at(img, L.to_pixel(d.x, d.y)), d.color), 1);
}

}  // namespace
}  // namespace isph::render::gl_renderer_test
