// Tests of app/main.cpp: exit codes and messages of isph-render for bad scenes, bad flags and an
// unwritable output directory (exit 2, naming the JSON path, the flag or the directory), and
// --help / --version (exit 0).
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>

#include "app_test_util.hpp"

namespace isph::main_test {
namespace {

namespace fs = std::filesystem;
using testing::fresh_dir;
using testing::quoted;
using testing::run_isph;

// the tiny scene with a JSON merge patch applied
std::string patched(const std::string& patch) {
    nlohmann::json doc = nlohmann::json::parse(testing::kTinyStillWater);
    doc.merge_patch(nlohmann::json::parse(patch));
    return doc.dump(2);
}

struct BadScene {
    const char* name;
    std::string text;
    const char* expected_in_stderr;  // the JSON pointer (or the reason) the message must name
};

// the case name, not its bytes, in test names and messages
void PrintTo(const BadScene& c, std::ostream* os) { *os << c.name; }

class BadSceneTest : public ::testing::TestWithParam<BadScene> {};

TEST_P(BadSceneTest, ExitsTwoNamingThePath) {
    const BadScene& c = GetParam();
    const fs::path dir = fresh_dir(std::string("bad_scene_") + c.name);
    testing::write_text(dir / "scene.json", c.text);
    const testing::CommandResult r = run_isph(
        dir, quoted((dir / "scene.json").string()) + " --out " + quoted((dir / "out").string()));
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find(c.expected_in_stderr), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("scene.json"), std::string::npos) << r.err;  // names the file
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;           // one line
    EXPECT_FALSE(fs::exists(dir / "out"));  // nothing is written for a bad scene
}

INSTANTIATE_TEST_SUITE_P(
    Scenes, BadSceneTest,
    ::testing::Values(BadScene{"unknown_key", patched(R"({"physics": {"rh0": 1000}})"),
                               "/physics/rh0"},
                      BadScene{"d0_zero", patched(R"({"d0": 0})"), "/d0"},
                      BadScene{"d0_negative", patched(R"({"d0": -0.1})"), "/d0"},
                      BadScene{"wrong_type", patched(R"({"time": {"end": "soon"}})"), "/time/end"},
                      BadScene{"missing_key", patched(R"({"dimension": null})"), "dimension"},
                      BadScene{"invalid_json", "{\"dimension\": 2,", "invalid JSON"}),
    [](const ::testing::TestParamInfo<BadScene>& info) { return std::string(info.param.name); });

class CliTest : public ::testing::Test {
   protected:
    void SetUp() override {
        dir_ = fresh_dir(std::string("cli_") +
                         ::testing::UnitTest::GetInstance()->current_test_info()->name());
        testing::write_text(dir_ / "scene.json", testing::kTinyStillWater);
        scene_ = quoted((dir_ / "scene.json").string());
    }
    fs::path dir_;
    std::string scene_;
};

TEST_F(CliTest, UnwritableOutputDirectoryExitsTwo) {
    const testing::CommandResult r = run_isph(dir_, scene_ + " --out /proc/x");
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find("/proc/x"), std::string::npos) << r.err;
}

TEST_F(CliTest, UnknownFlagExitsTwo) {
    const testing::CommandResult r = run_isph(dir_, scene_ + " --bogus");
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find("--bogus"), std::string::npos) << r.err;
}

TEST_F(CliTest, BadFlagValuesExitTwoNamingTheFlag) {
    for (const char* flags : {"--threads 0", "--threads two", "--end-time -1", "--end-time nan"}) {
        const testing::CommandResult r = run_isph(dir_, scene_ + " " + flags);
        EXPECT_EQ(r.exit_code, 2) << flags << ": " << r.err;
        const std::string flag = std::string(flags).substr(0, std::string(flags).find(' '));
        EXPECT_NE(r.err.find(flag + ": expected"), std::string::npos) << r.err;
    }
}

TEST_F(CliTest, MissingSceneExitsTwo) {
    const testing::CommandResult r = run_isph(dir_, "--quiet");
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find("SCENE.json"), std::string::npos) << r.err;
}

TEST_F(CliTest, MissingSceneFileExitsTwo) {
    const testing::CommandResult r = run_isph(dir_, quoted((dir_ / "nope.json").string()));
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find("nope.json"), std::string::npos) << r.err;
}

TEST_F(CliTest, BadOverrideExitsTwoNamingTheOverride) {
    const testing::CommandResult r = run_isph(dir_, scene_ + " --set physics.rh0=1000");
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find("/physics/rh0"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("--set"), std::string::npos) << r.err;
}

TEST_F(CliTest, HelpAndVersionExitZero) {
    const testing::CommandResult help = run_isph(dir_, "--help");
    EXPECT_EQ(help.exit_code, 0);
    for (const char* flag : {"--out", "--end-time", "--threads", "--set", "--no-video", "--quiet",
                             "--print-hash", "--version"})
        EXPECT_NE(help.out.find(flag), std::string::npos) << flag;
    const testing::CommandResult version = run_isph(dir_, "--version");
    EXPECT_EQ(version.exit_code, 0);
    EXPECT_EQ(version.out, std::string("isph-render ") + ISPH_VERSION + "\n");
}

}  // namespace
}  // namespace isph::main_test
