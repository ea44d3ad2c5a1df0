#pragma once
// MP4 (H.264, yuv420p) video from a sequence of Images, via FFmpeg's libavformat, libavcodec
// (libx264) and libswscale. Knows nothing of the simulation.
#include <cstdint>
#include <memory>
#include <string>

#include "image.hpp"

namespace isph::render {

/// Streams Images into "<path>.part" and renames it to `path` on close(), so `path` only ever
/// holds a finished video. Errors throw OutputError with the final path in the message.
/// x264 runs single-threaded, so the same images give the same file.
class VideoWriter {
   public:
    /// width and height must be even (yuv420p), fps >= 1, crf in [0, 51] (lower is better;
    /// 18-23 is visually lossless for plots). `preset` is an x264 preset name.
    VideoWriter(const std::string& path, int width, int height, int fps, int crf = 20,
                const std::string& preset = "medium");
    /// Finishes the file as close() would if no push() failed (errors are swallowed; call
    /// close() to see them); after a failed push() the partial file is deleted instead.
    ~VideoWriter();
    VideoWriter(const VideoWriter&) = delete;
    VideoWriter& operator=(const VideoWriter&) = delete;

    /// Encodes one frame; its presentation time is (frames pushed so far) / fps.
    /// Throws std::invalid_argument if the image size differs from the writer's.
    void push(const Image& image);

    /// Flushes the encoder, writes the MP4 trailer and renames the file into place. Idempotent.
    void close();

    std::int64_t frames() const { return frames_; }
    const std::string& path() const { return path_; }

   private:
    struct Av;  // the libav* objects, kept out of this header
    void fail(const std::string& reason);
    void write_packets();

    std::string path_, part_path_;
    int width_ = 0, height_ = 0;
    std::int64_t frames_ = 0;
    bool closed_ = false, failed_ = false;
    std::unique_ptr<Av> av_;
};

/// What a video file holds, found by opening and fully decoding it (for tests).
struct VideoInfo {
    std::int64_t frames = 0;  // frames decoded
    double duration_s = 0;    // container duration [s]
    double fps = 0;           // average frame rate of the stream [1/s]
    int width = 0, height = 0;
    std::string codec;    // e.g. "h264"
    std::string pix_fmt;  // e.g. "yuv420p"
};

/// Probes and decodes the first video stream of `path`; throws std::runtime_error if it
/// cannot be opened or decoded.
VideoInfo probe_video(const std::string& path);

/// Lowers FFmpeg's process-wide log level to errors only (x264 otherwise prints its settings
/// and statistics to stderr). Call once from the program's main, if wanted.
void quiet_libav_logging();

}  // namespace isph::render
