#pragma once
// Colour-bar axis: where the ticks go and how their numbers read. Pure, no GL.
#include <string>
#include <vector>

namespace isph::render {

/// Tick values inside [vmin, vmax] (ends included, up to rounding) on a 1-2-5 step
/// (1, 2 or 5 times a power of ten), at most `max_ticks` of them and as many as that allows.
/// The order of vmin and vmax does not matter; ticks come back ascending. vmin == vmax gives
/// the single tick {vmin}. Throws std::invalid_argument for non-finite bounds or max_ticks < 2.
std::vector<double> nice_ticks(double vmin, double vmax, int max_ticks);

/// The step between ticks (0 for fewer than two ticks).
double tick_step(const std::vector<double>& ticks);

/// Tick label for `value` on an axis with tick spacing `step`: just enough decimals to tell
/// neighbouring ticks apart ("0.25", "-1500", "0"), or compact scientific notation ("2.5e5",
/// "1e-4") when the labels would otherwise be long. Never prints "-0".
std::string format_tick(double value, double step);

}  // namespace isph::render
