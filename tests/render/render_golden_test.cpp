// Golden image hash for the synthetic basic frame (LAMMPS-style: the file carries the hash,
// the renderer it was made with and how to regenerate it). Visual correctness is checked with
// tolerances in gl_renderer_test.cpp; this test only says "the pixels changed".
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>

#include "render/gl_renderer.hpp"
#include "render/image_hash.hpp"
#include "render/png_writer.hpp"
#include "test_frames.hpp"
#include "test_paths.hpp"

namespace isph::render::render_golden_test {
namespace {

const std::string kGoldenPath = std::string(ISPH_SOURCE_DIR) + "/tests/golden/render_basic.json";
constexpr const char* kRegenerate =
    "ISPH_UPDATE_GOLDEN=1 <build>/tests/isph_render_tests --gtest_filter='RenderGolden.*'";

bool update_requested() {
    const char* v = std::getenv("ISPH_UPDATE_GOLDEN");
    return v != nullptr && std::string(v) == "1";
}

TEST(RenderGolden, BasicFrameMatchesStoredHash) {
    GlRenderer renderer(160, 96);
    const Image image = renderer.draw(testing::basic_frame());
    const std::string hash = image_hash(image);
    const std::string actual_png = testing::output_path("render_basic_actual.png");

    if (update_requested()) {
        nlohmann::ordered_json golden = {
            {"test", "RenderGolden.BasicFrameMatchesStoredHash"},
            {"frame", "tests/render/test_frames.hpp basic_frame(), 160x96"},
            {"hash", hash},
            {"hash_algorithm", "FNV-1a 64 over width, height, RGBA bytes (render/image_hash.hpp)"},
            {"renderer", renderer.renderer_string()},
            {"tolerance", "exact; compared only when the renderer string matches"},
            {"regenerate", kRegenerate},
        };
        std::ofstream(kGoldenPath) << golden.dump(2) << "\n";
        write_png(image, actual_png);
        std::printf("[ golden ] wrote %s (hash %s, renderer %s)\n", kGoldenPath.c_str(),
                    hash.c_str(), renderer.renderer_string().c_str());
        return;
    }

    std::ifstream in(kGoldenPath);
    ASSERT_TRUE(in) << "missing " << kGoldenPath << "; create it with: " << kRegenerate;
    const nlohmann::json golden = nlohmann::json::parse(in);
    const std::string want_hash = golden.at("hash");
    const std::string want_renderer = golden.at("renderer");
    if (want_renderer != renderer.renderer_string()) {
        GTEST_SKIP() << "golden hash was made with renderer '" << want_renderer << "' but this is '"
                     << renderer.renderer_string()
                     << "'; pixels may legitimately differ. Regenerate with: " << kRegenerate;
    }
    if (hash != want_hash) {
        write_png(image, actual_png);
        FAIL() << "basic frame hash " << hash << " != golden " << want_hash << " (renderer '"
               << renderer.renderer_string() << "').\n"
               << "The rendered image is at " << actual_png << ".\n"
               << "If the change is intended, regenerate with: " << kRegenerate;
    }
}

}  // namespace
}  // namespace isph::render::render_golden_test
