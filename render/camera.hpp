#pragma once
// Perspective camera maths of the 3D view, shared by the GL renderer, the frame builder (the
// default camera) and the tests: a Camera's world -> clip transform and where a point lands in
// the plot area. Pure, no GL; OpenGL's conventions (right-handed, camera looking along -z,
// column-major matrices, NDC depth in [-1, 1]).
#include <array>
#include <cmath>

#include "frame.hpp"
#include "plot_layout.hpp"

namespace isph::render {

inline Vec3f operator-(const Vec3f& a, const Vec3f& b) {
    return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
inline Vec3f operator+(const Vec3f& a, const Vec3f& b) {
    return {a[0] + b[0], a[1] + b[1], a[2] + b[2]};
}
inline Vec3f operator*(float s, const Vec3f& a) { return {s * a[0], s * a[1], s * a[2]}; }
inline float dot(const Vec3f& a, const Vec3f& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline Vec3f cross(const Vec3f& a, const Vec3f& b) {
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
inline float norm(const Vec3f& a) { return std::sqrt(dot(a, a)); }

/// A camera's world -> clip transform for a viewport of aspect width / height.
struct ViewTransform {
    Vec3f eye{};                    // [m]
    Vec3f right{}, up{}, back{};    // orthonormal camera axes; back points from target to eye
    float tan_half_fov = 1;         // tan(fov / 2), vertical
    float aspect = 1;               // viewport width / height
    float near = 0.01f, far = 100;  // depth range along the view axis [m]
    std::array<float, 16> clip_from_world{};  // projection * view, column-major (GL)

    /// Distance of p in front of the camera along its axis [m] (negative: behind it).
    float depth(const Vec3f& p) const { return -dot(p - eye, back); }
    /// Clip coordinates (x, y, z, w) of a world point.
    std::array<float, 4> clip(const Vec3f& p) const;
};

/// Throws std::invalid_argument if eye == target, up is parallel to the view direction (or
/// zero), fov is outside (0, 180), aspect <= 0 or not 0 < near < far.
ViewTransform view_transform(const Camera& camera, float aspect, float near, float far);

/// Where world point p lands in `box` (image pixels, y down) and its NDC depth in [-1, 1]:
/// {x, y, depth}. p must be in front of the camera.
std::array<float, 3> to_pixel(const ViewTransform& v, const PixelBox& box, const Vec3f& p);

/// Radius [px] of the image of a sphere of `radius` whose centre lies on the view axis at
/// `distance` from the eye, in a viewport `height_px` tall: its silhouette is a circle of
/// angular radius asin(r / d), so r_px = height/2 tan(asin(r / d)) / tan(fov / 2).
float sphere_radius_px(float radius, float distance, float fov_deg, float height_px);

/// The default 3D camera: looking at the centre of the box [lo, hi] with `up` up, from
/// `azimuth_deg` around `up` (0: from the front, +z when up is y; positive turns towards +x)
/// and `elevation_deg` above the horizontal, at the distance where all eight corners fit a
/// viewport of `aspect` with a `margin` (fraction of the half-size) to spare.
Camera fit_camera(const Vec3f& lo, const Vec3f& hi, const Vec3f& up, float fov_deg, float aspect,
                  float azimuth_deg = 30, float elevation_deg = 25, float margin = 0.06f);

}  // namespace isph::render
