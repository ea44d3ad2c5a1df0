#include "body_mesh.hpp"

#include <cmath>
#include <stdexcept>

namespace isph::render {

Mesh box_mesh(const Vec3f& half_extent) {
    Mesh m;
    for (int a = 0; a < 3; ++a) {
        // face with outward normal s e_a; u x v = e_a, so (-u-v, u-v, u+v, -u+v) runs
        // counter-clockwise seen from +e_a, and the reverse from -e_a
        const int ia = a, iu = (a + 1) % 3, iv = (a + 2) % 3;
        for (int s : {1, -1}) {
            const float cu[4] = {-1, 1, 1, -1}, cv[4] = {-1, -1, 1, 1};
            const unsigned base = static_cast<unsigned>(m.vertices.size());
            for (int k = 0; k < 4; ++k) {
                const int j = s > 0 ? k : 3 - k;
                Vec3f p{}, n{};
                p[ia] = s * half_extent[ia];
                p[iu] = cu[j] * half_extent[iu];
                p[iv] = cv[j] * half_extent[iv];
                n[ia] = static_cast<float>(s);
                m.vertices.push_back(p);
                m.normals.push_back(n);
            }
            m.triangles.push_back({base, base + 1, base + 2});
            m.triangles.push_back({base, base + 2, base + 3});
        }
    }
    return m;
}

Mesh cylinder_mesh(float radius, float half_length, int segments) {
    if (segments < 3) throw std::invalid_argument("cylinder_mesh: segments must be >= 3");
    const unsigned n = static_cast<unsigned>(segments);
    Mesh m;
    // side: bottom ring k at 2k, top ring at 2k + 1; angle increases counter-clockwise about +z
    for (unsigned k = 0; k < n; ++k) {
        const double a = 2.0 * 3.14159265358979323846 * k / n;
        const float c = static_cast<float>(std::cos(a)), s = static_cast<float>(std::sin(a));
        m.vertices.push_back({radius * c, radius * s, -half_length});
        m.vertices.push_back({radius * c, radius * s, half_length});
        m.normals.push_back({c, s, 0});
        m.normals.push_back({c, s, 0});
    }
    for (unsigned k = 0; k < n; ++k) {
        const unsigned b0 = 2 * k, t0 = 2 * k + 1, b1 = 2 * ((k + 1) % n), t1 = b1 + 1;
        m.triangles.push_back({b0, b1, t1});
        m.triangles.push_back({b0, t1, t0});
    }
    // caps: their own vertices (flat normals), fanned about the centre
    for (int side : {1, -1}) {
        const float z = side * half_length;
        const unsigned centre = static_cast<unsigned>(m.vertices.size());
        m.vertices.push_back({0, 0, z});
        m.normals.push_back({0, 0, static_cast<float>(side)});
        for (unsigned k = 0; k < n; ++k) {
            const Vec3f& p = m.vertices[2 * k];
            m.vertices.push_back({p[0], p[1], z});
            m.normals.push_back({0, 0, static_cast<float>(side)});
        }
        for (unsigned k = 0; k < n; ++k) {
            const unsigned a = centre + 1 + k, b = centre + 1 + (k + 1) % n;
            if (side > 0)
                m.triangles.push_back({centre, a, b});
            else
                m.triangles.push_back({centre, b, a});
        }
    }
    return m;
}

Mesh body_mesh(const BodyModel<3>& model, const BodyState<3>& state, int segments) {
    const Vec<3>& h = model.half_extent;
    Mesh m =
        model.shape == BodyShape::Cylinder
            ? cylinder_mesh(static_cast<float>(model.radius), static_cast<float>(h[2]), segments)
            : box_mesh(
                  {static_cast<float>(h[0]), static_cast<float>(h[1]), static_cast<float>(h[2])});
    const Mat<3> R = Rotation<3>::matrix(state.orientation);
    for (std::size_t i = 0; i < m.vertices.size(); ++i) {
        const Vec<3> q(m.vertices[i][0], m.vertices[i][1], m.vertices[i][2]);
        const Vec<3> n(m.normals[i][0], m.normals[i][1], m.normals[i][2]);
        const Vec<3> x = state.centre + R * q;
        const Vec<3> rn = R * n;
        m.vertices[i] = {static_cast<float>(x[0]), static_cast<float>(x[1]),
                         static_cast<float>(x[2])};
        m.normals[i] = {static_cast<float>(rn[0]), static_cast<float>(rn[1]),
                        static_cast<float>(rn[2])};
    }
    return m;
}

}  // namespace isph::render
