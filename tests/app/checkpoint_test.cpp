// Checkpoint and restart: a run killed with SIGKILL and resumed gives the same final state, the
// same frames, particle files, probes and video as an uninterrupted run, bit for bit; damaged or
// mismatched checkpoints are refused with exit code 2; a blow-up leaves a checkpoint.
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "app_test_util.hpp"
#include "render/video_writer.hpp"

extern char** environ;

namespace isph::checkpoint_test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using testing::fresh_dir;
using testing::quoted;
using testing::read_text;
using testing::run_isph;

// every file under `dir` (relative names), run.json and stdout/stderr captures left out
std::set<std::string> files_under(const fs::path& dir) {
    std::set<std::string> names;
    for (const auto& e : fs::recursive_directory_iterator(dir))
        if (e.is_regular_file()) names.insert(fs::relative(e.path(), dir).string());
    names.erase("run.json");
    return names;
}

json run_json(const fs::path& out) { return json::parse(read_text(out / "run.json")); }

// where two files' bytes part: their sizes, the first differing byte and, for an MP4, the
// top-level box it falls in (moov: the index; mdat: the coded frames), and the frames each decodes
// to; a mismatch is rare and not reproduced here, so its message must say what differed
std::string describe_difference(const fs::path& a, const fs::path& b) {
    const std::string x = read_text(a), y = read_text(b);
    std::size_t at = 0;
    while (at < x.size() && at < y.size() && x[at] == y[at]) ++at;
    std::string out = "sizes " + std::to_string(x.size()) + " and " + std::to_string(y.size()) +
                      " bytes, first difference at byte " + std::to_string(at);
    if (a.extension() == ".mp4") {
        for (std::size_t box = 0; box + 8 <= x.size();) {
            std::uint64_t size = 0;
            for (int k = 0; k < 4; ++k) size = size << 8 | static_cast<unsigned char>(x[box + k]);
            if (size < 8) break;
            if (at < box + size) {
                out += " (box '" + x.substr(box + 4, 4) + "' at byte " + std::to_string(box) + ")";
                break;
            }
            box += size;
        }
        for (const fs::path& f : {a, b}) {
            try {
                out += "; " + f.parent_path().filename().string() + " decodes to " +
                       std::to_string(render::probe_video(f.string()).frames) + " frames";
            } catch (const std::exception& e) {
                out += "; " + f.string() + " does not decode: " + e.what();
            }
        }
    }
    return out;
}

// The golden dam break at d0 = 0.005 m (about 800 fluid particles, 400 steps to 0.3 s; a few
// seconds): frames, video, particle files and a pressure probe, outputs every 0.05 s
std::string dam_break_args(const fs::path& out) {
    return quoted(std::string(ISPH_SOURCE_DIR) + "/tests/golden/scenes/dam_break.json") +
           " --out " + quoted(out.string()) +
           " --set d0=0.005 --set time.end=0.3 --set time.output_interval=0.05"
           " --set output.video=true --set output.particles=true"
           " --set 'probes=[{\"type\": \"pressure\", \"name\": \"p_wall\", \"at\": [0.39, 0.02]}]'"
           " --quiet";
}

TEST(Checkpoint, KilledRunResumesBitIdentical) {
    const fs::path dir = fresh_dir("checkpoint_kill");
    // the reference: one uninterrupted run (checkpointing on, which changes no result)
    const fs::path ref = dir / "ref";
    ASSERT_EQ(run_isph(dir, dam_break_args(ref) + " --checkpoint-every 0.1").exit_code, 0);

    // the same run, killed with SIGKILL as soon as its first checkpoint is on disk
    const fs::path out = dir / "killed";
    const std::string cmd = "exec env OMP_WAIT_POLICY=passive " + quoted(ISPH_RENDER_EXE) + " " +
                            dam_break_args(out) + " --checkpoint-every 0.1 >/dev/null 2>&1";
    const char* argv[] = {"/bin/sh", "-c", cmd.c_str(), nullptr};
    pid_t pid = 0;
    ASSERT_EQ(posix_spawn(&pid, "/bin/sh", nullptr, nullptr, const_cast<char**>(argv), environ), 0);
    const fs::path checkpoint = out / "checkpoint" / "state.isph";
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(5);
    while (!fs::exists(checkpoint) && std::chrono::steady_clock::now() < deadline)
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
    ASSERT_EQ(kill(pid, SIGKILL), 0);
    int status = 0;
    ASSERT_EQ(waitpid(pid, &status, 0), pid);
    // it died by the signal, before finishing: the resume below really continues a broken run
    ASSERT_TRUE(WIFSIGNALED(status)) << "the run ended before it could be killed";
    EXPECT_FALSE(fs::exists(out / "run.json"));

    const testing::CommandResult r = run_isph(dir, "--resume " + quoted(out.string()) + " --quiet");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const json a = run_json(ref), b = run_json(out);
    EXPECT_GT(b["resumed_from"]["step"].get<long long>(), 0);
    EXPECT_EQ(a["steps"], b["steps"]);
    EXPECT_EQ(a["final_state_hash"], b["final_state_hash"]);
    EXPECT_EQ(a["final_image_hash"], b["final_image_hash"]);
    EXPECT_EQ(a["ppe"]["solves"], b["ppe"]["solves"]);
    // every output file, byte for byte: frames, video, particle files, probes, checkpoint
    const std::set<std::string> files = files_under(ref);
    EXPECT_EQ(files, files_under(out));
    EXPECT_TRUE(files.count("golden_dam_break.mp4"));
    EXPECT_TRUE(files.count("frames/frame_00006.png"));
    EXPECT_TRUE(files.count("particles/particles_00006.vtp"));
    for (const std::string& f : files)
        EXPECT_TRUE(read_text(ref / f) == read_text(out / f))
            << f << " differs after the resume: " << describe_difference(ref / f, out / f);
    if (!HasFailure()) fs::remove_all(dir);
}

TEST(Checkpoint, ResumeExtendsARunAndRebuildsItsVideoFromCheckpointFrames) {
    const fs::path dir = fresh_dir("checkpoint_extend");
    testing::write_text(dir / "scene.json", testing::kTinyStillWater);
    const std::string scene = quoted((dir / "scene.json").string());
    // the video without PNG frames: the checkpoint keeps the frames it is rebuilt from
    const std::string flags = " --set output.frames=false --quiet";
    ASSERT_EQ(run_isph(dir, scene + " --out " + quoted((dir / "ref").string()) + flags).exit_code,
              0);
    ASSERT_EQ(run_isph(dir, scene + " --out " + quoted((dir / "part").string()) + flags +
                                " --end-time 0.025 --checkpoint-every 0.025")
                  .exit_code,
              0);
    EXPECT_TRUE(fs::exists(dir / "part" / "checkpoint" / "frames" / "frame_00001.png"));
    // the scene may be given again, with the same --set values
    const testing::CommandResult r =
        run_isph(dir, scene + " --set output.frames=false --resume " +
                          quoted((dir / "part").string()) + " --end-time 0.05 --quiet");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const json a = run_json(dir / "ref"), b = run_json(dir / "part");
    EXPECT_EQ(a["final_state_hash"], b["final_state_hash"]);
    EXPECT_DOUBLE_EQ(b["simulated_time"].get<double>(), 0.05);
    for (const char* f : {"tiny_still_water.mp4", "probes.csv", "particles.pvd"})
        EXPECT_TRUE(read_text(dir / "ref" / f) == read_text(dir / "part" / f)) << f << " differs";
    if (!HasFailure()) fs::remove_all(dir);
}

// checkpoints every 0.05 s with outputs every 0.025 s: a run resumed from the checkpoint at
// 0.05 s takes none at 0.075 s, as the uninterrupted run does (the record keeps the time of the
// next checkpoint, not of the one it is)
TEST(Checkpoint, ResumedRunKeepsTheCheckpointSchedule) {
    const fs::path dir = fresh_dir("checkpoint_schedule");
    testing::write_text(dir / "scene.json", testing::kTinyStillWater);
    const std::string scene = quoted((dir / "scene.json").string()) + " --no-video --quiet";
    ASSERT_EQ(run_isph(dir, scene + " --out " + quoted((dir / "ref").string()) +
                                " --end-time 0.075 --checkpoint-every 0.05")
                  .exit_code,
              0);
    ASSERT_EQ(run_isph(dir, scene + " --out " + quoted((dir / "part").string()) +
                                " --end-time 0.05 --checkpoint-every 0.05")
                  .exit_code,
              0);
    const testing::CommandResult r = run_isph(dir, "--resume " + quoted((dir / "part").string()) +
                                                       " --end-time 0.075 --no-video --quiet");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const json a = run_json(dir / "ref"), b = run_json(dir / "part");
    EXPECT_DOUBLE_EQ(a["checkpoints"]["last_time"].get<double>(), 0.05);
    EXPECT_EQ(a["checkpoints"]["last_time"], b["checkpoints"]["last_time"]);
    EXPECT_EQ(a["final_state_hash"], b["final_state_hash"]);
    EXPECT_TRUE(read_text(dir / "ref" / "probes.csv") == read_text(dir / "part" / "probes.csv"));
    if (!HasFailure()) fs::remove_all(dir);
}

// the wave paddle in a 2 m tank at d0 = 0.02 m: gauges every step and a profile before and after
// the checkpoint at 0.2 s come out of a resumed run byte for byte as out of one run
TEST(Checkpoint, ResumedPaddleRunKeepsItsGaugesAndProfiles) {
    const fs::path dir = fresh_dir("checkpoint_paddle");
    const std::string scene =
        quoted(std::string(ISPH_SOURCE_DIR) + "/scenes/wave_paddle.json") +
        " --set time.end=0.3 --set time.output_interval=0.1" +
        testing::short_paddle_tank("2", "1.7") +
        " --set 'probes=[{\"type\":\"wave_gauge\",\"name\":\"g\",\"x\":0.5,\"level\":0.3},"
        "{\"type\":\"surface_profile\",\"name\":\"p\",\"x_min\":0.2,\"x_max\":1.6,"
        "\"dx\":0.1,\"level\":0.3,\"times\":[0.13,0.27]}]'"
        " --set 'figure.times=[0.1]' --no-video --quiet";
    ASSERT_EQ(run_isph(dir, scene + " --out " + quoted((dir / "ref").string())).exit_code, 0);
    ASSERT_EQ(run_isph(dir, scene + " --out " + quoted((dir / "part").string()) +
                                " --end-time 0.2 --checkpoint-every 0.2")
                  .exit_code,
              0);
    const testing::CommandResult r =
        run_isph(dir, scene + " --resume " + quoted((dir / "part").string()) + " --end-time 0.3");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(run_json(dir / "ref")["final_state_hash"],
              run_json(dir / "part")["final_state_hash"]);
    EXPECT_EQ(run_json(dir / "ref")["wave"], run_json(dir / "part")["wave"]);
    for (const char* f : {"gauges.csv", "profile_p.csv"})
        EXPECT_TRUE(read_text(dir / "ref" / f) == read_text(dir / "part" / f)) << f << " differs";
    // both profile times were taken (two columns after x)
    const std::string prof = read_text(dir / "ref" / "profile_p.csv");
    EXPECT_NE(prof.find("eta at t=0.13 s [m],eta at t=0.27 s [m]"), std::string::npos) << prof;
    if (!HasFailure()) fs::remove_all(dir);
}

// a finished tiny run with a checkpoint at its end, to damage
fs::path checkpointed_run(const fs::path& dir) {
    testing::write_text(dir / "scene.json", testing::kTinyStillWater);
    const fs::path out = dir / "out";
    EXPECT_EQ(run_isph(dir, quoted((dir / "scene.json").string()) + " --out " +
                                quoted(out.string()) + " --checkpoint-every 0.025 --quiet")
                  .exit_code,
              0);
    return out;
}

TEST(Checkpoint, TruncatedBitFlippedAndForeignCheckpointsAreRefused) {
    const fs::path dir = fresh_dir("checkpoint_damaged");
    const fs::path out = checkpointed_run(dir);
    const fs::path file = out / "checkpoint" / "state.isph";
    const std::string good = read_text(file);
    ASSERT_GT(good.size(), 1000u);
    auto resume_with = [&](const std::string& bytes, const std::string& extra = "") {
        testing::write_text(file, bytes);
        return run_isph(dir, extra + " --resume " + quoted(out.string()) + " --quiet");
    };
    auto expect_refused = [&](const testing::CommandResult& r, const std::string& why) {
        EXPECT_EQ(r.exit_code, 2) << r.err;
        EXPECT_NE(r.err.find("state.isph"), std::string::npos) << r.err;  // names the file
        EXPECT_NE(r.err.find(why), std::string::npos) << r.err;
    };
    expect_refused(resume_with(good.substr(0, good.size() / 2)), "truncated");
    expect_refused(resume_with(good.substr(0, 20)), "truncated");
    expect_refused(resume_with(good + "x"), "trailing bytes");
    for (std::size_t at : {std::size_t{40}, good.size() / 2, good.size() - 5}) {
        std::string flipped = good;
        flipped[at] = static_cast<char>(flipped[at] ^ 0x10);
        expect_refused(resume_with(flipped), "checksum mismatch");
    }
    std::string other = good;
    other[0] = 'X';
    expect_refused(resume_with(other), "not an isph checkpoint");
    other = good;
    other[8] = 7;  // format version
    expect_refused(resume_with(other), "format version 7");
    // intact, but for another scene: a different value set on the command line
    expect_refused(
        resume_with(good, quoted((dir / "scene.json").string()) + " --set physics.nu=2e-6"),
        "another scene");
    expect_refused(resume_with(good, "--set physics.nu=2e-6"), "another scene");
    // and the intact file resumes (the run was complete: nothing to do, the same state)
    const std::string hash = run_json(out)["final_state_hash"];
    const testing::CommandResult r = resume_with(good);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(run_json(out)["final_state_hash"], hash);
    if (!HasFailure()) fs::remove_all(dir);
}

TEST(Checkpoint, ResumeNeedsACheckpointAndMatchingFrames) {
    const fs::path dir = fresh_dir("checkpoint_missing");
    EXPECT_EQ(run_isph(dir, "--resume " + quoted((dir / "nothing").string())).exit_code, 2);
    const fs::path out = checkpointed_run(dir);
    // a changed frame cannot go into the rebuilt video
    const fs::path frame = out / "frames" / "frame_00001.png";
    const std::string png = read_text(frame);
    fs::copy_file(out / "frames" / "frame_00000.png", frame, fs::copy_options::overwrite_existing);
    testing::CommandResult r = run_isph(dir, "--resume " + quoted(out.string()) + " --quiet");
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find("frame_00001.png"), std::string::npos) << r.err;
    fs::remove(frame);
    r = run_isph(dir, "--resume " + quoted(out.string()) + " --quiet");
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find("frame missing"), std::string::npos) << r.err;
    // a checkpoint needs --checkpoint-every: a plain run leaves none, and removes an old one
    ASSERT_EQ(run_isph(dir, quoted((dir / "scene.json").string()) + " --out " +
                                quoted(out.string()) + " --quiet")
                  .exit_code,
              0);
    EXPECT_FALSE(fs::exists(out / "checkpoint" / "state.isph"));
    r = run_isph(dir, "--resume " + quoted(out.string()));
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("no checkpoint"), std::string::npos) << r.err;
    if (!HasFailure()) fs::remove_all(dir);
}

TEST(Checkpoint, BlowUpStopsWithExitThreeKeepsFramesAndACheckpointThatReplaysIt) {
    const fs::path dir = fresh_dir("checkpoint_blowup");
    const fs::path out = dir / "out";
    // a fixed step 7x the stable one (0.1 sqrt(h / g) = 3.6 ms): the front goes through the far
    // wall at 0.225 s, after three outputs, and the wall-crossing check stops the run (at 14x the
    // first step already puts a particle through the bed; at 3x, dt = 0.01, particle collisions
    // carry it through)
    const double interval = 0.1;
    const std::string args =
        quoted(std::string(ISPH_SOURCE_DIR) + "/tests/golden/scenes/dam_break.json") + " --out " +
        quoted(out.string()) + " --set time.dt=0.025 --set time.output_interval=0.1 --quiet";
    const testing::CommandResult r = run_isph(dir, args + " --checkpoint-every 0.04");
    ASSERT_EQ(r.exit_code, 3) << r.err;
    EXPECT_NE(r.err.find("numerical failure at step"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("particle"), std::string::npos) << r.err;
    const json j = run_json(out);
    EXPECT_EQ(j["status"], "diverged");
    const int frames = j["frames"];
    ASSERT_GE(frames, 2);
    // the frames written before the failure are complete PNGs, and no temporary file is left
    for (int k = 0; k < frames; ++k) {
        char name[32];
        std::snprintf(name, sizeof name, "frame_%05d.png", k);
        const std::string png = read_text(out / "frames" / name);
        ASSERT_GT(png.size(), 8u) << name;
        EXPECT_EQ(png.substr(1, 3), "PNG") << name;
        EXPECT_EQ(png.substr(png.size() - 8, 4), "IEND") << name;
    }
    for (const auto& e : fs::recursive_directory_iterator(out))
        EXPECT_EQ(e.path().string().find(".tmp"), std::string::npos) << e.path();
    // the checkpoint holds the last output's state, and resuming replays the same failure
    EXPECT_DOUBLE_EQ(j["checkpoint"]["time"].get<double>(), interval * (frames - 1));
    const testing::CommandResult again =
        run_isph(dir, "--resume " + quoted(out.string()) + " --quiet");
    EXPECT_EQ(again.exit_code, 3) << again.err;
    const std::string first_line = r.err.substr(0, r.err.find('\n'));
    EXPECT_EQ(again.err.substr(0, again.err.find('\n')), first_line);
    if (!HasFailure()) fs::remove_all(dir);
}

}  // namespace
}  // namespace isph::checkpoint_test
