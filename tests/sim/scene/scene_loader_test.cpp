// Tests of scene/scene_loader.cpp: a valid scene gives the documented SceneSpec, the scenes of
// the repository and of docs/scenes.md load, files are read and named in errors, and every bad
// scene of every section (the lists of the *_sections_test.cpp files and
// scene_overrides_test.cpp) gives an InputError naming the file, the JSON pointer and the
// expectation.
#include "sim/scene/scene_loader.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "scene_test_util.hpp"

namespace isph::scene_test::scene_loader_test {
namespace {

TEST(SceneLoader, MinimalSceneGivesDocumentedDefaults) {
    const SceneSpec s = parse_scene_text(kMinimal2d, "scenes/small/minimal.json");
    EXPECT_EQ(s.source, "scenes/small/minimal.json");
    EXPECT_EQ(s.name, "minimal");  // the file stem
    EXPECT_EQ(s.description, "");
    EXPECT_EQ(s.dimension, 2);
    EXPECT_EQ(s.domain.min, (Vec3d{0, 0, 0}));
    EXPECT_EQ(s.domain.max, (Vec3d{1, 0.6, 0}));
    EXPECT_DOUBLE_EQ(s.d0, 0.01);
    ASSERT_EQ(s.fluid.size(), 1u);
    EXPECT_EQ(s.fluid[0].box.min, (Vec3d{0, 0, 0}));
    EXPECT_EQ(s.fluid[0].box.max, (Vec3d{0.4, 0.3, 0}));
    EXPECT_EQ(s.fluid[0].velocity, (Vec3d{0, 0, 0}));
    EXPECT_TRUE(s.walls.empty());

    EXPECT_DOUBLE_EQ(s.physics.rho0, 1000.0);
    EXPECT_DOUBLE_EQ(s.physics.nu, 1.0e-6);
    EXPECT_EQ(s.physics.g, (Vec3d{0, -9.81, 0}));
    EXPECT_DOUBLE_EQ(s.physics.alpha, 0.0);
    EXPECT_DOUBLE_EQ(s.physics.h_over_d0, 1.3);

    EXPECT_EQ(s.method.preset, "stabilised");
    EXPECT_FALSE(s.method.wall_pressure.has_value());
    EXPECT_FALSE(s.method.pressure_gradient.has_value());
    EXPECT_FALSE(s.method.laplacian_correction.has_value());
    EXPECT_FALSE(s.method.free_surface.has_value());
    EXPECT_FALSE(s.method.shifting.has_value());

    EXPECT_DOUBLE_EQ(s.time.end, 1.0);
    EXPECT_DOUBLE_EQ(s.time.output_interval, 0.05);
    EXPECT_DOUBLE_EQ(s.time.cfl, 0.2);
    EXPECT_DOUBLE_EQ(s.time.dt_max, 1.0);

    EXPECT_EQ(s.solver.type, PpeSolver::AmgPcg);
    EXPECT_FALSE(s.solver.amg_reuse.has_value());
    EXPECT_FALSE(s.solver.tolerance.has_value());
    EXPECT_EQ(s.solver.max_iterations, 10000);

    EXPECT_TRUE(s.probes.empty());
    EXPECT_EQ(s.render.width, 960);
    EXPECT_EQ(s.render.height, 540);
    EXPECT_EQ(s.render.colormap, "viridis");
    EXPECT_TRUE(s.render.auto_range);
    EXPECT_EQ(s.render.fps, 25);
    EXPECT_FALSE(s.render.has_view);
    EXPECT_TRUE(s.output.frames);
    EXPECT_TRUE(s.output.video);
    EXPECT_TRUE(s.output.particles);
}

TEST(SceneLoader, FullSceneReadsEverySection) {
    const std::string text = R"({
      "name": "tank_test", "description": "every section",
      "dimension": 2,
      "domain": {"min": [-0.1, -0.1], "max": [1.1, 1.0]},
      "d0": 0.02,
      "fluid": [{"box": {"min": [0, 0], "max": [0.5, 0.4]}, "velocity": [0.5, 0]}],
      "walls": [{"type": "tank", "min": [0, 0], "max": [1, 0.8]},
                {"type": "box", "min": [0.6, 0], "max": [0.7, 0.1]}],
      "physics": {"rho0": 998, "nu": 0, "g": [0, -9.8], "alpha": 0.1, "h_over_d0": 1.5},
      "method": {"preset": "paper", "wall_pressure": "ppe_unknowns",
                 "pressure_gradient": "symmetric", "laplacian_correction": false,
                 "free_surface": {"criterion": "density", "threshold": 0.9},
                 "shifting": {"enabled": false, "coefficient": 1.5, "max_fraction": 0.1},
                 "collision": {"enabled": true, "distance": 0.5, "restitution": 0.4},
                 "surface_pressure": "half_spacing",
                 "velocity_filter": {"enabled": false, "coefficient": 0.3, "interval": 3}},
      "sponge_layers": [{"start": 0.8, "end": 1.0, "rate": 12.5}],
      "time": {"end": 2, "output_interval": 0.1, "cfl": 0.25, "dt_max": 1e-3},
      "solver": {"type": "jacobi-pcg", "tolerance": 1e-8, "max_iterations": 500},
      "probes": [{"type": "pressure", "name": "p_floor", "at": [0.9, 0.01]},
                 {"type": "surface_height", "name": "gauge-1", "x": 0.25},
                 {"type": "front", "name": "front"}],
      "render": {"width": 640, "height": 360, "colormap": "jet", "range": [0, 4000],
                 "fps": 30, "view": {"min": [0, 0], "max": [1, 0.8]}},
      "output": {"frames": false, "video": true, "particles": false}
    })";
    const SceneSpec s = parse_scene_text(text, "full.json");
    EXPECT_EQ(s.name, "tank_test");
    EXPECT_EQ(s.description, "every section");
    EXPECT_EQ(s.fluid[0].velocity, (Vec3d{0.5, 0, 0}));
    ASSERT_EQ(s.walls.size(), 2u);
    EXPECT_EQ(s.walls[0].type, "tank");
    EXPECT_EQ(s.walls[1].type, "box");
    EXPECT_EQ(s.walls[1].box.max, (Vec3d{0.7, 0.1, 0}));
    EXPECT_DOUBLE_EQ(s.physics.rho0, 998);
    EXPECT_DOUBLE_EQ(s.physics.nu, 0);
    EXPECT_EQ(s.physics.g, (Vec3d{0, -9.8, 0}));
    EXPECT_DOUBLE_EQ(s.physics.h_over_d0, 1.5);
    EXPECT_EQ(s.method.preset, "paper");
    EXPECT_EQ(s.method.wall_pressure, "ppe_unknowns");
    EXPECT_EQ(s.method.pressure_gradient, "symmetric");
    EXPECT_EQ(s.method.laplacian_correction, false);
    ASSERT_TRUE(s.method.free_surface.has_value());
    EXPECT_EQ(s.method.free_surface->criterion, "density");
    EXPECT_DOUBLE_EQ(s.method.free_surface->threshold, 0.9);
    ASSERT_TRUE(s.method.shifting.has_value());
    EXPECT_FALSE(s.method.shifting->enabled);
    EXPECT_DOUBLE_EQ(s.method.shifting->coefficient, 1.5);
    EXPECT_DOUBLE_EQ(s.method.shifting->max_fraction, 0.1);
    ASSERT_TRUE(s.method.collision.has_value());
    EXPECT_TRUE(s.method.collision->enabled);
    EXPECT_DOUBLE_EQ(s.method.collision->distance, 0.5);
    EXPECT_DOUBLE_EQ(s.method.collision->restitution, 0.4);
    EXPECT_EQ(s.method.surface_pressure, "half_spacing");
    ASSERT_TRUE(s.method.velocity_filter.has_value());
    EXPECT_FALSE(s.method.velocity_filter->enabled);  // not the defaults (true, 0.4, 4)
    EXPECT_DOUBLE_EQ(s.method.velocity_filter->coefficient, 0.3);
    EXPECT_EQ(s.method.velocity_filter->interval, 3);  // not the default 4
    ASSERT_EQ(s.sponge_layers.size(), 1u);
    EXPECT_DOUBLE_EQ(s.sponge_layers[0].start, 0.8);
    EXPECT_DOUBLE_EQ(s.sponge_layers[0].end, 1.0);
    EXPECT_DOUBLE_EQ(s.sponge_layers[0].rate, 12.5);
    EXPECT_DOUBLE_EQ(s.time.cfl, 0.25);
    EXPECT_DOUBLE_EQ(s.time.dt_max, 1e-3);
    EXPECT_DOUBLE_EQ(s.solver.tolerance.value_or(0), 1e-8);
    EXPECT_EQ(s.solver.max_iterations, 500);
    ASSERT_EQ(s.probes.size(), 3u);
    EXPECT_EQ(s.probes[0].type, "pressure");
    EXPECT_EQ(s.probes[0].at, (Vec3d{0.9, 0.01, 0}));
    EXPECT_EQ(s.probes[1].name, "gauge-1");
    EXPECT_DOUBLE_EQ(s.probes[1].x, 0.25);
    EXPECT_EQ(s.probes[2].type, "front");
    EXPECT_EQ(s.render.width, 640);
    EXPECT_EQ(s.render.colormap, "jet");
    EXPECT_FALSE(s.render.auto_range);
    EXPECT_DOUBLE_EQ(s.render.vmax, 4000);
    EXPECT_EQ(s.render.fps, 30);
    EXPECT_TRUE(s.render.has_view);
    EXPECT_EQ(s.render.view.max, (Vec3d{1, 0.8, 0}));
    EXPECT_FALSE(s.output.frames);
    EXPECT_FALSE(s.output.particles);
}

TEST(SceneLoader, ScenesInTheRepositoryLoad) {
    // every checked-in scene must stay valid as the schema evolves
    const std::filesystem::path dir = std::filesystem::path(ISPH_SOURCE_DIR) / "scenes";
    if (!std::filesystem::exists(dir)) GTEST_SKIP() << "no scenes/ directory";
    for (const auto& entry : std::filesystem::recursive_directory_iterator(dir)) {
        if (entry.path().extension() != ".json") continue;
        SCOPED_TRACE(entry.path().string());
        EXPECT_NO_THROW(load_scene(entry.path().string()));
    }
}

TEST(SceneLoader, ExamplesInTheDocsLoad) {
    // every ```json block of docs/scenes.md is a complete, valid scene
    const std::filesystem::path doc = std::filesystem::path(ISPH_SOURCE_DIR) / "docs/scenes.md";
    std::ifstream in(doc);
    ASSERT_TRUE(in) << doc;
    std::stringstream text;
    text << in.rdbuf();
    const std::string md = text.str();
    int examples = 0;
    for (std::size_t at = md.find("```json\n"); at != std::string::npos;
         at = md.find("```json\n", at)) {
        const std::size_t begin = at + 8, end = md.find("```", begin);
        ASSERT_NE(end, std::string::npos);
        SCOPED_TRACE("example " + std::to_string(examples));
        EXPECT_NO_THROW(parse_scene_text(md.substr(begin, end - begin), "docs/scenes.md"));
        ++examples;
        at = end + 3;
    }
    EXPECT_GE(examples, 2);
}

// ---- malformed input --------------------------------------------------------------------------

// the file itself: its syntax, unknown keys and the types the reader checks
std::vector<BadScene> bad_input_scenes() {
    return {
        bad("InvalidJson", "{\n  \"dimension\": 2,\n  \"d0\": ,\n  \"time\": {}\n}", "",
            {"bad.json: invalid JSON at line 3, column 9", "unexpected ','"}),
        bad("DuplicateKey", R"({"dimension": 2, "physics": {"nu": 0, "nu": 1}})", "/physics/nu",
            {"duplicate key 'nu'"}),
        bad("MissingRequiredKey", patched(R"({"d0": null})"), "/d0",
            {"bad.json: /d0: missing required key 'd0' (expected a number > 0)"}),
        bad("UnknownTopLevelKey", patched(R"({"gravity": -9.81})"), "/gravity",
            {"unknown key 'gravity'", "valid keys: bodies, d0, description, dimension"}),
        bad("UnknownNestedKeyWithSuggestion", patched(R"({"physics": {"rh0": 1000}})"),
            "/physics/rh0", {"bad.json: /physics/rh0: unknown key 'rh0' (did you mean 'rho0'?)"}),
        bad("StringForNumber", patched(R"({"physics": {"rho0": "heavy"}})"), "/physics/rho0",
            {"bad.json: /physics/rho0: expected a number > 0, got \"heavy\""}),
        bad("ObjectExpected", patched(R"({"physics": 3})"), "/physics",
            {"expected an object, got 3"}),
    };
}

// every section's bad scenes, run under one name (SceneLoader/BadSceneTest.*)
std::vector<BadScene> bad_scenes() {
    std::vector<BadScene> all = bad_input_scenes();
    for (const std::vector<BadScene>& section :
         {bad_geometry_scenes(), bad_method_scenes(), bad_time_solver_scenes(),
          bad_probe_output_scenes(), bad_render_figure_scenes(), bad_override_scenes()})
        all.insert(all.end(), section.begin(), section.end());
    return all;
}

TEST_P(BadSceneTest, ThrowsInputErrorWithPointerAndExpectation) {
    const BadScene& b = GetParam();
    try {
        parse_scene_text(b.text, "bad.json", b.overrides);
        FAIL() << "no InputError for:\n" << b.text;
    } catch (const InputError& e) {
        const std::string message = e.what();
        EXPECT_EQ(e.file(), b.file) << message;
        EXPECT_EQ(e.pointer(), b.pointer) << message;
        EXPECT_EQ(message.rfind(b.file + ": ", 0), 0u) << message;
        for (const std::string& part : b.expected) {
            EXPECT_NE(message.find(part), std::string::npos)
                << "message: " << message << "\nexpected to contain: " << part;
        }
    }
}

INSTANTIATE_TEST_SUITE_P(SceneLoader, BadSceneTest, ::testing::ValuesIn(bad_scenes()),
                         [](const ::testing::TestParamInfo<BadScene>& info) {
                             return info.param.label;
                         });

TEST(SceneLoader, MissingFileIsAnInputError) {
    const std::string path = "/nonexistent/dir/no_scene.json";
    try {
        load_scene(path);
        FAIL() << "no InputError";
    } catch (const InputError& e) {
        EXPECT_EQ(e.file(), path);
        EXPECT_NE(std::string(e.what()).find(path + ": cannot open scene file"), std::string::npos)
            << e.what();
    }
}

TEST(SceneLoader, LoadsFromFileAndNamesItInErrors) {
    const std::filesystem::path dir = std::filesystem::temp_directory_path();
    const std::filesystem::path good = dir / "isph_scene_loader_test_good.json";
    const std::filesystem::path bad = dir / "isph_scene_loader_test_bad.json";
    std::ofstream(good) << kMinimal2d;
    std::ofstream(bad) << patched(R"({"d0": -0.5})");
    const SceneSpec s = load_scene(good.string());
    EXPECT_EQ(s.name, "isph_scene_loader_test_good");
    EXPECT_EQ(s.source, good.string());
    try {
        load_scene(bad.string());
        FAIL() << "no InputError";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()), bad.string() + ": /d0: expected a number > 0, got -0.5");
    }
    std::filesystem::remove(good);
    std::filesystem::remove(bad);
}

}  // namespace
}  // namespace isph::scene_test::scene_loader_test
