// Tests of scene/time_solver_sections.cpp: the time span and the PPE solver.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "scene_test_util.hpp"
#include "sim/scene/scene_builder.hpp"
#include "sim/scene/scene_loader.hpp"

namespace isph::scene_test::time_solver_sections_test {
namespace {

// amg_reuse unset: 20 solves a hierarchy without bodies, 10 with (default_amg_reuse); a scene's
// own value is kept
TEST(SceneLoader, AmgReuseDefaultsBySceneAndKeepsANamedValue) {
    const SceneSpec plain = parse_scene_text(kMinimal2d, "plain.json");
    EXPECT_EQ(make_params<2>(plain).ppe.amg_reuse, 20);
    const std::string body =
        R"("bodies": [{"name": "b", "box": {"min": [0.5, 0.35], "max": [0.6, 0.45]}, "density_ratio": 0.5}])";
    const SceneSpec with_body = parse_scene_text(patched("{" + body + "}"), "body.json");
    EXPECT_EQ(make_params<2>(with_body).ppe.amg_reuse, 10);
    const SceneSpec named =
        parse_scene_text(patched(R"({"solver": {"amg_reuse": 7}})"), "named.json");
    EXPECT_EQ(named.solver.amg_reuse, 7);
    EXPECT_EQ(make_params<2>(named).ppe.amg_reuse, 7);
    const SceneSpec named_body = parse_scene_text(
        patched("{" + body + R"(, "solver": {"amg_reuse": 30}})"), "named_body.json");
    EXPECT_EQ(make_params<2>(named_body).ppe.amg_reuse, 30);
}

}  // namespace
}  // namespace isph::scene_test::time_solver_sections_test

// declared in scene_test_util.hpp, collected by scene_loader_test.cpp
namespace isph::scene_test {

// time and solver keys
std::vector<BadScene> bad_time_solver_scenes() {
    return {
        bad("OutputIntervalAfterEnd", patched(R"({"time": {"end": 1, "output_interval": 2}})"),
            "/time/output_interval", {"expected a number <= time.end = 1, got 2"}),
        bad("MissingTimeEnd", patched(R"({"time": {"end": null}})"), "/time/end",
            {"missing required key 'end'"}),
        bad("UnknownSolverType", patched(R"({"solver": {"type": "cg"}})"), "/solver/type",
            {"expected one of \"jacobi-pcg\", \"ic-pcg\", \"amg-pcg\", \"cholmod\", got \"cg\""}),
        bad("AmgReuseZero", patched(R"({"solver": {"amg_reuse": 0}})"), "/solver/amg_reuse",
            {"expected an integer", "got 0"}),
        bad("UnknownAmgCycle", patched(R"({"solver": {"amg_cycle": "w-cycle"}})"),
            "/solver/amg_cycle", {"expected one of \"threaded\", \"hypre\", got \"w-cycle\""}),
        bad("ToleranceTooLoose", patched(R"({"solver": {"tolerance": 0.1}})"), "/solver/tolerance",
            {"expected a number in (0, 0.01], got 0.1"}),
    };
}

}  // namespace isph::scene_test
