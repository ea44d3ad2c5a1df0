// Tests of render/body_mesh.cpp: the box and cylinder meshes are closed, wound counter-clockwise
// seen from outside with outward unit normals, lie on their surfaces, and follow the body's pose.
#include "render/body_mesh.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <utility>

namespace isph::render::body_mesh_test {
namespace {

Vec3f vsub(const Vec3f& a, const Vec3f& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec3f vcross(const Vec3f& a, const Vec3f& b) {
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
float vdot(const Vec3f& a, const Vec3f& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// every triangle's geometric normal agrees with its vertex normals (outward winding), the
// normals are unit, and the centroid-to-face direction points outwards (convex shapes about 0)
void expect_outward(const Mesh& m, const Vec3f& centre) {
    ASSERT_EQ(m.vertices.size(), m.normals.size());
    for (const Vec3f& n : m.normals) EXPECT_NEAR(vdot(n, n), 1.0f, 1e-5f);
    for (const auto& t : m.triangles) {
        for (unsigned k : t) ASSERT_LT(k, m.vertices.size());
        const Vec3f& a = m.vertices[t[0]];
        const Vec3f g = vcross(vsub(m.vertices[t[1]], a), vsub(m.vertices[t[2]], a));
        for (unsigned k : t) EXPECT_GT(vdot(g, m.normals[k]), 0.0f);
        EXPECT_GT(vdot(g, vsub(a, centre)), 0.0f);
    }
}

// closed: every edge is used once in each direction
void expect_closed(const Mesh& m) {
    // weld vertices by position first (faces have their own vertices)
    std::map<Vec3f, unsigned> id;
    std::vector<unsigned> weld(m.vertices.size());
    for (std::size_t i = 0; i < m.vertices.size(); ++i)
        weld[i] = id.emplace(m.vertices[i], static_cast<unsigned>(id.size())).first->second;
    std::map<std::pair<unsigned, unsigned>, int> edges;
    for (const auto& t : m.triangles)
        for (int k = 0; k < 3; ++k) ++edges[{weld[t[k]], weld[t[(k + 1) % 3]]}];
    for (const auto& [e, n] : edges) {
        EXPECT_EQ(n, 1);
        const auto back = edges.find({e.second, e.first});
        ASSERT_NE(back, edges.end()) << "open edge " << e.first << "-" << e.second;
        EXPECT_EQ(back->second, 1);
    }
}

TEST(BodyMesh, BoxHasTwelveOutwardTrianglesOnItsFaces) {
    const Mesh m = box_mesh({0.3f, 0.2f, 0.1f});
    EXPECT_EQ(m.triangles.size(), 12u);
    EXPECT_EQ(m.vertices.size(), 24u);
    for (const Vec3f& p : m.vertices) {
        EXPECT_FLOAT_EQ(std::abs(p[0]), 0.3f);
        EXPECT_FLOAT_EQ(std::abs(p[1]), 0.2f);
        EXPECT_FLOAT_EQ(std::abs(p[2]), 0.1f);
    }
    expect_outward(m, {0, 0, 0});
    expect_closed(m);
}

TEST(BodyMesh, CylinderHasASmoothSideAndTwoCaps) {
    const int n = 64;
    const Mesh m = cylinder_mesh(0.25f, 0.5f, n);
    EXPECT_EQ(m.triangles.size(), 4u * n);
    EXPECT_EQ(m.vertices.size(), 2u * n + 2u * (n + 1));
    for (std::size_t i = 0; i < 2u * n; ++i) {  // side: on the circle, radial normals
        const Vec3f& p = m.vertices[i];
        EXPECT_NEAR(std::hypot(p[0], p[1]), 0.25f, 1e-6f);
        EXPECT_FLOAT_EQ(std::abs(p[2]), 0.5f);
        EXPECT_NEAR(m.normals[i][0] * 0.25f, p[0], 1e-6f);
        EXPECT_FLOAT_EQ(m.normals[i][2], 0.0f);
    }
    expect_outward(m, {0, 0, 0});
    expect_closed(m);
    EXPECT_THROW(cylinder_mesh(1, 1, 2), std::invalid_argument);
}

TEST(BodyMesh, BodyMeshFollowsThePose) {
    BodyModel<3> box;
    box.shape = BodyShape::Box;
    box.half_extent = Vec<3>(0.3, 0.2, 0.1);
    BodyState<3> s;
    s.centre = Vec<3>(1.0, 2.0, 3.0);
    // a quarter turn about z: body x -> world y
    s.orientation = Eigen::Quaternion<Real>(Eigen::AngleAxis<Real>(M_PI / 2, Vec<3>::UnitZ()));
    const Mesh m = body_mesh(box, s);
    float ymax = -1e9f, xmax = -1e9f;
    for (const Vec3f& p : m.vertices) ymax = std::max(ymax, p[1]), xmax = std::max(xmax, p[0]);
    EXPECT_NEAR(ymax, 2.3f, 1e-5f);  // the long half extent now along y
    EXPECT_NEAR(xmax, 1.2f, 1e-5f);
    expect_outward(m, {1, 2, 3});

    BodyModel<3> cyl;
    cyl.shape = BodyShape::Cylinder;
    cyl.radius = 0.1;
    cyl.half_extent = Vec<3>(0.1, 0.1, 0.4);  // axis along the body's z, 0.8 long
    BodyState<3> c;
    // the axis turned onto world x
    c.orientation = Eigen::Quaternion<Real>(Eigen::AngleAxis<Real>(M_PI / 2, Vec<3>::UnitY()));
    const Mesh mc = body_mesh(cyl, c, 32);
    EXPECT_EQ(mc.triangles.size(), 4u * 32);
    float x = 0, yz = 0;
    for (const Vec3f& p : mc.vertices) {
        x = std::max(x, std::abs(p[0]));
        yz = std::max(yz, std::hypot(p[1], p[2]));
    }
    EXPECT_NEAR(x, 0.4f, 1e-5f);
    EXPECT_NEAR(yz, 0.1f, 1e-5f);
    expect_outward(mc, {0, 0, 0});
}

}  // namespace
}  // namespace isph::render::body_mesh_test
