// Tests of the 3D view of render/gl_renderer.cpp (render/gl_renderer_3d.cpp): a sphere appears
// where and as large as the perspective formula says, shaded; depth decides what is in front,
// not the drawing order; the clip plane removes the spheres on its + side and cuts meshes open;
// a box seen face-on covers its projected rectangle; tank edges are drawn; the colour bar and
// the text are those of a 2D frame; and the same frame gives the same pixels.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "render/body_mesh.hpp"
#include "render/camera.hpp"
#include "render/colormap.hpp"
#include "render/frame_builder.hpp"
#include "render/gl_renderer.hpp"
#include "render/image_hash.hpp"
#include "render/png_writer.hpp"
#include "test_paths.hpp"

namespace isph::render::gl_renderer_3d_test {
namespace {

constexpr Rgba kWhite{255, 255, 255, 255};
constexpr Rgba kRed{220, 40, 40, 255};
constexpr Rgba kBlue{40, 60, 220, 255};

Rgba pixel(const Image& img, int x, int y) {
    const std::uint8_t* p = img.rgba.data() + (static_cast<std::size_t>(y) * img.width + x) * 4;
    return {p[0], p[1], p[2], p[3]};
}

bool is_background(Rgba c) { return c[0] == 255 && c[1] == 255 && c[2] == 255; }

// the dominant channel of a shaded red / blue sphere
bool reddish(Rgba c) { return c[0] > c[2] + 60; }
bool bluish(Rgba c) { return c[2] > c[0] + 60; }

// 320 x 240, camera on +z looking at the origin, fov 30 degrees
Frame scene_frame() {
    Frame f;
    f.width = 320;
    f.height = 240;
    f.is_3d = true;
    f.camera.eye = {0, 0, 2};
    f.camera.target = {0, 0, 0};
    f.camera.up = {0, 1, 0};
    f.camera.fov_deg = 30;
    f.colorbar.vmin = 0;
    f.colorbar.vmax = 1000;
    f.title = "spheres";
    f.time_label = "t = 0.000 s";
    return f;
}

class GlRenderer3dTest : public ::testing::Test {
   protected:
    static void SetUpTestSuite() { renderer_ = new GlRenderer(320, 240); }
    static void TearDownTestSuite() { delete renderer_; }
    static GlRenderer* renderer_;

    PixelBox area(const Frame& f) { return renderer_->layout(f).plot_area; }
};
GlRenderer* GlRenderer3dTest::renderer_ = nullptr;

TEST_F(GlRenderer3dTest, SphereAtTheTargetIsCentredWithThePerspectiveRadius) {
    Frame f = scene_frame();
    f.spheres.push_back({0, 0, 0, 0.1f, kRed});
    const Image img = renderer_->draw(f);
    write_png(img, testing::output_path("gl_3d_sphere.png"));
    const PixelBox A = area(f);
    // centroid and area of the disc: pixels at least half covered (green < 140: the shaded
    // sphere's green stays below ~95, the background's is 255)
    double n = 0, sx = 0, sy = 0;
    for (int y = static_cast<int>(A.y0); y < static_cast<int>(A.y1); ++y) {
        for (int x = static_cast<int>(A.x0); x < static_cast<int>(A.x1); ++x) {
            if (pixel(img, x, y)[1] >= 140) continue;
            n += 1, sx += x + 0.5, sy += y + 0.5;
        }
    }
    ASSERT_GT(n, 50);
    const double cx = 0.5 * (A.x0 + A.x1), cy = 0.5 * (A.y0 + A.y1);
    EXPECT_NEAR(sx / n, cx, 1.0);
    EXPECT_NEAR(sy / n, cy, 1.0);
    const float r_px = sphere_radius_px(0.1f, 2.0f, 30.0f, A.height());
    ASSERT_GT(r_px, 10.0f);
    // along the centre row: inside to r - 1.5 px, background from r + 1.5 px
    const int row = static_cast<int>(cy);
    for (float s : {-1.0f, 1.0f}) {
        EXPECT_FALSE(is_background(pixel(img, static_cast<int>(cx + s * (r_px - 1.5f)), row)));
        EXPECT_TRUE(is_background(pixel(img, static_cast<int>(cx + s * (r_px + 1.5f)), row)));
        EXPECT_FALSE(is_background(
            pixel(img, static_cast<int>(cx), static_cast<int>(cy + s * (r_px - 1.5f)))));
        EXPECT_TRUE(is_background(
            pixel(img, static_cast<int>(cx), static_cast<int>(cy + s * (r_px + 1.5f)))));
    }
    // the area of the disc, r = sqrt(area / pi), within a pixel of the formula
    EXPECT_NEAR(std::sqrt(n / 3.14159265), r_px, 1.0);
    // lit: the headlight (up-left of the camera) makes the upper-left part brighter than the
    // lower-right; the centre keeps the sphere's hue
    const Rgba ul =
        pixel(img, static_cast<int>(cx - 0.4f * r_px), static_cast<int>(cy - 0.4f * r_px));
    const Rgba lr =
        pixel(img, static_cast<int>(cx + 0.6f * r_px), static_cast<int>(cy + 0.6f * r_px));
    EXPECT_GT(ul[0], lr[0] + 30);
    EXPECT_TRUE(reddish(pixel(img, static_cast<int>(cx), static_cast<int>(cy))));
}

TEST_F(GlRenderer3dTest, NearSphereHidesFarSphereWhateverTheOrder) {
    Frame f = scene_frame();
    f.spheres.push_back({0, 0, 0.5f, 0.1f, kRed});    // near, small
    f.spheres.push_back({0, 0, -0.5f, 0.3f, kBlue});  // far, large: a ring around the red one
    const Image a = renderer_->draw(f);
    std::reverse(f.spheres.begin(), f.spheres.end());
    const Image b = renderer_->draw(f);
    EXPECT_EQ(image_hash(a), image_hash(b)) << "the drawing order changed the picture";
    const PixelBox A = area(f);
    const int cx = static_cast<int>(0.5f * (A.x0 + A.x1)),
              cy = static_cast<int>(0.5f * (A.y0 + A.y1));
    EXPECT_TRUE(reddish(pixel(a, cx, cy)));
    const float r_near = sphere_radius_px(0.1f, 1.5f, 30.0f, A.height());
    const float r_far = sphere_radius_px(0.3f, 2.5f, 30.0f, A.height());
    ASSERT_GT(r_far, r_near + 6);
    const int x_ring = static_cast<int>(cx + 0.5f * (r_near + r_far));
    EXPECT_TRUE(bluish(pixel(a, x_ring, cy)));
}

TEST_F(GlRenderer3dTest, IntersectingSpheresCutEachOtherAlongTheirCircle) {
    // two equal spheres overlapping along x at the same depth: the image is symmetric, so the
    // boundary between the colours is the vertical through the centre
    Frame f = scene_frame();
    f.spheres.push_back({-0.06f, 0, 0, 0.1f, kRed});
    f.spheres.push_back({0.06f, 0, 0, 0.1f, kBlue});
    const Image img = renderer_->draw(f);
    const PixelBox A = area(f);
    const float cx = 0.5f * (A.x0 + A.x1);
    const int cy = static_cast<int>(0.5f * (A.y0 + A.y1));
    EXPECT_TRUE(reddish(pixel(img, static_cast<int>(cx - 4), cy)));
    EXPECT_TRUE(bluish(pixel(img, static_cast<int>(cx + 4), cy)));
}

TEST_F(GlRenderer3dTest, ClipPlaneRemovesTheSpheresOnItsPlusSide) {
    Frame f = scene_frame();
    f.spheres.push_back({-0.3f, 0, 0, 0.1f, kRed});
    f.spheres.push_back({0.3f, 0, 0, 0.1f, kBlue});
    const PixelBox A = area(f);
    const ViewTransform v = view_transform(f.camera, A.width() / A.height(), 0.1f, 10.0f);
    const auto left = to_pixel(v, A, {-0.3f, 0, 0}), right = to_pixel(v, A, {0.3f, 0, 0});
    const Image both = renderer_->draw(f);
    EXPECT_TRUE(reddish(pixel(both, static_cast<int>(left[0]), static_cast<int>(left[1]))));
    EXPECT_TRUE(bluish(pixel(both, static_cast<int>(right[0]), static_cast<int>(right[1]))));
    f.clip = ClipPlane{{0, 0, 0}, {2, 0, 0}};  // +x cut away (the normal need not be unit)
    const Image cut = renderer_->draw(f);
    EXPECT_TRUE(reddish(pixel(cut, static_cast<int>(left[0]), static_cast<int>(left[1]))));
    EXPECT_TRUE(is_background(pixel(cut, static_cast<int>(right[0]), static_cast<int>(right[1]))));
}

TEST_F(GlRenderer3dTest, BoxSeenFaceOnCoversItsProjectedRectangle) {
    Frame f = scene_frame();
    f.camera.eye = {0, 0, 3};
    f.meshes.push_back(box_mesh({0.3f, 0.2f, 0.4f}));
    const Image img = renderer_->draw(f);
    write_png(img, testing::output_path("gl_3d_box.png"));
    const PixelBox A = area(f);
    const ViewTransform v = view_transform(f.camera, A.width() / A.height(), 0.1f, 10.0f);
    // the front face z = 0.4 is the silhouette
    const auto p0 = to_pixel(v, A, {-0.3f, 0.2f, 0.4f}), p1 = to_pixel(v, A, {0.3f, -0.2f, 0.4f});
    ASSERT_GT(p1[0] - p0[0], 30.0f);
    const int ym = static_cast<int>(0.5f * (p0[1] + p1[1])),
              xm = static_cast<int>(0.5f * (p0[0] + p1[0]));
    EXPECT_FALSE(is_background(pixel(img, static_cast<int>(p0[0] + 2), ym)));
    EXPECT_FALSE(is_background(pixel(img, static_cast<int>(p1[0] - 2), ym)));
    EXPECT_FALSE(is_background(pixel(img, xm, static_cast<int>(p0[1] + 2))));
    EXPECT_FALSE(is_background(pixel(img, xm, static_cast<int>(p1[1] - 2))));
    EXPECT_TRUE(is_background(pixel(img, static_cast<int>(p0[0] - 2), ym)));
    EXPECT_TRUE(is_background(pixel(img, static_cast<int>(p1[0] + 2), ym)));
    EXPECT_TRUE(is_background(pixel(img, xm, static_cast<int>(p0[1] - 2))));
    EXPECT_TRUE(is_background(pixel(img, xm, static_cast<int>(p1[1] + 2))));
    // the face is flat and lit by a distant light: its diffuse shade is the same across it, and
    // only the (small) highlight, which follows the view direction, varies
    const Rgba a = pixel(img, static_cast<int>(p0[0] + 4), ym),
               b = pixel(img, static_cast<int>(p1[0] - 4), ym);
    EXPECT_LE(std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2]), 45);

    // cut through its middle (normal towards the camera): the flat cut face at z = 0 shows,
    // smaller than the front face (further away) and in the darker cut colour
    f.clip = ClipPlane{{0, 0, 0}, {0, 0, 1}};
    const Image cut = renderer_->draw(f);
    write_png(cut, testing::output_path("gl_3d_box_cut.png"));
    const Rgba front = pixel(img, xm, ym), section = pixel(cut, xm, ym);
    EXPECT_FALSE(is_background(section));
    EXPECT_LT(section[0], front[0]);
    const auto q0 = to_pixel(v, A, {-0.3f, 0.2f, 0.0f});
    EXPECT_GT(q0[0], p0[0] + 4);
    EXPECT_TRUE(is_background(pixel(cut, static_cast<int>(0.5f * (p0[0] + q0[0]) - 0.5f), ym)));
    EXPECT_FALSE(is_background(pixel(cut, static_cast<int>(q0[0] + 2), ym)));
}

TEST_F(GlRenderer3dTest, CutFaceLiesOnThePlaneAndKeepsTheRestOfTheBody) {
    // seen from above and in front, a box cut through its middle along z: the top face of the
    // kept back half looks as it does uncut, the cut face is at the plane, so that a sphere
    // inside the body behind it is hidden, and the cut half is gone
    Frame f = scene_frame();
    f.camera.eye = {0, 2, 3};
    f.meshes.push_back(box_mesh({0.3f, 0.2f, 0.4f}));
    const PixelBox A = area(f);
    const ViewTransform v = view_transform(f.camera, A.width() / A.height(), 0.1f, 10.0f);
    auto at = [&](const Image& img, const Vec3f& p) {
        const auto q = to_pixel(v, A, p);
        return pixel(img, static_cast<int>(q[0]), static_cast<int>(q[1]));
    };
    const Image whole = renderer_->draw(f);
    f.clip = ClipPlane{{0, 0, 0}, {0, 0, 1}};
    f.spheres.push_back({0, 0, -0.2f, 0.05f, kRed});  // inside the body, behind the cut
    const Image cut = renderer_->draw(f);
    write_png(cut, testing::output_path("gl_3d_box_cut_above.png"));
    EXPECT_EQ(at(cut, {0, 0.2f, -0.2f}), at(whole, {0, 0.2f, -0.2f}));  // the top face
    const Rgba section = at(cut, {0, 0, 0});
    EXPECT_FALSE(is_background(section));
    EXPECT_FALSE(reddish(section)) << "the sphere inside the body shows through the cut";
    EXPECT_LT(section[0], at(whole, {0, 0.2f, -0.2f})[0]);    // darker than the lit top
    EXPECT_TRUE(is_background(at(cut, {0, -0.19f, 0.39f})));  // the front bottom edge: gone
    EXPECT_FALSE(is_background(at(whole, {0, -0.19f, 0.39f})));
}

TEST_F(GlRenderer3dTest, SegmentsAreDrawnWithTheirWidthAndDepthTested) {
    Frame f = scene_frame();
    f.segments.push_back({{-0.5f, 0, 0}, {0.5f, 0, 0}, {20, 20, 20, 255}, 3.0f});
    f.spheres.push_back({0, 0, 0.3f, 0.05f, kRed});  // in front of the line's middle
    const Image img = renderer_->draw(f);
    const PixelBox A = area(f);
    const ViewTransform v = view_transform(f.camera, A.width() / A.height(), 0.1f, 10.0f);
    const auto q = to_pixel(v, A, {0.3f, 0, 0});
    const int x = static_cast<int>(q[0]), y = static_cast<int>(q[1]);
    EXPECT_LT(pixel(img, x, y)[0], 60);                // on the line
    EXPECT_TRUE(is_background(pixel(img, x, y - 4)));  // 3 px wide: clear 4 px off it
    EXPECT_TRUE(is_background(pixel(img, x, y + 4)));
    const auto c = to_pixel(v, A, {0, 0, 0.3f});
    EXPECT_TRUE(reddish(pixel(img, static_cast<int>(c[0]), static_cast<int>(c[1]))));
}

TEST_F(GlRenderer3dTest, ColourBarAndTextAreThoseOfA2dFrame) {
    Frame f3 = scene_frame();
    f3.spheres.push_back({0, 0, 0, 0.1f, kRed});
    Frame f2;
    f2.width = f3.width, f2.height = f3.height;
    f2.colorbar = f3.colorbar;
    f2.title = f3.title;
    f2.time_label = f3.time_label;
    const Image a = renderer_->draw(f3), b = renderer_->draw(f2);
    const PixelBox A = area(f3);
    EXPECT_EQ(renderer_->layout(f2).plot_area.x1, A.x1);
    int differ = 0;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            const bool inside = x >= A.x0 && x < A.x1 && y >= A.y0 && y < A.y1;
            if (!inside) differ += pixel(a, x, y) != pixel(b, x, y);
        }
    EXPECT_EQ(differ, 0);
}

TEST_F(GlRenderer3dTest, SameFrameTwiceSameHash) {
    Frame f = scene_frame();
    for (int k = 0; k < 50; ++k)
        f.spheres.push_back({0.05f * (k % 7) - 0.15f, 0.04f * (k / 7) - 0.14f, 0.01f * k, 0.04f,
                             colormap_rgba("viridis", k / 49.0)});
    f.meshes.push_back(box_mesh({0.1f, 0.1f, 0.1f}));
    f.segments = box_edges({-0.3f, -0.3f, -0.3f}, {0.3f, 0.3f, 0.3f}, kEdgeColor);
    f.clip = ClipPlane{{0, 0, 0.2f}, {0, 0, 1}};
    const std::string h = image_hash(renderer_->draw(f));
    EXPECT_EQ(image_hash(renderer_->draw(f)), h);
    GlRenderer other(320, 240);
    EXPECT_EQ(image_hash(other.draw(f)), h);
}

TEST(GlRenderer3d, TenThousandSpheresDrawFast) {
    GlRenderer r(640, 480);
    Frame f = scene_frame();
    f.width = 640, f.height = 480;
    f.camera.eye = {0.9f, 0.8f, 1.6f};
    for (int i = 0; i < 22; ++i)
        for (int j = 0; j < 22; ++j)
            for (int k = 0; k < 22; ++k)
                f.spheres.push_back({0.02f * i - 0.21f, 0.02f * j - 0.21f, 0.02f * k - 0.21f, 0.01f,
                                     colormap_rgba("viridis", j / 21.0)});
    f.segments = box_edges({-0.22f, -0.22f, -0.22f}, {0.22f, 0.3f, 0.22f}, kEdgeColor);
    Image img = r.draw(f);  // warm-up: shader JIT
    const auto t0 = std::chrono::steady_clock::now();
    img = r.draw(f);
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    write_png(img, testing::output_path("gl_3d_block.png"));
    std::printf("[ timing ] %zu spheres at 640x480 (3x supersampled): %.1f ms\n", f.spheres.size(),
                ms);
    EXPECT_LT(ms, 1500.0);
}

}  // namespace
}  // namespace isph::render::gl_renderer_3d_test
