// Tests of render/frame_builder.cpp without GL: the draw list of a state has one disc per
// particle (walls grey and first, fluid coloured by pressure over the range), the colour bar,
// labels and view the scene asks for, and the automatic range is [0, p99 of the fluid]; a 3D state
// gives spheres for the fluid, tank edges for the walls and a mesh per body.
#include "render/frame_builder.hpp"

#include <gtest/gtest.h>

#include "render/camera.hpp"
#include "render/colormap.hpp"

namespace isph::render::frame_builder_test {
namespace {

SceneSpec scene() {
    SceneSpec s;
    s.name = "tank";
    s.d0 = 0.1;
    s.domain = {{-0.5, -0.5, 0}, {1.5, 1.0, 0}};
    s.render.width = 320;
    s.render.height = 200;
    s.render.colormap = "cividis";
    return s;
}

SimState<2> state() {
    SimState<2> s;
    s.time = 0.25;
    Particles<2>& pa = s.particles;
    pa.add(Vec<2>(0.05, 0.05), Vec<2>::Zero(), 10, 1000, Kind::Fluid, -1);
    pa.add(Vec<2>(-0.05, 0.05), Vec<2>::Zero(), 10, 1000, Kind::Wall, 0);
    pa.add(Vec<2>(0.15, 0.05), Vec<2>::Zero(), 10, 1000, Kind::Fluid, -1);
    pa.add(Vec<2>(0.5, 0.5), Vec<2>::Zero(), 10, 1000, Kind::Solid, 0);
    pa.p = {0.0, 5000.0, 1000.0, 300.0};
    return s;
}

bool same(Rgba a, Rgba b) { return a == b; }

TEST(FrameSettings, FromTheScene) {
    const FrameSettings f = frame_settings(scene());
    EXPECT_EQ(f.title, "tank");
    EXPECT_EQ(f.width, 320);
    EXPECT_EQ(f.height, 200);
    EXPECT_EQ(f.colormap, "cividis");
    EXPECT_EQ(f.view_min, (std::array<float, 2>{-0.5f, -0.5f}));  // the domain by default
    EXPECT_EQ(f.view_max, (std::array<float, 2>{1.5f, 1.0f}));
    EXPECT_FLOAT_EQ(f.particle_radius, 0.5f * 1.05f * 0.1f);
    SceneSpec s = scene();
    s.render.has_view = true;
    s.render.view = {{0, 0, 0}, {1, 0.5, 0}};
    EXPECT_EQ(frame_settings(s).view_max, (std::array<float, 2>{1.0f, 0.5f}));
}

// a slope is a grey polygon under its line (clipped to its box), a moving wall is not a fixed
// rectangle: the driver passes it where it is, and it is drawn as a filled grey outline
TEST(FrameSettings, SlopeIsAPolygonAndAMovingWallIsNotFixed) {
    SceneSpec s = scene();
    WallSpec tank, slope, paddle;
    tank.box = {{0, 0, 0}, {1.0, 0.8, 0}};
    slope.type = "slope";
    slope.box = {{0.6, 0, 0}, {1.0, 0.8, 0}};
    slope.toe_x = 0.6;
    slope.angle = 45;
    paddle.type = "box";
    paddle.box = {{-0.1, 0, 0}, {0, 0.5, 0}};
    paddle.motion = "wave_paddle";
    s.walls = {tank, slope, paddle};
    const FrameSettings f = frame_settings(s);
    EXPECT_EQ(f.wall_rects.size(), 3u);  // the tank's bed and sides only
    ASSERT_EQ(f.wall_polygons.size(), 1u);
    ASSERT_EQ(f.wall_polygons[0].size(), 3u);
    EXPECT_FLOAT_EQ(f.wall_polygons[0][0][0], 0.6f);
    EXPECT_FLOAT_EQ(f.wall_polygons[0][1][0], 1.0f);
    EXPECT_NEAR(f.wall_polygons[0][1][1], 0.4f, 1e-6);  // 45 degrees over 0.4 m
    const WallBoxes moved = {WallBox{{0.1f, 0.0f, 0.0f}, {0.2f, 0.5f, 0.0f}}};
    const Frame fr = build_frame<2>(f, state(), PressureRange{0.0, 1000.0}, {}, {}, moved);
    ASSERT_EQ(fr.outlines.size(), 2u);  // the slope, the paddle
    EXPECT_TRUE(same(fr.outlines[1].fill, kWallColor));
    const std::vector<std::array<float, 2>> corners = {
        {0.1f, 0.0f}, {0.2f, 0.0f}, {0.2f, 0.5f}, {0.1f, 0.5f}};
    EXPECT_EQ(fr.outlines[1].points, corners);
}

// a sponge layer is a light band from where its damping begins to the view's edge, under the
// walls and the particles
TEST(FrameSettings, SpongeLayersAreBandsUnderTheWalls) {
    SceneSpec s = scene();
    WallSpec tank;
    tank.box = {{0, 0, 0}, {1.0, 0.8, 0}};
    s.walls = {tank};
    s.sponge_layers = {{0.7, 1.0, 20.0}, {0.2, 0.0, 20.0}};
    const FrameSettings f = frame_settings(s);
    ASSERT_EQ(f.sponge_rects.size(), 2u);
    EXPECT_EQ(f.sponge_rects[0], (std::array<float, 4>{0.7f, -0.5f, 1.5f, 1.0f}));
    EXPECT_EQ(f.sponge_rects[1], (std::array<float, 4>{-0.5f, -0.5f, 0.2f, 1.0f}));
    const Frame fr = build_frame<2>(f, state(), PressureRange{0.0, 1000.0});
    ASSERT_EQ(fr.rects.size(), 2u + 3u);  // the bands, then the tank's bed and sides
    EXPECT_TRUE(same(fr.rects[0].color, kSpongeColor));
    EXPECT_TRUE(same(fr.rects[1].color, kSpongeColor));
    EXPECT_TRUE(same(fr.rects[2].color, kWallColor));
    EXPECT_TRUE(frame_settings(scene()).sponge_rects.empty());
    // a layer along y is a band across the view, from its start on past its end
    s.sponge_layers = {{0.6, 0.8, 20.0, 1}};
    EXPECT_EQ(frame_settings(s).sponge_rects[0], (std::array<float, 4>{-0.5f, 0.6f, 1.5f, 1.0f}));
}

TEST(BuildFrame, OneDiscPerParticleWallsFirst) {
    const FrameSettings fs = frame_settings(scene());
    const Frame f = build_frame<2>(fs, state(), PressureRange{0.0, 1000.0});
    ASSERT_EQ(f.discs.size(), 4u);
    EXPECT_TRUE(same(f.discs[0].color, kWallColor));  // the wall, drawn first
    EXPECT_FLOAT_EQ(f.discs[0].x, -0.05f);
    // then the others in particle order: fluid p = 0, fluid p = 1000, solid
    EXPECT_TRUE(same(f.discs[1].color, colormap_rgba("cividis", 0.0)));
    EXPECT_TRUE(same(f.discs[2].color, colormap_rgba("cividis", 1.0)));
    EXPECT_TRUE(same(f.discs[3].color, kSolidColor));
    for (const Disc& d : f.discs) EXPECT_FLOAT_EQ(d.radius, fs.particle_radius);
}

TEST(BuildFrame, PressureIsClampedToTheRange) {
    SimState<2> s = state();
    s.particles.p = {-50.0, 0.0, 1e9, 0.0};
    const Frame f = build_frame<2>(frame_settings(scene()), s, PressureRange{0.0, 1000.0});
    EXPECT_TRUE(same(f.discs[1].color, colormap_rgba("cividis", 0.0)));
    EXPECT_TRUE(same(f.discs[2].color, colormap_rgba("cividis", 1.0)));
}

TEST(BuildFrame, LabelsColourBarAndView) {
    const Frame f = build_frame<2>(frame_settings(scene()), state(), PressureRange{0.0, 2000.0});
    EXPECT_EQ(f.title, "tank");
    EXPECT_EQ(f.time_label, "t = 0.250 s");
    EXPECT_EQ(f.colorbar.label, "p [Pa], auto 0-p99");  // the scene's range is automatic
    EXPECT_EQ(f.colorbar.colormap, "cividis");
    EXPECT_DOUBLE_EQ(f.colorbar.vmin, 0.0);
    EXPECT_DOUBLE_EQ(f.colorbar.vmax, 2000.0);
    EXPECT_TRUE(f.colorbar.show);
    EXPECT_EQ(f.width, 320);
    EXPECT_EQ(f.height, 200);
    EXPECT_FLOAT_EQ(f.view_min[0], -0.5f);
    EXPECT_FLOAT_EQ(f.view_max[1], 1.0f);
    EXPECT_TRUE(f.rects.empty());
    EXPECT_TRUE(f.outlines.empty());
}

SceneSpec scene_3d() {
    SceneSpec s;
    s.name = "tank3d";
    s.dimension = 3;
    s.d0 = 0.01;
    s.domain = {{-0.1, -0.1, -0.1}, {1.1, 0.6, 0.5}};
    s.render.width = 320;
    s.render.height = 200;
    s.walls.push_back(WallSpec{"tank", {{0, 0, 0}, {1.0, 0.5, 0.4}}});
    s.walls.push_back(WallSpec{"box", {{0.8, 0, 0}, {1.0, 0.1, 0.4}}});
    return s;
}

SimState<3> state_3d() {
    SimState<3> s;
    s.time = 0.5;
    Particles<3>& pa = s.particles;
    pa.add(Vec<3>(0.1, 0.2, 0.3), Vec<3>::Zero(), 1, 1000, Kind::Fluid, -1);
    pa.add(Vec<3>(-0.01, 0.2, 0.3), Vec<3>::Zero(), 1, 1000, Kind::Wall, 0);
    pa.add(Vec<3>(0.3, 0.4, 0.1), Vec<3>::Zero(), 1, 1000, Kind::Fluid, -1);
    pa.add(Vec<3>(0.5, 0.3, 0.2), Vec<3>::Zero(), 1, 1000, Kind::Solid, 0);
    pa.p = {0.0, 5000.0, 1000.0, 300.0};
    s.bodies.resize(1);
    s.bodies[0].centre = Vec<3>(0.5, 0.3, 0.2);
    return s;
}

std::vector<BodyModel<3>> models_3d() {
    BodyModel<3> m;
    m.shape = BodyShape::Box;
    m.half_extent = Vec<3>(0.05, 0.04, 0.03);
    m.particles = {3};
    return {m};
}

TEST(BuildFrame3d, FluidSpheresTankEdgesAndBodyMeshesNoWallParticles) {
    const FrameSettings fs = frame_settings(scene_3d());
    EXPECT_TRUE(fs.is_3d);
    EXPECT_FLOAT_EQ(fs.sphere_radius, 0.005f);  // 0.5 d0
    ASSERT_EQ(fs.wall_edges.size(), 24u);       // 12 per tank, 12 per box
    const std::vector<BodyModel<3>> models = models_3d();
    const Frame f = build_frame<3>(fs, state_3d(), PressureRange{0.0, 1000.0}, {}, {}, {}, models);
    EXPECT_TRUE(f.is_3d);
    EXPECT_TRUE(f.discs.empty());
    EXPECT_TRUE(f.rects.empty());
    ASSERT_EQ(f.spheres.size(), 2u) << "fluid only: no wall or body particles";
    EXPECT_FLOAT_EQ(f.spheres[0].x, 0.1f);  // particle order
    EXPECT_FLOAT_EQ(f.spheres[0].z, 0.3f);
    EXPECT_FLOAT_EQ(f.spheres[1].x, 0.3f);
    EXPECT_FLOAT_EQ(f.spheres[0].radius, 0.005f);
    EXPECT_EQ(f.spheres[0].color, colormap_rgba("viridis", 0.0));  // p = 0
    EXPECT_EQ(f.spheres[1].color, colormap_rgba("viridis", 1.0));  // p = 1000
    EXPECT_EQ(f.segments.size(), 24u);
    ASSERT_EQ(f.meshes.size(), 1u);
    EXPECT_EQ(f.meshes[0].triangles.size(), 12u);
    EXPECT_EQ(f.meshes[0].color, kBodyFill);
    float x1 = -1e9f;
    for (const Vec3f& p : f.meshes[0].vertices) x1 = std::max(x1, p[0]);
    EXPECT_NEAR(x1, 0.55f, 1e-6f);  // at the body's pose
    EXPECT_FALSE(f.clip.has_value());
    EXPECT_EQ(f.title, "tank3d");
    EXPECT_EQ(f.time_label, "t = 0.500 s");
    EXPECT_DOUBLE_EQ(f.colorbar.vmax, 1000.0);
    // without the models the body's particles are drawn as spheres
    EXPECT_EQ(build_frame<3>(fs, state_3d(), PressureRange{}).spheres.size(), 3u);
}

// a moving wall (a 3D paddle) is drawn where it is, as the 12 edges of its box, like the tank's
TEST(BuildFrame3d, MovingWallIsDrawnAtItsPlaceAsItsEdges) {
    const FrameSettings fs = frame_settings(scene_3d());
    const WallBoxes moved = {WallBox{{0.05f, 0.0f, 0.0f}, {0.08f, 0.3f, 0.4f}}};
    const Frame f = build_frame<3>(fs, state_3d(), PressureRange{0.0, 1000.0}, {}, {}, moved);
    ASSERT_EQ(f.segments.size(), fs.wall_edges.size() + 12);
    float x_lo = 1e9f, x_hi = -1e9f, z_hi = -1e9f;
    for (std::size_t k = fs.wall_edges.size(); k < f.segments.size(); ++k) {
        const Segment3& e = f.segments[k];
        EXPECT_EQ(e.color, kEdgeColor);
        EXPECT_FLOAT_EQ(e.width_px, fs.wall_edges[0].width_px);
        for (const Vec3f& p : {e.a, e.b}) {
            x_lo = std::min(x_lo, p[0]);
            x_hi = std::max(x_hi, p[0]);
            z_hi = std::max(z_hi, p[2]);
        }
    }
    EXPECT_FLOAT_EQ(x_lo, 0.05f);
    EXPECT_FLOAT_EQ(x_hi, 0.08f);
    EXPECT_FLOAT_EQ(z_hi, 0.4f);
    // with render.walls "particles" the wall particles stand for it
    SceneSpec sc = scene_3d();
    sc.render.walls = "particles";
    EXPECT_TRUE(build_frame<3>(frame_settings(sc), state_3d(), PressureRange{}, {}, {}, moved)
                    .segments.empty());
}

TEST(BuildFrame3d, TankEdgesAreTheTwelveEdgesOfItsBox) {
    const std::vector<Segment3> e = box_edges({0, 0, 0}, {1, 2, 3}, kEdgeColor);
    ASSERT_EQ(e.size(), 12u);
    float total = 0;
    for (const Segment3& s : e) {
        int differ = 0;
        for (int k = 0; k < 3; ++k) {
            differ += s.a[k] != s.b[k];
            for (float c : {s.a[k], s.b[k]}) EXPECT_TRUE(c == 0.0f || c == (k + 1.0f));
        }
        EXPECT_EQ(differ, 1) << "an edge runs along one axis";
        total += norm(s.b - s.a);
    }
    EXPECT_FLOAT_EQ(total, 4.0f * (1 + 2 + 3));
}

TEST(BuildFrame3d, CameraAndClipComeFromTheScene) {
    SceneSpec sc = scene_3d();
    sc.render.has_camera = true;
    sc.render.camera_eye = {2, 1, 3};
    sc.render.camera_target = {0.5, 0.2, 0.2};
    sc.render.camera_up = {0, 1, 0};
    sc.render.camera_fov = 40;
    sc.render.has_clip = true;
    sc.render.clip_point = {0.5, 0.25, 0.2};
    sc.render.clip_normal = {0, 0, 1};
    const FrameSettings fs = frame_settings(sc);
    EXPECT_EQ(fs.camera.eye, (Vec3f{2, 1, 3}));
    EXPECT_EQ(fs.camera.target, (Vec3f{0.5f, 0.2f, 0.2f}));
    EXPECT_FLOAT_EQ(fs.camera.fov_deg, 40.0f);
    const Frame f = build_frame<3>(fs, state_3d(), PressureRange{});
    ASSERT_TRUE(f.clip.has_value());
    EXPECT_EQ(f.clip->normal, (Vec3f{0, 0, 1}));
    EXPECT_FLOAT_EQ(f.clip->point[1], 0.25f);
    EXPECT_FLOAT_EQ(f.camera.fov_deg, 40.0f);
}

// a clip normal of any length, however small, becomes a unit normal (no float underflow)
TEST(BuildFrame3d, TinyClipNormalIsNormalised) {
    SceneSpec sc = scene_3d();
    sc.render.has_clip = true;
    sc.render.clip_normal = {0, 3e-200, -4e-200};
    const FrameSettings fs = frame_settings(sc);
    ASSERT_TRUE(fs.clip.has_value());
    EXPECT_FLOAT_EQ(fs.clip->normal[1], 0.6f);
    EXPECT_FLOAT_EQ(fs.clip->normal[2], -0.8f);
}

TEST(BuildFrame3d, DefaultCameraLooksAtTheDomainCentreFromAboveFrontRight) {
    const SceneSpec sc = scene_3d();
    const Camera c = frame_settings(sc).camera;
    EXPECT_NEAR(c.target[0], 0.5f, 1e-6f);  // the domain's centre
    EXPECT_NEAR(c.target[1], 0.25f, 1e-6f);
    EXPECT_NEAR(c.target[2], 0.2f, 1e-6f);
    EXPECT_GT(c.eye[0], c.target[0]);
    EXPECT_GT(c.eye[1], c.target[1]);
    EXPECT_GT(c.eye[2], c.target[2]);
    EXPECT_EQ(c.up, (Vec3f{0, 1, 0}));
    // render.view, when given, is the box it fits instead
    SceneSpec v = sc;
    v.render.has_view = true;
    v.render.view = {{0, 0, 0}, {0.2, 0.2, 0.2}};
    const Camera cv = frame_settings(v).camera;
    EXPECT_NEAR(cv.target[0], 0.1f, 1e-6f);
    EXPECT_LT(norm(cv.eye - cv.target), 0.5f * norm(c.eye - c.target));
}

TEST(BuildFrame3d, ColourByBodyColoursTheMeshes) {
    SceneSpec sc = scene_3d();
    sc.render.color_by = "body";
    const std::vector<BodyModel<3>> models = models_3d();
    const Frame f =
        build_frame<3>(frame_settings(sc), state_3d(), PressureRange{0.0, 1.0}, {}, {}, {}, models);
    ASSERT_EQ(f.meshes.size(), 1u);
    EXPECT_EQ(f.meshes[0].color, colormap_rgba("viridis", 0.0));
    EXPECT_EQ(f.spheres[0].color, kFluidNeutral);
}

TEST(BuildFrame3d, WallParticlesAreSpheresWhenTheSceneAsksForParticles) {
    SceneSpec sc = scene_3d();
    sc.render.walls = "particles";
    const FrameSettings fs = frame_settings(sc);
    EXPECT_TRUE(fs.wall_edges.empty());
    const std::vector<BodyModel<3>> models = models_3d();
    const Frame f = build_frame<3>(fs, state_3d(), PressureRange{}, {}, {}, {}, models);
    ASSERT_EQ(f.spheres.size(), 3u);
    EXPECT_EQ(f.spheres[1].color, kWallColor);
}

TEST(PressureRange, AutoIsZeroToThe99thPercentileOfTheFluid) {
    Particles<2> pa;
    for (int i = 1; i <= 200; ++i) {
        pa.add(Vec<2>(0, 0), Vec<2>::Zero(), 1, 1000, Kind::Fluid, -1);
        pa.p.back() = i;  // 1..200 Pa
    }
    pa.add(Vec<2>(0, 0), Vec<2>::Zero(), 1, 1000, Kind::Wall, 0);
    pa.p.back() = 1e9;  // walls do not count
    const PressureRange r = auto_pressure_range<2>(pa);
    EXPECT_DOUBLE_EQ(r.vmin, 0.0);
    EXPECT_DOUBLE_EQ(r.vmax, 198.0);  // nearest rank: ceil(0.99 * 200) = 198th value
}

TEST(PressureRange, FallsBackToOnePascalWithoutPositivePressure) {
    Particles<2> pa;
    EXPECT_DOUBLE_EQ(auto_pressure_range<2>(pa).vmax, 1.0);
    pa.add(Vec<2>(0, 0), Vec<2>::Zero(), 1, 1000, Kind::Fluid, -1);
    pa.p.back() = -10.0;
    EXPECT_DOUBLE_EQ(auto_pressure_range<2>(pa).vmax, 1.0);
}

TEST(PressureRange, FixedRangeOfTheSceneWins) {
    RenderSpec spec;
    spec.auto_range = false;
    spec.vmin = -100;
    spec.vmax = 4000;
    const PressureRange r = run_color_range<2>(spec, state().particles, {}, 0);
    EXPECT_DOUBLE_EQ(r.vmin, -100);
    EXPECT_DOUBLE_EQ(r.vmax, 4000);
    spec.auto_range = true;
    EXPECT_DOUBLE_EQ(run_color_range<2>(spec, state().particles, {}, 0).vmax,
                     auto_pressure_range<2>(state().particles).vmax);
}

TEST(ColorBy, NamesLabelsAndFixedRanges) {
    EXPECT_EQ(color_by_from_name("pressure"), ColorBy::Pressure);
    EXPECT_EQ(color_by_from_name("velocity"), ColorBy::Velocity);
    EXPECT_EQ(color_by_from_name("density"), ColorBy::Density);
    EXPECT_EQ(color_by_from_name("body"), ColorBy::Body);
    EXPECT_EQ(color_label(ColorBy::Pressure, false), "p [Pa]");
    EXPECT_EQ(color_label(ColorBy::Velocity, true), "|u| [m/s], auto 0-p99");
    EXPECT_EQ(color_label(ColorBy::Density, true), "rho [kg/m3], auto p1-p99");
    SceneSpec sc = scene();
    sc.render.auto_range = false;
    sc.render.color_by = "velocity";
    const FrameSettings fs = frame_settings(sc);
    EXPECT_EQ(fs.color_by, ColorBy::Velocity);
    EXPECT_EQ(build_frame<2>(fs, state(), PressureRange{0, 1}).colorbar.label, "|u| [m/s]");
}

TEST(ColorBy, VelocityColoursTheFluidBySpeed) {
    SceneSpec sc = scene();
    sc.render.color_by = "velocity";
    SimState<2> s = state();
    s.particles.u[0] = Vec<2>(3.0, 4.0);  // |u| = 5: the top of the range
    s.particles.u[2] = Vec<2>(0.0, 0.0);
    const Frame f = build_frame<2>(frame_settings(sc), s, PressureRange{0.0, 5.0});
    // walls first: discs are wall, fluid 0, fluid 2, solid
    EXPECT_TRUE(same(f.discs[1].color, colormap_rgba("cividis", 1.0)));
    EXPECT_TRUE(same(f.discs[2].color, colormap_rgba("cividis", 0.0)));
}

TEST(ColorBy, DensityComesFromTheCallersSummationDensity) {
    SceneSpec sc = scene();
    sc.render.color_by = "density";
    const std::vector<Real> rho = {990.0, 1000.0, 1010.0, 1000.0};
    const Frame f =
        build_frame<2>(frame_settings(sc), state(), PressureRange{990.0, 1010.0}, {}, rho);
    EXPECT_TRUE(same(f.discs[1].color, colormap_rgba("cividis", 0.0)));
    EXPECT_TRUE(same(f.discs[2].color, colormap_rgba("cividis", 1.0)));
}

TEST(ColorBy, AutomaticRangesAreRobustPercentiles) {
    Particles<2> pa;
    std::vector<Real> rho;
    for (int i = 1; i <= 200; ++i) {
        pa.add(Vec<2>(0, 0), Vec<2>(0.0, 0.01 * i), 1, 1000, Kind::Fluid, -1);
        rho.push_back(900.0 + i);
    }
    pa.add(Vec<2>(0, 0), Vec<2>(1e6, 0), 1, 1000, Kind::Wall, 0);  // walls do not count
    rho.push_back(0.0);
    const PressureRange v = auto_color_range<2>(ColorBy::Velocity, pa, {}, 0);
    EXPECT_DOUBLE_EQ(v.vmin, 0.0);
    EXPECT_DOUBLE_EQ(v.vmax, 1.98);  // 198th of 200 speeds
    const PressureRange d = auto_color_range<2>(ColorBy::Density, pa, rho, 0);
    EXPECT_DOUBLE_EQ(d.vmin, 902.0);  // ceil(0.01 * 200) = 2nd value
    EXPECT_DOUBLE_EQ(d.vmax, 1098.0);
    const PressureRange b = auto_color_range<2>(ColorBy::Body, pa, {}, 4);
    EXPECT_DOUBLE_EQ(b.vmax, 3.0);
    // a flat field still has a non-empty range
    Particles<2> flat;
    flat.add(Vec<2>(0, 0), Vec<2>::Zero(), 1, 1000, Kind::Fluid, -1);
    EXPECT_GT(auto_color_range<2>(ColorBy::Velocity, flat, {}, 0).vmax, 0.0);
    EXPECT_TRUE(auto_color_range<2>(ColorBy::Velocity, flat, {}, 0).fallback);
    EXPECT_FALSE(v.fallback);
    const std::vector<Real> one = {1000.0};
    const PressureRange f1 = auto_color_range<2>(ColorBy::Density, flat, one, 0);
    EXPECT_LT(f1.vmin, 1000.0);
    EXPECT_GT(f1.vmax, 1000.0);
}

TEST(ColorBy, BodyFillsEachOutlineWithTheColourOfItsId) {
    SceneSpec sc = scene();
    sc.render.color_by = "body";
    const BodyOutlines outlines = {{{0.4f, 0.4f}, {0.6f, 0.4f}, {0.6f, 0.6f}},
                                   {{0.8f, 0.4f}, {0.9f, 0.4f}, {0.9f, 0.6f}}};
    const Frame f = build_frame<2>(frame_settings(sc), state(), PressureRange{0.0, 1.0}, outlines);
    ASSERT_EQ(f.outlines.size(), 2u);
    EXPECT_TRUE(same(f.outlines[0].fill, colormap_rgba("cividis", 0.0)));
    EXPECT_TRUE(same(f.outlines[1].fill, colormap_rgba("cividis", 1.0)));
    EXPECT_TRUE(same(f.discs[1].color, kFluidNeutral));
    EXPECT_EQ(f.colorbar.label, "body");
}

TEST(BuildFrame, WallsOfTheSceneAreDrawnFromTheirGeometry) {
    SceneSpec sc = scene();
    sc.physics.h_over_d0 = 1.3;  // 4 dummy layers of d0 = 0.1
    sc.walls.push_back(WallSpec{"tank", {{0, 0, 0}, {1.0, 0.8, 0}}});
    const FrameSettings fs = frame_settings(sc);
    ASSERT_EQ(fs.wall_rects.size(), 3u);  // bed, left, right
    EXPECT_NEAR(fs.wall_rects[0][1], -0.4f, 1e-6f);
    EXPECT_NEAR(fs.wall_rects[1][0], -0.4f, 1e-6f);
    EXPECT_NEAR(fs.wall_rects[2][2], 1.4f, 1e-6f);
    const Frame f = build_frame<2>(fs, state(), PressureRange{0.0, 1000.0});
    EXPECT_EQ(f.rects.size(), 3u);
    EXPECT_EQ(f.discs.size(), 3u) << "the wall particle is not drawn as a disc";
    sc.render.walls = "particles";
    const Frame g = build_frame<2>(frame_settings(sc), state(), PressureRange{0.0, 1000.0});
    EXPECT_TRUE(g.rects.empty());
    EXPECT_EQ(g.discs.size(), 4u);
}

TEST(BuildFrame, FreeSurfaceLineIsAnOption) {
    SceneSpec sc = scene();
    EXPECT_TRUE(build_frame<2>(frame_settings(sc), state(), PressureRange{}).outlines.empty());
    sc.render.free_surface_line = true;
    const Frame f = build_frame<2>(frame_settings(sc), state(), PressureRange{});
    ASSERT_FALSE(f.outlines.empty());
    for (const Polyline& p : f.outlines) {
        EXPECT_FALSE(p.closed);
        EXPECT_EQ(p.line, kSurfaceLine);
    }
}

TEST(TimeLabel, ThreeDecimals) {
    EXPECT_EQ(time_label(0.25), "t = 0.250 s");
    EXPECT_EQ(time_label(0.0), "t = 0.000 s");
    EXPECT_EQ(time_label(12.3456), "t = 12.346 s");
}

}  // namespace
}  // namespace isph::render::frame_builder_test
