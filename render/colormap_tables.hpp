#pragma once
// Raw 256-entry colour tables behind colormap(); internal to libisph_render.
#include <array>

namespace isph::render::detail {

/// 256 sRGB entries, each (r, g, b) in [0, 1], entry 0 for t = 0 and entry 255 for t = 1.
using ColorTable = std::array<std::array<float, 3>, 256>;

extern const ColorTable kViridisTable;  // matplotlib "viridis"
extern const ColorTable kCividisTable;  // matplotlib "cividis"

}  // namespace isph::render::detail
