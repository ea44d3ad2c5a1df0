// Tests of render/camera.cpp: the perspective transform follows GL's conventions, the sphere
// radius formula matches a direct projection, bad cameras are refused, and the default camera
// sees every corner of its box.
#include "render/camera.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace isph::render::camera_test {
namespace {

const PixelBox kBox{10, 20, 410, 320};  // 400 x 300 px

Camera axis_camera() {
    Camera c;
    c.eye = {0, 0, 2};
    c.target = {0, 0, 0};
    c.up = {0, 1, 0};
    c.fov_deg = 30;
    return c;
}

TEST(Camera, TargetProjectsToTheCentreAndAxesPointTheRightWay) {
    const ViewTransform v = view_transform(axis_camera(), 400.0f / 300.0f, 0.1f, 10.0f);
    const auto c = to_pixel(v, kBox, {0, 0, 0});
    EXPECT_NEAR(c[0], 210.0f, 1e-3);
    EXPECT_NEAR(c[1], 170.0f, 1e-3);
    EXPECT_GT(to_pixel(v, kBox, {0.1f, 0, 0})[0], c[0]);  // +x to the right
    EXPECT_LT(to_pixel(v, kBox, {0, 0.1f, 0})[1], c[1]);  // +y up (image rows run down)
    EXPECT_NEAR(v.depth({0, 0, 0}), 2.0f, 1e-6);
    // depth: near plane -> -1, far plane -> +1
    EXPECT_NEAR(to_pixel(v, kBox, {0, 0, 1.9f})[2], -1.0f, 1e-4);
    EXPECT_NEAR(to_pixel(v, kBox, {0, 0, -8.0f})[2], 1.0f, 1e-4);
}

TEST(Camera, FieldOfViewSpansThePlotHeight) {
    const ViewTransform v = view_transform(axis_camera(), 400.0f / 300.0f, 0.1f, 10.0f);
    // a point at the top edge of the view cone, 2 m away: y = 2 tan(15 deg)
    const float y = 2.0f * std::tan(15.0f * 3.14159265f / 180.0f);
    EXPECT_NEAR(to_pixel(v, kBox, {0, y, 0})[1], kBox.y0, 1e-2);
    EXPECT_NEAR(to_pixel(v, kBox, {y * 400.0f / 300.0f, 0, 0})[0], kBox.x1, 1e-2);
}

TEST(Camera, SphereRadiusFormulaMatchesTheTangentRay) {
    // the tangent ray from the eye to a sphere of radius r at distance d makes angle asin(r/d)
    const float r = 0.1f, d = 2.0f, h = 300.0f;
    const double a = std::asin(r / d);
    const double expected = 0.5 * h * std::tan(a) / std::tan(15.0 * 3.14159265358979 / 180.0);
    EXPECT_NEAR(sphere_radius_px(r, d, 30.0f, h), expected, 1e-3);
    EXPECT_NEAR(sphere_radius_px(r, d, 30.0f, h),
                0.5 * h * (r / d) / std::tan(15.0 * 3.14159265358979 / 180.0), 0.05);
}

TEST(Camera, BadCamerasAreRefused) {
    Camera c = axis_camera();
    c.target = c.eye;
    EXPECT_THROW(view_transform(c, 1.0f, 0.1f, 10.0f), std::invalid_argument);
    c = axis_camera();
    c.up = {0, 0, 1};  // along the view direction
    EXPECT_THROW(view_transform(c, 1.0f, 0.1f, 10.0f), std::invalid_argument);
    c.up = {0, 0, 0};
    EXPECT_THROW(view_transform(c, 1.0f, 0.1f, 10.0f), std::invalid_argument);
    c = axis_camera();
    c.fov_deg = 180;
    EXPECT_THROW(view_transform(c, 1.0f, 0.1f, 10.0f), std::invalid_argument);
    EXPECT_THROW(view_transform(axis_camera(), 1.0f, 1.0f, 0.5f), std::invalid_argument);
}

TEST(Camera, FittedCameraSeesEveryCornerObliquelyFromTheFrontRightAbove) {
    const Vec3f lo{0, 0, 0}, hi{4, 1, 0.5f};  // a long, shallow tank
    const float aspect = 1.6f;
    const Camera cam = fit_camera(lo, hi, {0, 1, 0}, 30.0f, aspect);
    EXPECT_NEAR(cam.target[0], 2.0f, 1e-5);
    EXPECT_NEAR(cam.target[1], 0.5f, 1e-5);
    EXPECT_NEAR(cam.target[2], 0.25f, 1e-5);
    const Vec3f d = cam.eye - cam.target;
    EXPECT_GT(d[0], 0);  // to the right
    EXPECT_GT(d[1], 0);  // above
    EXPECT_GT(d[2], 0);  // in front
    EXPECT_NEAR(std::asin(d[1] / norm(d)) * 180.0 / 3.14159265, 25.0, 1e-3);
    const ViewTransform v = view_transform(cam, aspect, 0.01f, 100.0f);
    const PixelBox box{0, 0, 160, 100};
    float x0 = 1e9f, x1 = -1e9f, y0 = 1e9f, y1 = -1e9f;
    for (int k = 0; k < 8; ++k) {
        const Vec3f p{k & 1 ? hi[0] : lo[0], k & 2 ? hi[1] : lo[1], k & 4 ? hi[2] : lo[2]};
        const auto px = to_pixel(v, box, p);
        x0 = std::min(x0, px[0]), x1 = std::max(x1, px[0]);
        y0 = std::min(y0, px[1]), y1 = std::max(y1, px[1]);
    }
    EXPECT_GE(x0, 0.0f);
    EXPECT_LE(x1, 160.0f);
    EXPECT_GE(y0, 0.0f);
    EXPECT_LE(y1, 100.0f);
    // and it is tight: the box fills the width (its long side) up to the margin
    EXPECT_GT(x1 - x0, 0.8f * 160.0f);
}

}  // namespace
}  // namespace isph::render::camera_test
