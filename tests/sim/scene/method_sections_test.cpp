// Tests of scene/method_sections.cpp: physics and method keys, their defaults by preset and
// dimension (resolved by scene_builder) and their ranges.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "scene_test_util.hpp"
#include "sim/scene/scene_builder.hpp"
#include "sim/scene/scene_loader.hpp"

namespace isph::scene_test::method_sections_test {
namespace {

// issue 35's options: the fluid-side box normal in "stabilised" (the dummies' own in "paper"),
// in 3D a wall collision distance of 0.8 d0 and a drop among walls at the surface below 16
// neighbours (2D: the pair distance and 0), the density term everywhere unless a scene says
TEST(SceneLoader, WallOptionsResolveByPresetAndDimension) {
    const SceneSpec plain = parse_scene_text(kMinimal2d, "plain.json");
    const Params<2> p2 = make_params<2>(plain);
    EXPECT_EQ(p2.box_normals, BoxNormals::FluidSide);
    EXPECT_EQ(p2.collision.wall_distance, p2.collision.distance);
    EXPECT_EQ(p2.free_surface.min_neighbours, 0);
    EXPECT_EQ(p2.density_invariance, DensityInvariance::Everywhere);
    const ResolvedMethod m3 = resolve_method(MethodSpec{}, 3);
    EXPECT_EQ(m3.collision.wall_distance, 0.8);
    EXPECT_EQ(m3.free_surface.min_neighbours, 16);
    MethodSpec paper;
    paper.preset = "paper";
    EXPECT_EQ(resolve_method(paper, 3).box_normals, BoxNormals::NearestFace);
    EXPECT_EQ(resolve_method(paper, 3).free_surface.min_neighbours, 0);
    const SceneSpec set = parse_scene_text(
        patched(
            R"({"method": {"box_normals": "nearest_face", "density_invariance": "away_from_surface",
                               "collision": {"wall_distance": 0.9}, "free_surface": {"min_neighbours": 4}}})"),
        "set.json");
    const Params<2> q = make_params<2>(set);
    EXPECT_EQ(q.box_normals, BoxNormals::NearestFace);
    EXPECT_EQ(q.density_invariance, DensityInvariance::AwayFromSurface);
    EXPECT_EQ(q.collision.wall_distance, 0.9);
    EXPECT_EQ(q.free_surface.min_neighbours, 4);
}

// body_ventilation: on in "stabilised", off in "paper", a scene's value kept; domain.leave:
// "stop" unless the scene says "remove"; a wall-pressure probe reads its face
TEST(SceneLoader, VentilationLeaveAndWallProbeResolve) {
    const SceneSpec plain = parse_scene_text(kMinimal2d, "plain.json");
    EXPECT_TRUE(make_params<2>(plain).body_ventilation);
    EXPECT_EQ(plain.domain_leave, "stop");
    EXPECT_FALSE(make_params<2>(plain).remove_leaving_fluid);
    const SceneSpec paper =
        parse_scene_text(patched(R"({"method": {"preset": "paper"}})"), "p.json");
    EXPECT_FALSE(make_params<2>(paper).body_ventilation);
    const SceneSpec off =
        parse_scene_text(patched(R"({"method": {"body_ventilation": false}})"), "off.json");
    EXPECT_FALSE(make_params<2>(off).body_ventilation);
    const SceneSpec open =
        parse_scene_text(patched(R"({"domain": {"min": [0, 0], "max": [1, 0.6], "leave": "remove"},
                    "probes": [{"type": "wall_pressure", "name": "w", "at": [1, 0.1],
                                "normal": [-2, 0], "width": 0.008}]})"),
                         "open.json");
    EXPECT_TRUE(make_params<2>(open).remove_leaving_fluid);
    ASSERT_EQ(open.probes.size(), 1u);
    EXPECT_EQ(open.probes[0].normal[0], -2.0);
    EXPECT_EQ(open.probes[0].width, 0.008);
}

TEST(SceneLoader, FreeSurfaceThresholdDefaultsDependOnCriterion) {
    const SceneSpec div_r = parse_scene_text(patched(R"({"method": {"free_surface": {}}})"), "a");
    EXPECT_DOUBLE_EQ(div_r.method.free_surface->threshold, 1.6);  // 2D div_r
    const SceneSpec density =
        parse_scene_text(patched(R"({"method": {"free_surface": {"criterion": "density"}}})"), "a");
    EXPECT_DOUBLE_EQ(density.method.free_surface->threshold, 0.85);
    const SceneSpec paper = parse_scene_text(
        patched(R"({"method": {"preset": "paper", "free_surface": {"threshold": 0.9}}})"), "a");
    EXPECT_EQ(paper.method.free_surface->criterion, "density");  // the preset's criterion
    EXPECT_DOUBLE_EQ(paper.method.free_surface->threshold, 0.9);
}

// a partial velocity_filter object takes the rest from the key defaults (eps 0.4 every 4th
// step), not from the preset (docs/scenes.md, method.velocity_filter); the object turns it on
TEST(SceneLoader, VelocityFilterKeysDefaultToEveryFourthStep) {
    const SceneSpec eps =
        parse_scene_text(patched(R"({"method": {"velocity_filter": {"coefficient": 0.1}}})"), "a");
    ASSERT_TRUE(eps.method.velocity_filter.has_value());
    EXPECT_TRUE(eps.method.velocity_filter->enabled);
    EXPECT_DOUBLE_EQ(eps.method.velocity_filter->coefficient, 0.1);
    EXPECT_EQ(eps.method.velocity_filter->interval, 4);
    const SceneSpec empty =
        parse_scene_text(patched(R"({"method": {"velocity_filter": {}}})"), "a");
    EXPECT_TRUE(empty.method.velocity_filter->enabled);
    EXPECT_DOUBLE_EQ(empty.method.velocity_filter->coefficient, 0.4);
    EXPECT_EQ(empty.method.velocity_filter->interval, 4);
}

}  // namespace
}  // namespace isph::scene_test::method_sections_test

// declared in scene_test_util.hpp, collected by scene_loader_test.cpp
namespace isph::scene_test {

// physics and method values out of range or of the wrong type
std::vector<BadScene> bad_method_scenes() {
    return {
        bad("NegativeViscosity", patched(R"({"physics": {"nu": -1e-6}})"), "/physics/nu",
            {"expected a number >= 0, got -1e-06"}),
        bad("CollisionDistanceAboveD0", patched(R"({"method": {"collision": {"distance": 1.5}}})"),
            "/method/collision/distance", {"expected a number in (0, 1], got 1.5"}),
        bad("CollisionRestitutionNegative",
            patched(R"({"method": {"collision": {"restitution": -0.1}}})"),
            "/method/collision/restitution", {"expected a number in [0, 1], got -0.1"}),
        bad("CollisionWallDistanceOutOfRange",
            patched(R"({"method": {"collision": {"wall_distance": 1.5}}})"),
            "/method/collision/wall_distance", {"expected a number in (0, 1], got 1.5"}),
        bad("VelocityFilterCoefficientZero",
            patched(R"({"method": {"velocity_filter": {"coefficient": 0}}})"),
            "/method/velocity_filter/coefficient", {"expected a number in (0, 1], got 0"}),
        bad("VelocityFilterCoefficientAboveOne",
            patched(R"({"method": {"velocity_filter": {"coefficient": 1.5}}})"),
            "/method/velocity_filter/coefficient", {"expected a number in (0, 1], got 1.5"}),
        bad("VelocityFilterEnabledNotABool",
            patched(R"({"method": {"velocity_filter": {"enabled": "yes"}}})"),
            "/method/velocity_filter/enabled", {"expected"}),
        bad("VelocityFilterNotAnObject", patched(R"({"method": {"velocity_filter": true}})"),
            "/method/velocity_filter", {"expected"}),
        bad("VelocityFilterIntervalZero",
            patched(R"({"method": {"velocity_filter": {"interval": 0}}})"),
            "/method/velocity_filter/interval", {"expected an integer in [1, 1000], got 0"}),
        bad("VelocityFilterIntervalNotWhole",
            patched(R"({"method": {"velocity_filter": {"interval": 2.5}}})"),
            "/method/velocity_filter/interval", {"expected an integer in [1, 1000], got 2.5"}),
        bad("VelocityFilterUnknownKey",
            patched(R"({"method": {"velocity_filter": {"eps": 0.05}}})"),
            "/method/velocity_filter/eps", {"unknown key 'eps'"}),
        bad("BodyVentilationNotABool", patched(R"({"method": {"body_ventilation": "open"}})"),
            "/method/body_ventilation", {"expected"}),
        bad("BoxNormalsUnknown", patched(R"({"method": {"box_normals": "outward"}})"),
            "/method/box_normals", {"\"fluid_side\"", "\"nearest_face\"", "got \"outward\""}),
        bad("DensityInvarianceUnknown", patched(R"({"method": {"density_invariance": "inside"}})"),
            "/method/density_invariance",
            {"\"everywhere\"", "\"away_from_surface\"", "got \"inside\""}),
        bad("MinNeighboursNotWhole",
            patched(R"({"method": {"free_surface": {"min_neighbours": 2.5}}})"),
            "/method/free_surface/min_neighbours", {"expected an integer in [0, 1000], got 2.5"}),
        bad("SurfacePressureUnknown", patched(R"({"method": {"surface_pressure": "half"}})"),
            "/method/surface_pressure", {"\"zero\"", "\"half_spacing\"", "got \"half\""}),
        bad("DensityThresholdAboveOne",
            patched(R"({"method": {"free_surface": {"criterion": "density", "threshold": 1.5}}})"),
            "/method/free_surface/threshold", {"in (0, 1) for criterion \"density\""}),
    };
}

}  // namespace isph::scene_test
