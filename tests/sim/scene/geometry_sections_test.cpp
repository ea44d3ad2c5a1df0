// Tests of scene/geometry_sections.cpp: dimension, domain, fluid, walls, wave and paddle, bodies
// and sponge layers, checked against the domain and d0.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "scene_test_util.hpp"
#include "sim/scene/scene_loader.hpp"

namespace isph::scene_test::geometry_sections_test {
namespace {

TEST(SceneLoader, ThreeDimensionalVectorsHaveThreeEntries) {
    const std::string text = R"({
      "dimension": 3,
      "domain": {"min": [0, 0, 0], "max": [1, 1, 1]},
      "d0": 0.05,
      "fluid": [{"box": {"min": [0, 0, 0], "max": [0.5, 0.5, 0.5]}, "velocity": [0, 0, -1]}],
      "physics": {"g": [0, -9.8, 0]},
      "method": {"free_surface": {}},
      "time": {"end": 1, "output_interval": 1}
    })";
    const SceneSpec s = parse_scene_text(text, "cube.json");
    EXPECT_EQ(s.dimension, 3);
    EXPECT_EQ(s.fluid[0].box.max, (Vec3d{0.5, 0.5, 0.5}));
    EXPECT_EQ(s.fluid[0].velocity, (Vec3d{0, 0, -1}));
    EXPECT_EQ(s.physics.g, (Vec3d{0, -9.8, 0}));
    ASSERT_TRUE(s.method.free_surface.has_value());
    EXPECT_EQ(s.method.free_surface->criterion, "div_r");
    EXPECT_DOUBLE_EQ(s.method.free_surface->threshold, 2.4);  // 3D default
}

// a layer's axis: x unless given; in 3D z too, its start and end in the domain's z range
TEST(SceneLoader, SpongeLayersAlongAnyAxis) {
    EXPECT_EQ(
        parse_scene_text(patched(R"({"sponge_layers": [{"start": 0.8, "end": 1.0, "rate": 5}]})"),
                         "a.json")
            .sponge_layers[0]
            .axis,
        0);
    const SceneSpec s = parse_scene_text(
        patched_3d(R"({"sponge_layers": [{"axis": "z", "start": 0.3, "end": 0.4, "rate": 5},
                                        {"axis": "y", "start": 0.5, "end": 0.6, "rate": 5}]})"),
        "a.json");
    ASSERT_EQ(s.sponge_layers.size(), 2u);
    EXPECT_EQ(s.sponge_layers[0].axis, 2);
    EXPECT_DOUBLE_EQ(s.sponge_layers[0].end, 0.4);
    EXPECT_EQ(s.sponge_layers[1].axis, 1);
    EXPECT_THROW(parse_scene_text(patched_3d(R"({"sponge_layers": [{"axis": "z", "start": 0.3,
                                                                    "end": 0.5, "rate": 5}]})"),
                                  "a.json"),
                 InputError);  // z beyond the domain's 0.4
}

}  // namespace
}  // namespace isph::scene_test::geometry_sections_test

// declared in scene_test_util.hpp, collected by scene_loader_test.cpp
namespace isph::scene_test {

// boxes outside the domain or too thin, walls, the wave and its paddle, bodies, sponges
std::vector<BadScene> bad_geometry_scenes() {
    return {
        bad("Dimension4", patched(R"({"dimension": 4})"), "/dimension",
            {"/dimension: expected 2 or 3, got 4"}),
        bad("D0NotPositive", patched(R"({"d0": 0})"), "/d0", {"/d0: expected a number > 0, got 0"}),
        bad("DomainLeaveUnknown", patched(R"({"domain": {"leave": "delete"}})"), "/domain/leave",
            {"\"stop\"", "\"remove\"", "got \"delete\""}),
        bad("VectorOfWrongLength",
            patched(R"({"fluid": [{"box": {"min": [0, 0], "max": [0.4, 0.3, 0.1]}}]})"),
            "/fluid/0/box/max", {"expected an array of 2 numbers, got [0.4,0.3,0.1]"}),
        bad("VectorEntryNotANumber",
            patched(R"({"fluid": [{"box": {"min": [0, 0], "max": [0.4, "y"]}}]})"),
            "/fluid/0/box/max/1", {"expected a number, got \"y\""}),
        bad("FluidBoxOutsideDomain",
            patched(R"({"fluid": [{"box": {"min": [0, 0], "max": [1.2, 0.3]}}]})"),
            "/fluid/0/box/max",
            {"expected a corner inside the domain [0, 0] to [1, 0.6], got [1.2, 0.3]",
             "x = 1.2 > domain max 1"}),
        bad("MinGreaterThanMax",
            patched(R"({"fluid": [{"box": {"min": [0.5, 0], "max": [0.4, 0.3]}}]})"),
            "/fluid/0/box", {"expected min < max in every direction", "x: 0.5 >= 0.4"}),
        bad("FluidThinnerThanD0",
            patched(R"({"fluid": [{"box": {"min": [0, 0], "max": [0.4, 0.005]}}]})"),
            "/fluid/0/box", {"at least d0 = 0.01 wide", "0.005 in y"}),
        bad("EmptyFluidList", patched(R"({"fluid": []})"), "/fluid",
            {"expected a non-empty array of objects, got []"}),
        bad("WallOutsideDomain",
            patched(R"({"walls": [{"type": "box", "min": [-0.5, 0], "max": [0.1, 0.1]}]})"),
            "/walls/0/min", {"inside the domain", "x = -0.5 < domain min 0"}),
        bad("MisspeltWallTypeSuggests",
            patched(R"({"walls": [{"type": "tnak", "min": [0, 0], "max": [1, 0.5]}]})"),
            "/walls/0/type", {"(did you mean \"tank\"?)"}),
        bad("MovingTank",
            patched(
                R"({"walls": [{"type": "tank", "min": [0, 0], "max": [0.5, 0.5], "motion": "wave_paddle"}]})"),
            "/walls/0/motion", {"\"fixed\" for a tank wall"}),
        bad("SlopeAngleNinety",
            patched(
                R"({"walls": [{"type": "slope", "min": [0.5, 0], "max": [1, 0.5], "toe_x": 0.5, "angle": 90}]})"),
            "/walls/0/angle", {"expected a number in (0, 90), got 90"}),
        bad("SlopeToeOutsideItsBox",
            patched(
                R"({"walls": [{"type": "slope", "min": [0.5, 0], "max": [1, 0.5], "toe_x": 0.2, "angle": 45}]})"),
            "/walls/0/toe_x", {"expected a number in [0.5, 1], got 0.2"}),
        bad("SlopeLeavesThroughTheTop",
            patched(
                R"({"walls": [{"type": "slope", "min": [0.5, 0], "max": [1, 0.2], "toe_x": 0.5, "angle": 45}]})"),
            "/walls/0/angle", {"a slope that reaches x = max at or below the box's top"}),
        bad("WaveWithoutPaddle", patched(R"({"wave": {"H_over_d": 0.4, "depth": 0.3}})"), "/wave",
            {"a wall of motion \"wave_paddle\"", "found none in /walls"}),
        bad("PaddleWithoutWave",
            patched(
                R"({"walls": [{"type": "box", "min": [0, 0], "max": [0.1, 0.5], "motion": "wave_paddle"}]})"),
            "/wave", {"needs the wave it makes"}),
        bad("WaveTooHigh",
            patched(
                R"({"walls": [{"type": "box", "min": [0, 0], "max": [0.1, 0.5], "motion": "wave_paddle"}],
                        "wave": {"H_over_d": 0.9, "depth": 0.3}})"),
            "/wave/H_over_d", {"expected a number in [0.01, 0.78], got 0.9"}),
        bad("TwoPaddles",
            patched(
                R"({"walls": [{"type": "box", "min": [0, 0], "max": [0.05, 0.5], "motion": "wave_paddle"}, {"type": "box", "min": [0, 0], "max": [0.05, 0.5], "motion": "wave_paddle"}], "wave": {"H_over_d": 0.3, "depth": 0.3}})"),
            "/walls/1/motion", {"expected one \"wave_paddle\" wall, got a second"}),
        bad("PaddleWithBodies",
            patched(
                R"({"walls": [{"type": "box", "min": [0, 0], "max": [0.05, 0.5], "motion": "wave_paddle"}], "wave": {"H_over_d": 0.3, "depth": 0.3},
                        "bodies": [{"name": "b", "box": {"min": [0.5, 0.35], "max": [0.6, 0.45]}, "density_ratio": 0.5}]})"),
            "/bodies", {"expected no bodies in a scene with a moving wall"}),
        bad("PaddleSidewaysGravity",
            patched(
                R"({"walls": [{"type": "box", "min": [0, 0], "max": [0.05, 0.5], "motion": "wave_paddle"}], "wave": {"H_over_d": 0.3, "depth": 0.3},
                        "physics": {"g": [1.0, -9.81]}})"),
            "/physics/g", {"expected gravity along -y"}),
        bad("PaddleDepthNotTheWaters",
            patched(
                R"({"walls": [{"type": "box", "min": [0, 0], "max": [0.05, 0.5], "motion": "wave_paddle"}], "wave": {"H_over_d": 0.3, "depth": 0.25}})"),
            "/wave/depth",
            {"expected the still-water depth in front of the paddle, 0.3 m", "got 0.25"}),
        bad("PaddleWithNoWaterInFront",
            patched(
                R"({"walls": [{"type": "box", "min": [0.5, 0], "max": [0.55, 0.5], "motion": "wave_paddle"}],
                        "wave": {"H_over_d": 0.3, "depth": 0.3}})"),
            "/walls/0", {"expected fluid against the paddle's +x face"}),
        bad("BodyModelNotABool",
            patched(
                R"({"bodies": [{"name": "b", "box": {"min": [0.5, 0.35], "max": [0.6, 0.45]}, "density_ratio": 0.5, "hydrostatic": "yes"}]})"),
            "/bodies/0/hydrostatic", {"expected true or false, got \"yes\""}),
        bad("SpongeOfZeroLength",
            patched(R"({"sponge_layers": [{"start": 0.8, "end": 0.8, "rate": 10}]})"),
            "/sponge_layers/0/end", {"an x other than start (0.8 m)"}),
        bad("SpongeOutsideTheDomain",
            patched(R"({"sponge_layers": [{"start": 0.8, "end": 1.5, "rate": 10}]})"),
            "/sponge_layers/0/end", {"expected a number in [0, 1], got 1.5"}),
        bad("SpongeRateNotPositive",
            patched(R"({"sponge_layers": [{"start": 0.8, "end": 1.0, "rate": 0}]})"),
            "/sponge_layers/0/rate", {"expected a number > 0, got 0"}),
        bad("SpongeMissingRate", patched(R"({"sponge_layers": [{"start": 0.8, "end": 1.0}]})"),
            "/sponge_layers/0/rate", {"missing required key 'rate'"}),
        bad("SpongeAlongZIn2d",
            patched(R"({"sponge_layers": [{"axis": "z", "start": 0.1, "end": 0.2, "rate": 10}]})"),
            "/sponge_layers/0/axis",
            {"\"x\" or \"y\" in a 2D scene", "needs \"dimension\": 3", "got \"z\""}),
        bad("SpongeAlongYOutsideTheDomain",
            patched(R"({"sponge_layers": [{"axis": "y", "start": 0.5, "end": 0.8, "rate": 10}]})"),
            "/sponge_layers/0/end", {"expected a number in [0, 0.6], got 0.8"}),
        bad("SpongeAlongYOfZeroLength",
            patched(R"({"sponge_layers": [{"axis": "y", "start": 0.5, "end": 0.5, "rate": 10}]})"),
            "/sponge_layers/0/end", {"a y other than start (0.5 m)"}),
    };
}

}  // namespace isph::scene_test
