// Tests of app/compare_main.cpp: isph-compare's exit codes (0 pass, 1 differ, 2 bad input) and
// messages on two files and on two folders (a file on one side only, a run's output folder),
// the heat maps written by --diff, and --quiet / --help.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "app_test_util.hpp"
#include "render/png_writer.hpp"

namespace isph::compare_cli_test {
namespace {

namespace fs = std::filesystem;
using render::Image;
using testing::CommandResult;
using testing::quoted;

// `isph-compare <args>` with stdout and stderr captured in `dir`
CommandResult run_compare(const fs::path& dir, const std::string& args) {
    const fs::path out = dir / "cmd.stdout", err = dir / "cmd.stderr";
    const std::string cmd = quoted(ISPH_COMPARE_EXE) + " " + args + " >" + quoted(out.string()) +
                            " 2>" + quoted(err.string());
    const int status = std::system(cmd.c_str());
    CommandResult r;
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = testing::read_text(out);
    r.err = testing::read_text(err);
    return r;
}

// an opaque 24 x 16 gradient; `changed` pixels (x = 5..7, y = 3) shifted by `delta` in red
Image frame(int seed, int delta = 0) {
    Image img{24, 16, std::vector<std::uint8_t>(24 * 16 * 4)};
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 24; ++x) {
            std::uint8_t* p = img.rgba.data() + (y * 24 + x) * 4;
            p[0] = static_cast<std::uint8_t>(50 + 4 * x + seed);
            p[1] = static_cast<std::uint8_t>(30 + 8 * y);
            p[2] = static_cast<std::uint8_t>(100 + seed);
            p[3] = 255;
            if (y == 3 && x >= 5 && x <= 7) p[0] = static_cast<std::uint8_t>(p[0] + delta);
        }
    return img;
}

std::size_t count(const std::string& s, const std::string& what) {
    std::size_t n = 0;
    for (std::size_t i = s.find(what); i != std::string::npos; i = s.find(what, i + 1)) ++n;
    return n;
}

class CompareCli : public ::testing::Test {
   protected:
    void SetUp() override {
        dir_ = testing::fresh_dir(std::string("compare_") +
                                  ::testing::UnitTest::GetInstance()->current_test_info()->name());
    }
    std::string png(const std::string& name, const Image& img) {
        const fs::path p = dir_ / name;
        fs::create_directories(p.parent_path());
        render::write_png(img, p.string());
        return quoted(p.string());
    }
    fs::path dir_;
};

TEST_F(CompareCli, IdenticalFilesExitZero) {
    const std::string a = png("a.png", frame(0)), b = png("b.png", frame(0));
    const CommandResult r =
        run_compare(dir_, a + " " + b + " --diff " + quoted((dir_ / "d.png").string()));
    EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
    EXPECT_NE(r.out.find("0 of 384 pixels differ"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("-> PASS"), std::string::npos) << r.out;
    EXPECT_TRUE(r.err.empty()) << r.err;
    EXPECT_FALSE(fs::exists(dir_ / "d.png"));  // heat maps only for failing pairs
}

TEST_F(CompareCli, DifferentFilesExitOneAndWriteTheHeatMap) {
    const std::string a = png("a.png", frame(0)), b = png("b.png", frame(0, 9));
    const fs::path diff = dir_ / "d.png";
    const CommandResult r = run_compare(dir_, a + " " + b + " --diff " + quoted(diff.string()));
    EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
    EXPECT_NE(r.out.find("3 of 384 pixels differ (0.781%) in x 5..7, y 3..3; max difference 9/255"),
              std::string::npos)
        << r.out;
    EXPECT_NE(r.out.find("-> FAIL (tolerance 0, max fraction 0)"), std::string::npos) << r.out;
    ASSERT_TRUE(fs::exists(diff));
    const Image d = render::read_png(diff.string());
    EXPECT_EQ(d.width, 24);
    EXPECT_EQ(d.height, 16);
    const std::uint8_t* changed = d.rgba.data() + (3 * 24 + 6) * 4;
    const std::uint8_t* same = d.rgba.data() + (10 * 24 + 6) * 4;
    EXPECT_FALSE(changed[0] == changed[1] && changed[1] == changed[2]);  // coloured
    EXPECT_TRUE(same[0] == same[1] && same[1] == same[2]);               // grey background
}

TEST_F(CompareCli, ToleranceAndMaxFractionDecide) {
    const std::string a = png("a.png", frame(0)), b = png("b.png", frame(0, 9));
    EXPECT_EQ(run_compare(dir_, a + " " + b + " --tolerance 9").exit_code, 0);
    EXPECT_EQ(run_compare(dir_, a + " " + b + " --tolerance 8").exit_code, 1);
    EXPECT_EQ(run_compare(dir_, a + " " + b + " --max-fraction 0.01").exit_code, 0);
    EXPECT_EQ(run_compare(dir_, a + " " + b + " --max-fraction 0.005").exit_code, 1);
}

TEST_F(CompareCli, SizeMismatchExitsOne) {
    const std::string a = png("a.png", frame(0));
    const std::string b = png("b.png", Image{4, 4, std::vector<std::uint8_t>(64, 255)});
    const CommandResult r = run_compare(dir_, a + " " + b);
    EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
    EXPECT_NE(r.out.find("sizes differ (24x16 vs 4x4)"), std::string::npos) << r.out;
}

TEST_F(CompareCli, BadInputExitsTwoNamingTheFileOrFlag) {
    const std::string a = png("a.png", frame(0));
    testing::write_text(dir_ / "junk.png", "not a png");
    const std::string missing = (dir_ / "missing.png").string();

    CommandResult r = run_compare(dir_, a + " " + quoted(missing));
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find("missing.png"), std::string::npos) << r.err;

    r = run_compare(dir_, a + " " + quoted((dir_ / "junk.png").string()));
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find("junk.png"), std::string::npos) << r.err;

    r = run_compare(dir_, a + " " + a + " --frobnicate");
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find("--frobnicate"), std::string::npos) << r.err;

    r = run_compare(dir_, a + " " + a + " --tolerance 300");
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find("--tolerance"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("'300'"), std::string::npos) << r.err;

    r = run_compare(dir_, a + " " + a + " --max-fraction lots");
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find("--max-fraction"), std::string::npos) << r.err;

    r = run_compare(dir_, a + " " + quoted(dir_.string()));  // a file and a folder
    EXPECT_EQ(r.exit_code, 2) << r.err;

    r = run_compare(dir_, a + " " + a + " --diff " + a);  // would overwrite an input
    EXPECT_EQ(r.exit_code, 2) << r.err;
}

TEST_F(CompareCli, MatchingFoldersExitZero) {
    for (const char* side : {"before", "after"})
        for (int i = 0; i < 3; ++i)
            png(std::string(side) + "/frame_0000" + std::to_string(i) + ".png", frame(i));
    const CommandResult r = run_compare(dir_, quoted((dir_ / "before").string()) + " " +
                                                  quoted((dir_ / "after").string()) + " --diff " +
                                                  quoted((dir_ / "diff").string()));
    EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
    EXPECT_EQ(count(r.out, "-> PASS"), 4u) << r.out;  // three pairs and the total
    EXPECT_NE(r.out.find("total: 0 of 3 pairs differ -> PASS"), std::string::npos) << r.out;
    EXPECT_FALSE(fs::exists(dir_ / "diff"));
}

TEST_F(CompareCli, FoldersWithAChangedAndAMissingFrameExitOne) {
    for (int i = 0; i < 3; ++i) png("before/frame_0000" + std::to_string(i) + ".png", frame(i));
    png("after/frame_00000.png", frame(0));
    png("after/frame_00001.png", frame(1, 20));  // changed
    // frame_00002.png missing on the B side
    const std::string args = quoted((dir_ / "before").string()) + " " +
                             quoted((dir_ / "after").string()) + " --diff " +
                             quoted((dir_ / "diff").string());
    const CommandResult r = run_compare(dir_, args);
    EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
    EXPECT_NE(r.out.find("frame_00000.png: 0 of 384"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("frame_00001.png: 3 of 384"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("frame_00002.png: only in " + (dir_ / "before").string() + " -> FAIL"),
              std::string::npos)
        << r.out;
    EXPECT_NE(r.out.find("total: 1 of 2 pairs differ, 1 only in"), std::string::npos) << r.out;
    // a heat map for the failing pair only, under its own name
    EXPECT_TRUE(fs::exists(dir_ / "diff" / "frame_00001.png"));
    EXPECT_FALSE(fs::exists(dir_ / "diff" / "frame_00000.png"));
    EXPECT_FALSE(fs::exists(dir_ / "diff" / "frame_00002.png"));

    // --quiet: only the failures and the total
    const CommandResult q = run_compare(dir_, args + " --quiet");
    EXPECT_EQ(q.exit_code, 1);
    EXPECT_EQ(q.out.find("frame_00000.png"), std::string::npos) << q.out;
    EXPECT_NE(q.out.find("frame_00001.png"), std::string::npos) << q.out;
    EXPECT_NE(q.out.find("frame_00002.png"), std::string::npos) << q.out;
    EXPECT_EQ(count(q.out, "\n"), 3u) << q.out;
}

TEST_F(CompareCli, RunOutputFolderStandsForItsFrames) {
    png("before/frames/frame_00000.png", frame(0));
    png("after/frames/frame_00000.png", frame(0));
    testing::write_text(dir_ / "before" / "run.json", "{}");
    const CommandResult r = run_compare(
        dir_, quoted((dir_ / "before").string()) + " " + quoted((dir_ / "after").string()));
    EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
    EXPECT_NE(r.out.find("total: 0 of 1 pairs differ -> PASS"), std::string::npos) << r.out;
}

TEST_F(CompareCli, FoldersWithoutFramesAreBadInputAndAnUnreadableFrameNamesIt) {
    fs::create_directories(dir_ / "empty_a");
    fs::create_directories(dir_ / "empty_b");
    CommandResult r = run_compare(
        dir_, quoted((dir_ / "empty_a").string()) + " " + quoted((dir_ / "empty_b").string()));
    EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
    EXPECT_NE(r.err.find("no PNG files"), std::string::npos) << r.err;

    png("a/frame_00000.png", frame(0));
    fs::create_directories(dir_ / "b");
    testing::write_text(dir_ / "b" / "frame_00000.png", "truncated");
    r = run_compare(dir_, quoted((dir_ / "a").string()) + " " + quoted((dir_ / "b").string()));
    EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
    EXPECT_NE(r.err.find("frame_00000.png"), std::string::npos) << r.err;
}

TEST_F(CompareCli, HelpExitsZero) {
    const CommandResult r = run_compare(dir_, "--help");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("--tolerance"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("Exit codes"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace isph::compare_cli_test
