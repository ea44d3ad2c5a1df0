// End-to-end tests of app/run.cpp through the built isph-render: a tiny still-water scene must
// produce every output the issue lists, in the documented layout, identically for 1 and 2
// threads; a numerical failure must still leave a finished video and run.json.
#include "app/run.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>

#include "app_test_util.hpp"
#include "render/png_writer.hpp"
#include "render/video_writer.hpp"
#include "xml_lite.hpp"

namespace isph::run_test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using testing::fresh_dir;
using testing::quoted;
using testing::read_text;
using testing::run_isph;

std::set<std::string> files_in(const fs::path& dir) {
    std::set<std::string> r;
    if (!fs::is_directory(dir)) return r;
    for (const fs::directory_entry& e : fs::directory_iterator(dir))
        r.insert(e.path().filename().string());
    return r;
}

// one run of the tiny scene with one thread, shared by the tests below
class TinyRun : public ::testing::Test {
   protected:
    static void SetUpTestSuite() {
        // one directory per process: ctest runs each test of the suite in its own process,
        // possibly in parallel
        dir_ = new fs::path(fresh_dir("tiny_run_" + std::to_string(::getpid())));
        testing::write_text(*dir_ / "scene.json", testing::kTinyStillWater);
        result_ = new testing::CommandResult(
            run_isph(*dir_, quoted((*dir_ / "scene.json").string()) + " --out " +
                                quoted((*dir_ / "out").string()) + " --threads 1 --print-hash"));
    }
    static void TearDownTestSuite() {
        const ::testing::TestSuite* suite =
            ::testing::UnitTest::GetInstance()->current_test_suite();
        if (suite != nullptr && suite->Passed()) fs::remove_all(*dir_);  // kept for inspection
        delete result_;
        delete dir_;
    }
    static fs::path out() { return *dir_ / "out"; }
    static fs::path* dir_;
    static testing::CommandResult* result_;
};
fs::path* TinyRun::dir_ = nullptr;
testing::CommandResult* TinyRun::result_ = nullptr;

TEST_F(TinyRun, ExitsZeroAndPrintsTheHash) {
    EXPECT_EQ(result_->exit_code, 0) << result_->err;
    EXPECT_TRUE(std::regex_match(result_->out, std::regex("[0-9a-f]{16}\n"))) << result_->out;
}

TEST_F(TinyRun, WritesTheDocumentedLayout) {
    EXPECT_EQ(files_in(out()),
              (std::set<std::string>{"frames", "particles", "particles.pvd", "probes.csv",
                                     "run.json", "tiny_still_water.mp4"}));
    EXPECT_EQ(files_in(out() / "frames"),
              (std::set<std::string>{"frame_00000.png", "frame_00001.png", "frame_00002.png"}));
    EXPECT_EQ(files_in(out() / "particles"),
              (std::set<std::string>{"particles_00000.vtp", "particles_00001.vtp",
                                     "particles_00002.vtp"}));
}

TEST_F(TinyRun, FramesArePngsOfTheSceneSize) {
    for (int k = 0; k < 3; ++k) {
        const render::Image img = render::read_png(
            (out() / "frames" / ("frame_0000" + std::to_string(k) + ".png")).string());
        EXPECT_EQ(img.width, 160);
        EXPECT_EQ(img.height, 96);
    }
}

TEST_F(TinyRun, VideoDecodesWithOneFramePerOutput) {
    const render::VideoInfo v = render::probe_video((out() / "tiny_still_water.mp4").string());
    EXPECT_EQ(v.frames, 3);
    EXPECT_EQ(v.codec, "h264");
    EXPECT_EQ(v.pix_fmt, "yuv420p");
    EXPECT_EQ(v.width, 160);
    EXPECT_EQ(v.height, 96);
    EXPECT_NEAR(v.fps, 10.0, 1e-6);
    EXPECT_NEAR(v.duration_s, 0.3, 0.05);
}

TEST_F(TinyRun, ParticleFilesParseWithEveryParticle) {
    const json run = json::parse(read_text(out() / "run.json"));
    const long long n = run["particles"]["total"].get<long long>();
    const long long fluid = run["particles"]["fluid"].get<long long>();
    EXPECT_EQ(fluid, 12);  // 4 x 3 at d0 = 0.1 m
    const double times[] = {0.0, 0.025, 0.05};
    for (int k = 0; k < 3; ++k) {
        const std::string name = "particles_0000" + std::to_string(k) + ".vtp";
        SCOPED_TRACE(name);
        const testing::XmlElement doc = testing::parse_xml(read_text(out() / "particles" / name));
        EXPECT_EQ(doc.name, "VTKFile");
        EXPECT_EQ(doc.attr.at("type"), "PolyData");
        const testing::XmlElement* poly = doc.child("PolyData");
        ASSERT_NE(poly, nullptr);
        const testing::XmlElement* tv = poly->named("TimeValue");
        ASSERT_NE(tv, nullptr);
        EXPECT_DOUBLE_EQ(std::stod(tv->text), times[k]);
        const testing::XmlElement* piece = poly->child("Piece");
        ASSERT_NE(piece, nullptr);
        EXPECT_EQ(std::stoll(piece->attr.at("NumberOfPoints")), n);
        EXPECT_EQ(testing::decode_vtk_array<double>(*piece->named("Points")).size(), 3u * n);
        EXPECT_EQ(testing::decode_vtk_array<double>(*piece->named("velocity")).size(), 3u * n);
        EXPECT_EQ(testing::decode_vtk_array<double>(*piece->named("pressure")).size(),
                  static_cast<std::size_t>(n));
        const std::vector<double> rho = testing::decode_vtk_array<double>(*piece->named("density"));
        ASSERT_EQ(rho.size(), static_cast<std::size_t>(n));
        const std::vector<std::int32_t> kind =
            testing::decode_vtk_array<std::int32_t>(*piece->named("kind"));
        ASSERT_EQ(kind.size(), static_cast<std::size_t>(n));
        EXPECT_EQ(std::count(kind.begin(), kind.end(), 0), fluid);
        // summation density, not a placeholder: positive and of the order of rho0
        for (std::size_t i = 0; i < kind.size(); ++i) {
            if (kind[i] == 0) {
                EXPECT_GT(rho[i], 500.0);
            }
        }
    }
}

TEST_F(TinyRun, PvdListsEveryFileWithItsTime) {
    const testing::XmlElement doc = testing::parse_xml(read_text(out() / "particles.pvd"));
    EXPECT_EQ(doc.attr.at("type"), "Collection");
    const std::vector<const testing::XmlElement*> sets = doc.child("Collection")->all("DataSet");
    ASSERT_EQ(sets.size(), 3u);
    const double times[] = {0.0, 0.025, 0.05};
    for (int k = 0; k < 3; ++k) {
        EXPECT_DOUBLE_EQ(std::stod(sets[k]->attr.at("timestep")), times[k]);
        const std::string file = sets[k]->attr.at("file");
        EXPECT_EQ(file, "particles/particles_0000" + std::to_string(k) + ".vtp");
        EXPECT_TRUE(fs::exists(out() / file));
    }
}

TEST_F(TinyRun, ProbesCsvHasOneRowPerOutput) {
    const std::string csv = read_text(out() / "probes.csv");
    std::istringstream in(csv);
    std::string line;
    std::getline(in, line);
    EXPECT_EQ(line, "time [s],p_bottom [Pa],h_mid [m],front [m]");
    int rows = 0;
    while (std::getline(in, line)) {
        ++rows;
        // every probe has fluid near it: no empty cells, no NaN
        EXPECT_TRUE(std::regex_match(line, std::regex("[^,]+,[^,]+,[^,]+,[^,]+"))) << line;
        EXPECT_EQ(line.find("nan"), std::string::npos);
    }
    EXPECT_EQ(rows, 3);
}

TEST_F(TinyRun, RunJsonHasTheReportedFields) {
    const json j = json::parse(read_text(out() / "run.json"));
    EXPECT_EQ(j["status"], "done");
    EXPECT_EQ(j["scene"], "tiny_still_water");
    EXPECT_EQ(j["version"], ISPH_VERSION);
    EXPECT_EQ(j["threads"], 1);
    EXPECT_EQ(j["dimension"], 2);
    EXPECT_EQ(j["frames"], 3);
    EXPECT_DOUBLE_EQ(j["simulated_time"].get<double>(), 0.05);
    EXPECT_GT(j["steps"].get<long long>(), 0);
    for (const char* k : {"fluid", "wall", "solid", "total"})
        EXPECT_TRUE(j["particles"].contains(k)) << k;
    for (const char* k :
         {"total", "neighbours", "density", "predictor", "ppe_assembly", "ppe_solve", "correction",
          "velocity_filter", "shifting", "render", "png", "video", "vtk"})
        EXPECT_GE(j["wall_time"][k].get<double>(), 0.0) << k;
    EXPECT_GE(j["ppe"]["iterations_mean"].get<double>(), 0.0);
    if (j["ppe"]["solver"] == "amg-pcg") {
        EXPECT_EQ(j["ppe"]["amg_cycle"], "threaded");  // no bodies
        EXPECT_EQ(j["ppe"]["amg_reuse"], 20);          // no bodies: default_amg_reuse
    }
    EXPECT_GE(j["ppe"]["iterations_max"].get<int>(), 0);
    EXPECT_GT(j["closest_pair_min_over_d0"].get<double>(), 0.5);
    EXPECT_EQ(j["final_image_hash"].get<std::string>() + "\n", result_->out);
}

// run.json names each body's model: the method's default, or the body's own `hydrostatic`
TEST(RunJson, ListsEachBodysModel) {
    const fs::path dir = fresh_dir("body_models_" + std::to_string(::getpid()));
    testing::write_text(dir / "scene.json", R"({
      "name": "two_floats", "dimension": 2, "domain": {"min": [-0.1, -0.1], "max": [1.1, 0.6]},
      "d0": 0.02, "fluid": [{"box": {"min": [0, 0], "max": [1.0, 0.2]}}],
      "walls": [{"type": "tank", "min": [0, 0], "max": [1.0, 0.45]}],
      "bodies": [{"name": "a", "box": {"min": [0.2, 0.14], "max": [0.4, 0.26]}, "density_ratio": 0.5},
                 {"name": "b", "box": {"min": [0.6, 0.14], "max": [0.8, 0.26]}, "density_ratio": 0.5,
                  "hydrostatic": false}],
      "time": {"end": 0.02, "output_interval": 0.01},
      "output": {"frames": false, "video": false, "particles": false}})");
    const testing::CommandResult r =
        run_isph(dir, quoted((dir / "scene.json").string()) + " --out " +
                          quoted((dir / "out").string()) + " --quiet --threads 1");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const json j = json::parse(read_text(dir / "out" / "run.json"));
    EXPECT_EQ(j["bodies"][0]["model"], "hydrostatic");
    EXPECT_EQ(j["bodies"][1]["model"], "passive_solid");
    EXPECT_EQ(j["ppe"]["amg_cycle"], "hypre");  // a passive solid in the scene
    EXPECT_EQ(j["ppe"]["amg_reuse"], 10);       // bodies: default_amg_reuse
    fs::remove_all(dir);
}

TEST_F(TinyRun, SameResultWithTwoThreads) {
    const fs::path dir = fresh_dir("tiny_run_threads2_" + std::to_string(::getpid()));
    const testing::CommandResult r =
        run_isph(dir, quoted((*dir_ / "scene.json").string()) + " --out " +
                          quoted((dir / "out").string()) + " --threads 2 --print-hash --no-video");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.out, result_->out);  // image hash of the last frame
    EXPECT_EQ(read_text(dir / "out" / "particles" / "particles_00002.vtp"),
              read_text(out() / "particles" / "particles_00002.vtp"));  // byte-identical state
    EXPECT_EQ(read_text(dir / "out" / "probes.csv"), read_text(out() / "probes.csv"));
    EXPECT_EQ(json::parse(read_text(dir / "out" / "run.json"))["threads"], 2);
    if (!HasFailure()) fs::remove_all(dir);
}

TEST(Run, RerunReplacesTheEarlierOutputsAndHonoursFlags) {
    const fs::path dir = fresh_dir("rerun");
    testing::write_text(dir / "scene.json", testing::kTinyStillWater);
    const std::string base =
        quoted((dir / "scene.json").string()) + " --out " + quoted((dir / "out").string());
    ASSERT_EQ(run_isph(dir, base + " --quiet").exit_code, 0);
    ASSERT_TRUE(fs::exists(dir / "out" / "frames" / "frame_00002.png"));
    // a shorter run without video and particles into the same directory
    const testing::CommandResult r =
        run_isph(dir, base + " --end-time 0.01 --no-video --set output.particles=false --quiet");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.err, "");  // --quiet
    EXPECT_EQ(files_in(dir / "out" / "frames"),
              (std::set<std::string>{"frame_00000.png", "frame_00001.png"}));
    EXPECT_FALSE(fs::exists(dir / "out" / "tiny_still_water.mp4"));
    EXPECT_FALSE(fs::exists(dir / "out" / "particles.pvd"));
    EXPECT_TRUE(files_in(dir / "out" / "particles").empty());
    const json j = json::parse(read_text(dir / "out" / "run.json"));
    EXPECT_DOUBLE_EQ(j["simulated_time"].get<double>(), 0.01);
    EXPECT_TRUE(j["outputs"]["video"].is_null());
}

TEST(Run, DivergenceExitsThreeWithDiagnosisAndPartialOutputs) {
    const fs::path dir = fresh_dir("diverged");
    testing::write_text(dir / "scene.json", testing::kTinyStillWater);
    // a moving start and a one-iteration PPE limit: the first solve cannot converge
    const testing::CommandResult r = run_isph(
        dir, quoted((dir / "scene.json").string()) + " --out " + quoted((dir / "out").string()) +
                 " --set 'fluid.0.velocity=[0.5, 0]' --set solver.max_iterations=1");
    EXPECT_EQ(r.exit_code, 3) << r.err;
    EXPECT_NE(r.err.find("numerical failure at step"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("did not converge"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("solver.max_iterations=1"), std::string::npos) << r.err;  // reproduce line
    const json j = json::parse(read_text(dir / "out" / "run.json"));
    EXPECT_EQ(j["status"], "diverged");
    EXPECT_NE(j["message"].get<std::string>().find("did not converge"), std::string::npos);
    EXPECT_EQ(j["frames"], 1);
    EXPECT_EQ(render::probe_video((dir / "out" / "tiny_still_water.mp4").string()).frames, 1);
    EXPECT_TRUE(fs::exists(dir / "out" / "particles" / "particles_diverged.vtp"));
}

TEST(OutputTimes, MultiplesOfTheIntervalEndingExactlyAtTheEnd) {
    EXPECT_EQ(output_times(0.05, 0.025), (std::vector<double>{0.025, 0.05}));
    EXPECT_EQ(output_times(0.05, 0.02), (std::vector<double>{0.02, 0.04, 0.05}));
    EXPECT_EQ(output_times(0.01, 0.025), (std::vector<double>{0.01}));
    const std::vector<double> t = output_times(1.0, 0.1);
    ASSERT_EQ(t.size(), 10u);
    EXPECT_EQ(t[2], 3 * 0.1);  // k * interval, no running sum
    EXPECT_EQ(t.back(), 1.0);
}

}  // namespace
}  // namespace isph::run_test

namespace isph::run_test {
namespace {

// render.video_crf reaches the encoder: the same frames at a lower CRF (higher quality) make a
// larger file, and both decode with one frame per output
TEST(Run, VideoQualityIsTheScenesCrf) {
    namespace fs = std::filesystem;
    const fs::path dir = testing::fresh_dir("video_crf_" + std::to_string(::getpid()));
    const std::string scene =
        testing::quoted(std::string(ISPH_SOURCE_DIR) + "/tests/golden/scenes/dam_break.json");
    std::uintmax_t size[2] = {0, 0};
    const int crf[2] = {10, 40};
    for (int k = 0; k < 2; ++k) {
        const fs::path out = dir / ("crf" + std::to_string(crf[k]));
        const testing::CommandResult r = testing::run_isph(
            dir, scene + " --out " + testing::quoted(out.string()) +
                     " --threads 1 --quiet --set output.video=true --set render.video_crf=" +
                     std::to_string(crf[k]));
        ASSERT_EQ(r.exit_code, 0) << r.err;
        const fs::path mp4 = out / "golden_dam_break.mp4";
        ASSERT_TRUE(fs::exists(mp4));
        size[k] = fs::file_size(mp4);
        EXPECT_EQ(render::probe_video(mp4.string()).frames, 5);
    }
    EXPECT_GT(size[0], size[1]) << "crf 10 should be larger than crf 40";
}

}  // namespace
}  // namespace isph::run_test
