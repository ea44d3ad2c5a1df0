#pragma once
// Where render tests may write files: <build>/test_output/render/ (created on demand).
#include <filesystem>
#include <string>

namespace isph::render::testing {

inline std::filesystem::path output_dir() {
    const std::filesystem::path dir =
        std::filesystem::path(ISPH_BINARY_DIR) / "test_output" / "render";
    std::filesystem::create_directories(dir);
    return dir;
}

inline std::string output_path(const std::string& name) { return (output_dir() / name).string(); }

}  // namespace isph::render::testing
