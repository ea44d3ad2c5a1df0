#include "camera.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace isph::render {
namespace {

constexpr double kPi = 3.14159265358979323846;

using Vec3d = std::array<double, 3>;

Vec3d to_double(const Vec3f& a) { return {a[0], a[1], a[2]}; }
Vec3f to_float(const Vec3d& a) {
    return {static_cast<float>(a[0]), static_cast<float>(a[1]), static_cast<float>(a[2])};
}
double dot_d(const Vec3d& a, const Vec3d& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec3d cross_d(const Vec3d& a, const Vec3d& b) {
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
Vec3d scaled(const Vec3d& a, double s) { return {s * a[0], s * a[1], s * a[2]}; }
Vec3d unit(const Vec3d& a) { return scaled(a, 1.0 / std::sqrt(dot_d(a, a))); }

}  // namespace

std::array<float, 4> ViewTransform::clip(const Vec3f& p) const {
    const std::array<float, 16>& m = clip_from_world;
    std::array<float, 4> c{};
    for (int r = 0; r < 4; ++r) c[r] = m[r] * p[0] + m[4 + r] * p[1] + m[8 + r] * p[2] + m[12 + r];
    return c;
}

ViewTransform view_transform(const Camera& camera, float aspect, float near, float far) {
    if (!(camera.fov_deg > 0 && camera.fov_deg < 180))
        throw std::invalid_argument("Camera: fov must be in (0, 180) degrees, got " +
                                    std::to_string(camera.fov_deg));
    if (!(aspect > 0)) throw std::invalid_argument("Camera: viewport aspect must be > 0");
    if (!(near > 0 && near < far))
        throw std::invalid_argument("Camera: depth range must have 0 < near < far");
    const Vec3d eye = to_double(camera.eye);
    const Vec3d view = to_double(camera.target - camera.eye);
    if (dot_d(view, view) == 0.0) throw std::invalid_argument("Camera: eye == target");
    const Vec3d back = unit(scaled(view, -1.0));
    const Vec3d side = cross_d(to_double(camera.up), back);
    // up within ~1e-6 rad of the view direction has no usable component across it
    if (!(dot_d(side, side) > 1e-12 * dot_d(to_double(camera.up), to_double(camera.up))))
        throw std::invalid_argument("Camera: up is zero or parallel to the view direction");
    const Vec3d right = unit(side);
    const Vec3d up = cross_d(back, right);

    ViewTransform v;
    v.eye = camera.eye;
    v.right = to_float(right);
    v.up = to_float(up);
    v.back = to_float(back);
    const double t = std::tan(0.5 * camera.fov_deg * kPi / 180.0);
    v.tan_half_fov = static_cast<float>(t);
    v.aspect = aspect;
    v.near = near;
    v.far = far;

    // view rows: the camera axes, translated to the eye; then GL's perspective projection
    double V[4][4] = {};
    const Vec3d* axes[3] = {&right, &up, &back};
    for (int r = 0; r < 3; ++r) {
        for (int k = 0; k < 3; ++k) V[r][k] = (*axes[r])[k];
        V[r][3] = -dot_d(*axes[r], eye);
    }
    V[3][3] = 1;
    const double n = near, f = far, fy = 1.0 / t;
    double P[4][4] = {};
    P[0][0] = fy / aspect;
    P[1][1] = fy;
    P[2][2] = (f + n) / (n - f);
    P[2][3] = 2.0 * f * n / (n - f);
    P[3][2] = -1.0;
    for (int r = 0; r < 4; ++r) {
        for (int c = 0; c < 4; ++c) {
            double s = 0;
            for (int k = 0; k < 4; ++k) s += P[r][k] * V[k][c];
            v.clip_from_world[4 * c + r] = static_cast<float>(s);
        }
    }
    return v;
}

std::array<float, 3> to_pixel(const ViewTransform& v, const PixelBox& box, const Vec3f& p) {
    const std::array<float, 4> c = v.clip(p);
    const float x = c[0] / c[3], y = c[1] / c[3], z = c[2] / c[3];
    return {box.x0 + 0.5f * (x + 1.0f) * box.width(), box.y0 + 0.5f * (1.0f - y) * box.height(), z};
}

float sphere_radius_px(float radius, float distance, float fov_deg, float height_px) {
    const double s = static_cast<double>(radius) / distance;  // sin of the angular radius
    const double t = std::tan(0.5 * fov_deg * kPi / 180.0);
    return static_cast<float>(0.5 * height_px * (s / std::sqrt(1.0 - s * s)) / t);
}

Camera fit_camera(const Vec3f& lo, const Vec3f& hi, const Vec3f& up_in, float fov_deg, float aspect,
                  float azimuth_deg, float elevation_deg, float margin) {
    const Vec3d u = unit(to_double(up_in));
    // the front: +z, or -y when up is (close to) z; made horizontal
    Vec3d f0 = std::abs(u[2]) > 0.9 ? Vec3d{0, -1, 0} : Vec3d{0, 0, 1};
    const Vec3d front = unit(
        {f0[0] - dot_d(f0, u) * u[0], f0[1] - dot_d(f0, u) * u[1], f0[2] - dot_d(f0, u) * u[2]});
    const Vec3d side = cross_d(u, front);  // +x for y up, z front
    const double az = azimuth_deg * kPi / 180.0, el = elevation_deg * kPi / 180.0;
    Vec3d back{};  // from the target towards the eye
    for (int k = 0; k < 3; ++k)
        back[k] =
            std::cos(el) * (std::cos(az) * front[k] + std::sin(az) * side[k]) + std::sin(el) * u[k];
    back = unit(back);
    const Vec3d right = unit(cross_d(u, back));
    const Vec3d cam_up = cross_d(back, right);

    const Vec3d centre = {0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1]), 0.5 * (lo[2] + hi[2])};
    const double ty = std::tan(0.5 * fov_deg * kPi / 180.0) * (1.0 - margin);
    const double tx = ty * aspect;
    // a corner at q (camera axes, relative to the centre) fits when its distance in front of
    // the eye, D - q.back, is at least |q.right| / tan_x and |q.up| / tan_y
    double D = 0;
    for (int k = 0; k < 8; ++k) {
        const Vec3d c = {(k & 1 ? hi : lo)[0] - centre[0], (k & 2 ? hi : lo)[1] - centre[1],
                         (k & 4 ? hi : lo)[2] - centre[2]};
        const double z = dot_d(c, back);
        D = std::max({D, z + std::abs(dot_d(c, right)) / tx, z + std::abs(dot_d(c, cam_up)) / ty});
    }
    Camera cam;
    cam.target = to_float(centre);
    cam.eye = to_float({centre[0] + D * back[0], centre[1] + D * back[1], centre[2] + D * back[2]});
    cam.up = to_float(u);
    cam.fov_deg = fov_deg;
    return cam;
}

}  // namespace isph::render
