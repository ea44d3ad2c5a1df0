// A scene too big for the machine is refused before its particles are allocated: exit 2, the
// file, /d0, and how much it needs against how much there is.
#include "app/machine_limits.hpp"

#include <gtest/gtest.h>

#include "app_test_util.hpp"
#include "sim/scene/scene_loader.hpp"

namespace isph::machine_limits_test {
namespace {

TEST(MachineLimits, RefusesAScenePastTheAvailableMemoryAndSaysHowMuchItNeeds) {
    const SceneSpec spec = parse_scene_text(testing::kTinyStillWater, "tiny.json");
    EXPECT_NO_THROW(check_scene_fits(spec, 1e9));
    EXPECT_NO_THROW(check_scene_fits(spec, std::nullopt));
    try {
        check_scene_fits(spec, 1e3);
        FAIL() << "1 kB cannot hold a scene";
    } catch (const InputError& e) {
        const std::string m = e.what();
        EXPECT_EQ(e.pointer(), "/d0");
        EXPECT_NE(m.find("tiny.json"), std::string::npos) << m;
        EXPECT_NE(m.find("needs about"), std::string::npos) << m;
        EXPECT_NE(m.find("available"), std::string::npos) << m;
    }
}

TEST(MachineLimits, ThisMachineReportsItsMemory) {
    const std::optional<double> a = available_memory_bytes();
    ASSERT_TRUE(a.has_value());  // Linux: /proc/meminfo
    EXPECT_GT(*a, 1e8);
    EXPECT_LT(*a, 1e15);
}

TEST(MachineLimits, TheCliRefusesAHugeSceneWithExitTwoBeforeAllocating) {
    const std::filesystem::path dir = testing::fresh_dir("too_big");
    testing::write_text(dir / "scene.json", testing::kTinyStillWater);
    for (const char* d0 : {"1e-5", "1e-200"}) {
        const testing::CommandResult r = testing::run_isph(
            dir, testing::quoted((dir / "scene.json").string()) + " --out " +
                     testing::quoted((dir / "out").string()) + " --set d0=" + d0 + " --quiet");
        EXPECT_EQ(r.exit_code, 2) << d0 << ": " << r.err;
        EXPECT_NE(r.err.find("/d0"), std::string::npos) << r.err;
        EXPECT_NE(r.err.find("particles"), std::string::npos) << r.err;
    }
}

}  // namespace
}  // namespace isph::machine_limits_test
