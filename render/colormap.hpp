#pragma once
// Scalar -> colour maps for the particle field and the colour bar. Pure functions, no state.
#include <cstdint>
#include <string>
#include <vector>

#include "frame.hpp"

namespace isph::render {

/// 8-bit sRGB colour.
struct Rgb {
    std::uint8_t r = 0, g = 0, b = 0;
    friend bool operator==(const Rgb&, const Rgb&) = default;
};

/// Colour of t in [0, 1] (clamped; NaN maps to 0) under the named map: "viridis", "cividis"
/// (matplotlib's 256-entry tables, linearly interpolated) or "jet" (classic MATLAB jet).
/// Throws std::invalid_argument naming the valid maps when `name` is unknown.
Rgb colormap(const std::string& name, double t);

/// Same as colormap() with an alpha channel, in the Frame's colour type.
Rgba colormap_rgba(const std::string& name, double t, std::uint8_t alpha = 255);

/// True when `name` is a valid colormap name.
bool is_colormap(const std::string& name);

/// The valid names, the default ("viridis") first.
std::vector<std::string> colormap_names();

}  // namespace isph::render
