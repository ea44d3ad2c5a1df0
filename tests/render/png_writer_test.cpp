#include "render/png_writer.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "render/output_error.hpp"
#include "test_paths.hpp"

namespace isph::render::png_writer_test {
namespace {

namespace fs = std::filesystem;

Image pattern(int w, int h) {
    Image img{w, h, std::vector<std::uint8_t>(static_cast<std::size_t>(w) * h * 4)};
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            std::uint8_t* p = img.rgba.data() + (y * w + x) * 4;
            p[0] = static_cast<std::uint8_t>(x * 255 / (w - 1));
            p[1] = static_cast<std::uint8_t>(y * 255 / (h - 1));
            p[2] = static_cast<std::uint8_t>((x * 7 + y * 13) & 0xff);
            p[3] = static_cast<std::uint8_t>(255 - ((x + y) & 0x3f));
        }
    }
    return img;
}

TEST(PngWriter, RoundTripIsIdentical) {
    const Image img = pattern(37, 21);  // odd sizes, non-trivial alpha
    const std::string path = testing::output_path("png_round_trip.png");
    write_png(img, path);
    const Image back = read_png(path);
    EXPECT_EQ(back.width, img.width);
    EXPECT_EQ(back.height, img.height);
    EXPECT_EQ(back.rgba, img.rgba);
}

TEST(PngWriter, TopRowIsFirst) {
    Image img{1, 2, {255, 0, 0, 255, 0, 0, 255, 255}};  // red above blue
    const std::string path = testing::output_path("png_orientation.png");
    write_png(img, path);
    const Image back = read_png(path);
    EXPECT_EQ(back.rgba[0], 255);
    EXPECT_EQ(back.rgba[6], 255);
}

TEST(PngWriter, OverwritesAtomicallyAndLeavesNoTempFile) {
    const fs::path dir = testing::output_dir() / "png_atomic";
    fs::remove_all(dir);
    fs::create_directories(dir);
    const std::string path = (dir / "frame.png").string();
    write_png(pattern(8, 8), path);
    write_png(pattern(16, 4), path);  // replace an existing file
    EXPECT_EQ(read_png(path).width, 16);
    int files = 0;
    for (const auto& entry : fs::directory_iterator(dir)) {
        ++files;
        EXPECT_EQ(entry.path().filename(), "frame.png");
    }
    EXPECT_EQ(files, 1);
}

TEST(PngWriter, UnwritablePathThrowsOutputErrorNamingIt) {
    const std::string path = "/nonexistent-isph-dir/sub/frame_0001.png";
    try {
        write_png(pattern(4, 4), path);
        FAIL() << "expected OutputError";
    } catch (const OutputError& e) {
        EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
        EXPECT_EQ(e.path(), path);
    }
}

TEST(PngWriter, RejectsInconsistentImage) {
    Image bad{4, 4, std::vector<std::uint8_t>(10)};
    EXPECT_THROW(write_png(bad, testing::output_path("bad.png")), std::invalid_argument);
}

TEST(PngWriter, ReadingMissingOrCorruptFileThrows) {
    EXPECT_THROW(read_png("/nonexistent-isph-dir/x.png"), std::runtime_error);
    const std::string junk = testing::output_path("not_a_png.png");
    std::FILE* f = std::fopen(junk.c_str(), "wb");
    ASSERT_NE(f, nullptr);
    std::fputs("this is not a png", f);
    std::fclose(f);
    EXPECT_THROW(read_png(junk), std::runtime_error);
}

}  // namespace
}  // namespace isph::render::png_writer_test
