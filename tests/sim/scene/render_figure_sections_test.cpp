// Tests of scene/render_figure_sections.cpp: the render section (with the 3D camera and clip
// plane) and the figure block, which takes its defaults from it.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "scene_test_util.hpp"
#include "sim/scene/scene_loader.hpp"

namespace isph::scene_test::render_figure_sections_test {
namespace {

TEST(SceneLoader, FigureBlockTakesTheRenderDefaults) {
    const SceneSpec s = parse_scene_text(
        patched(R"({"name": "fig", "render": {"colormap": "jet", "range": [0, 500]},
                    "figure": {"times": [0, 0.5, 1.0], "columns": 3}})"),
        "fig.json", {});
    ASSERT_TRUE(s.figure.present);
    EXPECT_EQ(s.figure.times, (std::vector<double>{0, 0.5, 1.0}));
    EXPECT_EQ(s.figure.columns, 3);
    EXPECT_EQ(s.figure.title, "fig");
    EXPECT_EQ(s.figure.width_px, 2400);
    EXPECT_EQ(s.figure.colormap, "jet");
    EXPECT_EQ(s.figure.color_by, "pressure");
    EXPECT_FALSE(s.figure.auto_range);
    EXPECT_DOUBLE_EQ(s.figure.vmax, 500.0);
    EXPECT_FALSE(parse_scene_text(kMinimal2d, "m.json", {}).figure.present);
}

// ---- render.camera and render.clip (the 3D view) ------------------------------------------------

TEST(SceneLoader, CameraAndClipOfA3dScene) {
    const SceneSpec none = parse_scene_text(kMinimal3d, "a.json");
    EXPECT_FALSE(none.render.has_camera);
    EXPECT_FALSE(none.render.has_clip);
    const SceneSpec s = parse_scene_text(
        patched_3d(R"({"render": {"camera": {"eye": [2, 1, 3], "target": [0.5, 0.3, 0.2],
                                             "up": [0, 0, 1], "fov": 45},
                                  "clip": {"point": [0.5, 0.3, 0.2], "normal": [0, 0, 1]}}})"),
        "a.json");
    EXPECT_TRUE(s.render.has_camera);
    EXPECT_EQ(s.render.camera_eye, (Vec3d{2, 1, 3}));
    EXPECT_EQ(s.render.camera_target, (Vec3d{0.5, 0.3, 0.2}));
    EXPECT_EQ(s.render.camera_up, (Vec3d{0, 0, 1}));
    EXPECT_DOUBLE_EQ(s.render.camera_fov, 45.0);
    EXPECT_TRUE(s.render.has_clip);
    EXPECT_EQ(s.render.clip_point, (Vec3d{0.5, 0.3, 0.2}));
    EXPECT_EQ(s.render.clip_normal, (Vec3d{0, 0, 1}));
    // up and fov have defaults: +y and 30 degrees
    const SceneSpec d = parse_scene_text(
        patched_3d(R"({"render": {"camera": {"eye": [2, 1, 3], "target": [0, 0, 0]}}})"), "a.json");
    EXPECT_EQ(d.render.camera_up, (Vec3d{0, 1, 0}));
    EXPECT_DOUBLE_EQ(d.render.camera_fov, 30.0);
}

std::vector<BadScene> bad_view_scenes() {
    return {
        bad("CameraIn2dScene",
            patched(R"({"render": {"camera": {"eye": [1, 1, 1], "target": [0, 0, 0]}}})"),
            "/render/camera", {"expected no \"camera\" in a 2D scene", "for 3D scenes"}),
        bad("ClipIn2dScene",
            patched(R"({"render": {"clip": {"point": [0, 0, 0], "normal": [0, 0, 1]}}})"),
            "/render/clip", {"expected no \"clip\" in a 2D scene"}),
        bad("CameraWithoutEye", patched_3d(R"({"render": {"camera": {"target": [0, 0, 0]}}})"),
            "/render/camera/eye", {"missing required key 'eye'"}),
        bad("CameraEyeOfTwoNumbers",
            patched_3d(R"({"render": {"camera": {"eye": [1, 2], "target": [0, 0, 0]}}})"),
            "/render/camera/eye", {"expected an array of 3 numbers"}),
        bad("CameraEyeIsTarget",
            patched_3d(R"({"render": {"camera": {"eye": [1, 1, 1], "target": [1, 1, 1]}}})"),
            "/render/camera/target",
            {"expected a target different from the eye [1, 1, 1], got the same point"}),
        bad("CameraEyeIsTargetInSinglePrecision",
            patched_3d(
                R"({"render": {"camera": {"eye": [1, 1, 1], "target": [1, 1, 1.00000001]}}})"),
            "/render/camera/target", {"expected a target different from the eye"}),
        bad("CameraUpAlongTheView",
            patched_3d(R"({"render": {"camera": {"eye": [0, 2, 0], "target": [0, 0, 0]}}})"),
            "/render/camera/up",
            {"not parallel to the view direction target - eye = [0, -2, 0], got [0, 1, 0]"}),
        bad("CameraUpZero",
            patched_3d(
                R"({"render": {"camera": {"eye": [1, 2, 3], "target": [0, 0, 0], "up": [0, 0, 0]}}})"),
            "/render/camera/up", {"expected an up direction that is non-zero"}),
        bad("CameraFovTooWide",
            patched_3d(
                R"({"render": {"camera": {"eye": [1, 2, 3], "target": [0, 0, 0], "fov": 180}}})"),
            "/render/camera/fov", {"expected a number in (0, 180), got 180"}),
        bad("CameraFovZero",
            patched_3d(
                R"({"render": {"camera": {"eye": [1, 2, 3], "target": [0, 0, 0], "fov": 0}}})"),
            "/render/camera/fov", {"expected a number in (0, 180), got 0"}),
        bad("CameraUnknownKey",
            patched_3d(
                R"({"render": {"camera": {"eye": [1, 2, 3], "target": [0, 0, 0], "fovy": 40}}})"),
            "/render/camera/fovy", {"unknown key 'fovy'"}),
        bad("ClipNormalZero",
            patched_3d(R"({"render": {"clip": {"point": [0, 0, 0], "normal": [0, 0, 0]}}})"),
            "/render/clip/normal", {"expected a non-zero normal", "got [0,0,0]"}),
        bad("ClipWithoutPoint", patched_3d(R"({"render": {"clip": {"normal": [0, 0, 1]}}})"),
            "/render/clip/point", {"missing required key 'point'"}),
    };
}

INSTANTIATE_TEST_SUITE_P(SceneLoaderView3d, BadSceneTest, ::testing::ValuesIn(bad_view_scenes()),
                         [](const ::testing::TestParamInfo<BadScene>& info) {
                             return info.param.label;
                         });

}  // namespace
}  // namespace isph::scene_test::render_figure_sections_test

// declared in scene_test_util.hpp, collected by scene_loader_test.cpp
namespace isph::scene_test {

// render and figure keys
std::vector<BadScene> bad_render_figure_scenes() {
    return {
        bad("UnknownColormap", patched(R"({"render": {"colormap": "rainbow"}})"),
            "/render/colormap",
            {"expected one of \"viridis\", \"cividis\", \"jet\", got \"rainbow\""}),
        bad("UnknownColorBy", patched(R"({"render": {"color_by": "vorticity"}})"),
            "/render/color_by", {"\"pressure\"", "\"velocity\""}),
        bad("WidthNotAnInteger", patched(R"({"render": {"width": 640.5}})"), "/render/width",
            {"expected an integer in [16, 8192], got 640.5"}),
        bad("RangeNotIncreasing", patched(R"({"render": {"range": [5, 1]}})"), "/render/range",
            {"expected [vmin, vmax] with vmin < vmax, got [5,1]"}),
        bad("FigureTimeNotAnOutputTime", patched(R"({"figure": {"times": [0.1, 0.125]}})"),
            "/figure/times",
            {"each a multiple of time.output_interval = 0.05", "entry 1 is 0.125"}),
        bad("FigureTimesNotAscending", patched(R"({"figure": {"times": [0.2, 0.1]}})"),
            "/figure/times", {"ascending output times >= 0"}),
        bad("FigureTimeNegative", patched(R"({"figure": {"times": [-0.05]}})"), "/figure/times",
            {"entry 0 is -0.05"}),
        bad("FigureTimeAfterTheEnd", patched(R"({"figure": {"times": [0.5, 1.0, 1.5]}})"),
            "/figure/times",
            {"expected ascending output times in [0, time.end = 1] [s] (entry 2 is 1.5; to stop a "
             "run early, --end-time leaves the later panels out)"}),
        // time.end shortened on the command line: the panels must still lie within it
        BadScene{.label = "FigureTimeAfterAnEndSetOnTheCommandLine",
                 .text = patched(R"({"figure": {"times": [0.5, 1.0]}})"),
                 .overrides = {"time.end=0.75"},
                 .file = "bad.json",
                 .pointer = "/figure/times",
                 .expected = {"time.end = 0.75] [s] (entry 1 is 1.0;"}},
        bad("FigureBadRange", patched(R"({"figure": {"times": [0.5], "range": [3, 1]}})"),
            "/figure/range", {"[vmin, vmax] with vmin < vmax"}),
    };
}

}  // namespace isph::scene_test
