#include "render/video_writer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <vector>

#include "render/output_error.hpp"
#include "test_paths.hpp"

namespace isph::render::video_writer_test {
namespace {

namespace fs = std::filesystem;

// a bright square moving across a gradient: frame k differs from frame k-1
Image moving_square(int w, int h, int k) {
    Image img{w, h, std::vector<std::uint8_t>(static_cast<std::size_t>(w) * h * 4)};
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            std::uint8_t* p = img.rgba.data() + (y * w + x) * 4;
            const bool in = x >= 4 * k && x < 4 * k + 16 && y >= h / 4 && y < h / 4 + 16;
            p[0] = in ? 250 : static_cast<std::uint8_t>(x * 255 / w);
            p[1] = in ? 240 : static_cast<std::uint8_t>(y * 255 / h);
            p[2] = in ? 30 : 120;
            p[3] = 255;
        }
    }
    return img;
}

std::string write_video(const std::string& name, int frames, int fps, int w = 96, int h = 64) {
    const std::string path = testing::output_path(name);
    fs::remove(path);
    VideoWriter video(path, w, h, fps);
    for (int k = 0; k < frames; ++k) video.push(moving_square(w, h, k));
    EXPECT_FALSE(fs::exists(path)) << "the final name appears only on close";
    EXPECT_TRUE(fs::exists(path + ".part"));
    video.close();
    EXPECT_EQ(video.frames(), frames);
    return path;
}

std::string slurp(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(VideoWriter, DecodesToExactlyTheFramesPushed) {
    constexpr int kFrames = 17, kFps = 12;
    const std::string path = write_video("video_17f_12fps.mp4", kFrames, kFps);
    EXPECT_FALSE(fs::exists(path + ".part"));
    const VideoInfo info = probe_video(path);
    EXPECT_EQ(info.frames, kFrames);
    EXPECT_NEAR(info.duration_s, static_cast<double>(kFrames) / kFps, 1.0 / kFps);
    EXPECT_NEAR(info.fps, kFps, 1e-6);
    EXPECT_EQ(info.codec, "h264");
    EXPECT_EQ(info.pix_fmt, "yuv420p");
    EXPECT_EQ(info.width, 96);
    EXPECT_EQ(info.height, 64);
}

TEST(VideoWriter, SingleFrameAndOtherRate) {
    const std::string path = write_video("video_1f_30fps.mp4", 1, 30);
    const VideoInfo info = probe_video(path);
    EXPECT_EQ(info.frames, 1);
    EXPECT_NEAR(info.duration_s, 1.0 / 30, 1.0 / 30);
}

TEST(VideoWriter, SameImagesGiveTheSameFile) {
    const std::string a = write_video("video_det_a.mp4", 8, 10);
    const std::string b = write_video("video_det_b.mp4", 8, 10);
    const std::string da = slurp(a), db = slurp(b);
    EXPECT_GT(da.size(), 100u);
    EXPECT_TRUE(da == db) << "x264 runs single-threaded, so the bitstream must repeat";
}

// the same images encoded again and again in one process, the heap holding other leftovers each
// time (blocks written with another byte and freed before each encode), give the same file: a
// run's resumed video must equal the uninterrupted one's. x264's AVX-512 code made 5% of such
// encodes differ before the video writer left AVX-512 out (measured: 11-28 in 300)
TEST(VideoWriter, SameImagesGiveTheSameFileWhateverTheHeapHolds) {
    const std::string first = slurp(write_video("video_heap_0.mp4", 8, 10));
    for (int k = 1; k <= 40; ++k) {
        {
            std::vector<std::vector<std::uint8_t>> junk;
            for (std::size_t size : {96u * 64u, 48u * 32u, 64u * 1024u, 300u * 1024u})
                junk.emplace_back(size, static_cast<std::uint8_t>(37 * k + 1));
        }
        const std::string again = slurp(write_video("video_heap_k.mp4", 8, 10));
        ASSERT_TRUE(again == first) << "encode " << k << " of the same images gave other bytes";
    }
}

TEST(VideoWriter, DestructorFinishesTheFile) {
    const std::string path = testing::output_path("video_dtor.mp4");
    fs::remove(path);
    {
        VideoWriter video(path, 64, 48, 5);
        for (int k = 0; k < 4; ++k) video.push(moving_square(64, 48, k));
    }
    EXPECT_EQ(probe_video(path).frames, 4);
}

TEST(VideoWriter, UnwritablePathThrowsOutputErrorNamingIt) {
    const std::string path = "/nonexistent-isph-dir/out/run.mp4";
    try {
        VideoWriter video(path, 64, 48, 10);
        FAIL() << "expected OutputError";
    } catch (const OutputError& e) {
        EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
        EXPECT_EQ(e.path(), path);
    }
}

TEST(VideoWriter, RejectsBadArgumentsAndMismatchedImages) {
    const std::string path = testing::output_path("video_bad.mp4");
    EXPECT_THROW(VideoWriter(path, 63, 48, 10), std::invalid_argument);  // odd width
    EXPECT_THROW(VideoWriter(path, 64, 48, 0), std::invalid_argument);
    EXPECT_THROW(VideoWriter(path, 64, 48, 10, 60), std::invalid_argument);
    VideoWriter video(path, 64, 48, 10);
    EXPECT_THROW(video.push(moving_square(96, 64, 0)), std::invalid_argument);
    video.push(moving_square(64, 48, 0));
    video.close();
    video.close();  // idempotent
    EXPECT_THROW(video.push(moving_square(64, 48, 1)), std::logic_error);
    EXPECT_EQ(probe_video(path).frames, 1);
}

TEST(VideoWriter, UnknownPresetIsAnOutputErrorAndLeavesNothing) {
    const std::string path = testing::output_path("video_preset.mp4");
    fs::remove(path);
    EXPECT_THROW(VideoWriter(path, 64, 48, 10, 20, "no-such-preset"), OutputError);
    EXPECT_FALSE(fs::exists(path));
    EXPECT_FALSE(fs::exists(path + ".part"));
}

TEST(ProbeVideo, MissingFileThrows) {
    EXPECT_THROW(probe_video("/nonexistent-isph-dir/x.mp4"), std::runtime_error);
}

}  // namespace
}  // namespace isph::render::video_writer_test
