#pragma once
// PNG files via libpng. Knows nothing of the simulation: it writes and reads Images.
#include <string>

#include "image.hpp"

namespace isph::render {

/// Writes `image` as an 8-bit RGBA PNG. The data go to a temporary file in the same directory
/// which is then renamed over `path`, so a reader never sees a half-written file.
/// Throws OutputError (with `path` in the message) when the file cannot be written.
void write_png(const Image& image, const std::string& path);

/// Reads any PNG and converts it to 8-bit RGBA, top row first.
/// Throws std::runtime_error naming `path` when it cannot be read or decoded.
Image read_png(const std::string& path);

}  // namespace isph::render
