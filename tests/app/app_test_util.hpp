#pragma once
// Running the built isph-render on inline scenes written to a per-test directory under
// <build>/test_output/app/, and reading what it wrote.
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace isph::testing {

/// A fresh, empty <build>/test_output/app/<name>/.
inline std::filesystem::path fresh_dir(const std::string& name) {
    const std::filesystem::path dir =
        std::filesystem::path(ISPH_BINARY_DIR) / "test_output" / "app" / name;
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

inline std::string read_text(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

inline void write_text(const std::filesystem::path& p, const std::string& text) {
    std::ofstream(p, std::ios::binary) << text;
}

/// Single-quoted for /bin/sh.
inline std::string quoted(const std::string& s) {
    std::string r = "'";
    for (char c : s) r += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return r + "'";
}

struct CommandResult {
    int exit_code = -1;
    std::string out, err;
};

/// Runs `isph-render <args>` (args already shell-quoted where needed) with stdout and stderr
/// captured in `dir`. OMP_WAIT_POLICY=passive keeps a multi-threaded child from spinning
/// against other processes on a busy machine (it does not change any result).
inline CommandResult run_isph(const std::filesystem::path& dir, const std::string& args) {
    const std::filesystem::path out = dir / "cmd.stdout", err = dir / "cmd.stderr";
    const std::string cmd = "OMP_WAIT_POLICY=passive " + quoted(ISPH_RENDER_EXE) + " " + args +
                            " >" + quoted(out.string()) + " 2>" + quoted(err.string());
    const int status = std::system(cmd.c_str());
    CommandResult r;
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = read_text(out);
    r.err = read_text(err);
    return r;
}

/// --set arguments that shorten scenes/wave_paddle.json's tank to `length` m (its beach the last
/// 0.3 m, from length - 0.3 m), at d0 = 0.02 m, with no frames
inline std::string short_paddle_tank(const std::string& length, const std::string& toe) {
    return " --set d0=0.02 --set 'domain.max=[" + length + ".3, 1.6]' --set 'fluid.0.box.max=[" +
           length + ".0, 0.3]' --set 'walls.0.max=[" + length + ".0, 1.2]' --set 'walls.1.min=[" +
           toe + ", 0.0]' --set 'walls.1.max=[" + length + ".0, 1.0]' --set walls.1.toe_x=" + toe +
           " --set output.frames=false";
}

/// 2D still water, d0 = 0.1 m: 0.4 m x 0.3 m of water in a 0.4 m wide tank (12 fluid
/// particles), 0.05 s with outputs at 0, 0.025 and 0.05 s, 160 x 96 images, three probes.
constexpr const char* kTinyStillWater = R"({
  "name": "tiny_still_water",
  "dimension": 2,
  "domain": {"min": [-0.6, -0.6], "max": [1.0, 0.8]},
  "d0": 0.1,
  "fluid": [{"box": {"min": [0, 0], "max": [0.4, 0.3]}}],
  "walls": [{"type": "tank", "min": [0, 0], "max": [0.4, 0.5]}],
  "time": {"end": 0.05, "output_interval": 0.025},
  "probes": [
    {"type": "pressure", "name": "p_bottom", "at": [0.2, 0.05]},
    {"type": "surface_height", "name": "h_mid", "x": 0.2},
    {"type": "front", "name": "front"}
  ],
  "render": {"width": 160, "height": 96, "fps": 10}
})";

}  // namespace isph::testing
