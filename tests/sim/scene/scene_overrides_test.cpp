// Tests of scene/scene_overrides.cpp: --set overrides are applied before validation, and a
// malformed one, or a bad value it sets, is an InputError that says so.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "scene_test_util.hpp"
#include "sim/scene/scene_loader.hpp"

namespace isph::scene_test::scene_overrides_test {
namespace {

TEST(SceneLoader, OverridesAreAppliedBeforeValidation) {
    const SceneSpec s = parse_scene_text(kMinimal2d, "minimal.json",
                                         {"time.end=2.5",             // number
                                          "name=dam_break",           // not JSON: a string
                                          "fluid.0.velocity=[1, 0]",  // array index + JSON array
                                          "fluid.0.box.max.1=0.2",    // into a vector
                                          "render.colormap=\"cividis\"",  // creates "render"
                                          "output.video=false"});
    EXPECT_DOUBLE_EQ(s.time.end, 2.5);
    EXPECT_EQ(s.name, "dam_break");
    EXPECT_EQ(s.fluid[0].velocity, (Vec3d{1, 0, 0}));
    EXPECT_EQ(s.fluid[0].box.max, (Vec3d{0.4, 0.2, 0}));
    EXPECT_EQ(s.render.colormap, "cividis");
    EXPECT_FALSE(s.output.video);
}

}  // namespace
}  // namespace isph::scene_test::scene_overrides_test

// declared in scene_test_util.hpp, collected by scene_loader_test.cpp
namespace isph::scene_test {

// malformed overrides (source "--set") and bad values they set
std::vector<BadScene> bad_override_scenes() {
    return {
        bad_set("OverrideWithoutEquals", "time.end", "--set", "",
                {"--set: override 'time.end': malformed"}),
        bad_set("OverrideEmptyPath", "=3", "--set", "", {"override '=3': malformed"}),
        bad_set("OverrideEmptySegment", "time..end=3", "--set", "", {"empty path segment"}),
        bad_set("OverrideIndexPastEnd", "fluid.3.velocity=[0,0]", "--set", "/fluid",
                {"override 'fluid.3.velocity=[0,0]'", "past the end of the array (1 entry)"}),
        bad_set("OverrideIntoNumber", "d0.x=1", "--set", "/d0", {"cannot set 'x'"}),
        bad_set("OverrideOfUnknownKey", "physics.rh0=1000", "bad.json", "/physics/rh0",
                {"unknown key 'rh0' (did you mean 'rho0'?)", "(set by --set 'physics.rh0=1000')"}),
        bad_set("OverrideWithBadValue", "time.end=-1", "bad.json", "/time/end",
                {"expected a number > 0, got -1"}),
    };
}

}  // namespace isph::scene_test
