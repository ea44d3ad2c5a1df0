// Golden images of four tiny scenes through the whole pipeline (scene -> solver -> OSMesa ->
// PNG): still water, a dam break after the impact on the far wall, a floating body, and the 3D
// dam break onto a box (SPHERIC Test 2) cut through the box's mid-plane.
// Each scene is run twice with one thread and once with two: all three must give identical
// frames (determinism), and the frames must match the hashes stored in tests/golden/scenes.json,
// which records the GL renderer they were made with. The last frame of each scene is kept as a
// PNG beside the scene file, so that a mismatch can show where the pixels changed (diff heat map
// written next to the actual frames).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app_test_util.hpp"
#include "render/image_compare.hpp"
#include "render/image_hash.hpp"
#include "render/png_writer.hpp"

namespace isph::golden_scenes_test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using testing::fresh_dir;
using testing::quoted;
using testing::run_isph;

const fs::path kGoldenDir = fs::path(ISPH_SOURCE_DIR) / "tests" / "golden";
const fs::path kGoldenFile = kGoldenDir / "scenes.json";
constexpr const char* kRegenerate =
    "ISPH_UPDATE_GOLDEN=1 <build>/tests/isph_app_tests --gtest_filter='*GoldenScenes*'";

bool update_requested() {
    const char* v = std::getenv("ISPH_UPDATE_GOLDEN");
    return v != nullptr && std::string(v) == "1";
}

struct SceneRun {
    int exit_code = -1;
    std::string err;
    std::vector<std::string> frame_names, frame_hashes;  // sorted by name
    std::string renderer;
    fs::path frames_dir;
};

SceneRun run_scene(const fs::path& dir, const fs::path& scene, int threads) {
    const fs::path out = dir / "out";
    const testing::CommandResult r =
        run_isph(dir, quoted(scene.string()) + " --out " + quoted(out.string()) + " --threads " +
                          std::to_string(threads) + " --quiet");
    SceneRun run;
    run.exit_code = r.exit_code;
    run.err = r.err;
    run.frames_dir = out / "frames";
    std::ifstream in(out / "run.json");
    if (in) run.renderer = json::parse(in).value("renderer", "");
    std::map<std::string, fs::path> frames;
    if (fs::is_directory(run.frames_dir))
        for (const fs::directory_entry& e : fs::directory_iterator(run.frames_dir))
            if (e.path().extension() == ".png") frames[e.path().filename().string()] = e.path();
    for (const auto& [name, path] : frames) {
        run.frame_names.push_back(name);
        run.frame_hashes.push_back(render::image_hash(render::read_png(path.string())));
    }
    return run;
}

class GoldenScenes : public ::testing::TestWithParam<std::string> {};

TEST_P(GoldenScenes, FramesAreDeterministicAndMatchTheGoldenHashes) {
    const std::string name = GetParam();
    const fs::path scene = kGoldenDir / "scenes" / (name + ".json");
    const fs::path base = fresh_dir("golden_" + name + "_" + std::to_string(::getpid()));
    fs::create_directories(base / "a");
    fs::create_directories(base / "b");
    fs::create_directories(base / "c");

    const SceneRun a = run_scene(base / "a", scene, 1);
    ASSERT_EQ(a.exit_code, 0) << a.err;
    ASSERT_GE(a.frame_hashes.size(), 3u) << "expected the frames of t = 0 and later outputs";
    const SceneRun b = run_scene(base / "b", scene, 1);
    const SceneRun c = run_scene(base / "c", scene, 2);
    ASSERT_EQ(b.exit_code, 0) << b.err;
    ASSERT_EQ(c.exit_code, 0) << c.err;
    EXPECT_EQ(a.frame_names, b.frame_names);
    EXPECT_EQ(a.frame_hashes, b.frame_hashes) << "two runs with one thread differ";
    EXPECT_EQ(a.frame_names, c.frame_names);
    EXPECT_EQ(a.frame_hashes, c.frame_hashes) << "1 and 2 threads differ";

    const fs::path golden_png = kGoldenDir / "scenes" / (name + ".png");
    const fs::path last_frame = a.frames_dir / a.frame_names.back();
    if (update_requested()) {
        json all = json::object();
        if (std::ifstream in(kGoldenFile); in) all = json::parse(in);
        all[name] = {
            {"scene", "tests/golden/scenes/" + name + ".json"},
            {"frames", a.frame_names},
            {"frame_hashes", a.frame_hashes},
            {"last_frame_png", "tests/golden/scenes/" + name + ".png"},
            {"renderer", a.renderer},
            {"hash_algorithm", "FNV-1a 64 over width, height, RGBA bytes (render/image_hash.hpp)"},
            {"regenerate", kRegenerate}};
        std::ofstream(kGoldenFile) << all.dump(2) << "\n";
        fs::copy_file(last_frame, golden_png, fs::copy_options::overwrite_existing);
        std::printf("[ golden ] %s: %zu frames, renderer %s\n", name.c_str(), a.frame_hashes.size(),
                    a.renderer.c_str());
        return;
    }

    std::ifstream in(kGoldenFile);
    ASSERT_TRUE(in) << "missing " << kGoldenFile << "; create it with: " << kRegenerate;
    const json all = json::parse(in);
    ASSERT_TRUE(all.contains(name))
        << name << " is not in " << kGoldenFile << "; add it with: " << kRegenerate;
    const json& g = all.at(name);
    const std::string want_renderer = g.at("renderer");
    if (want_renderer != a.renderer) {
        GTEST_SKIP() << "golden frames of " << name << " were made with renderer '" << want_renderer
                     << "' but this is '" << a.renderer
                     << "': pixels may legitimately differ (determinism was checked). Compare "
                        "by eye with isph-compare, then regenerate with: "
                     << kRegenerate;
    }
    const std::vector<std::string> want_names = g.at("frames");
    const std::vector<std::string> want_hashes = g.at("frame_hashes");
    EXPECT_EQ(a.frame_names, want_names);
    if (a.frame_hashes == want_hashes) return;
    // say which frames changed, and show how the last one changed
    std::string changed;
    for (std::size_t k = 0; k < a.frame_hashes.size() && k < want_hashes.size(); ++k)
        if (a.frame_hashes[k] != want_hashes[k]) changed += " " + a.frame_names[k];
    const render::Image want = render::read_png(golden_png.string());
    const render::Image got = render::read_png(last_frame.string());
    const render::CompareResult cmp = render::compare_images(want, got, render::CompareOptions{});
    const fs::path diff_png = base / ("diff_" + a.frame_names.back());
    if (cmp.diff.width > 0) render::write_png(cmp.diff, diff_png.string());
    ADD_FAILURE() << name << ": frames differ from the golden hashes:" << changed << "\n"
                  << render::summary_line(cmp, golden_png.string(), last_frame.string()) << "\n"
                  << "actual frames: " << a.frames_dir << "\n"
                  << "diff heat map of the last frame: " << diff_png << "\n"
                  << "If the change is intended, regenerate with: " << kRegenerate;
}

INSTANTIATE_TEST_SUITE_P(Scenes, GoldenScenes,
                         ::testing::Values("still_water", "dam_break", "floating_body",
                                           "dam_break_3d_box"),
                         [](const ::testing::TestParamInfo<std::string>& p) { return p.param; });

}  // namespace
}  // namespace isph::golden_scenes_test
