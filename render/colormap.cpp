#include "colormap.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "colormap_tables.hpp"

namespace isph::render {
namespace {

std::uint8_t to_byte(double c) {
    return static_cast<std::uint8_t>(std::lround(std::clamp(c, 0.0, 1.0) * 255.0));
}

// linear interpolation between the two table entries around t
Rgb lookup(const detail::ColorTable& table, double t) {
    const double s = t * 255.0;
    const int i0 = std::min(static_cast<int>(s), 254);
    const double f = s - i0;
    const auto& a = table[i0];
    const auto& b = table[i0 + 1];
    return {to_byte(a[0] + f * (b[0] - a[0])), to_byte(a[1] + f * (b[1] - a[1])),
            to_byte(a[2] + f * (b[2] - a[2]))};
}

// MATLAB's jet: three piecewise-linear ramps peaking at t = 3/4, 1/2, 1/4 (dark red .. dark blue)
Rgb jet(double t) {
    const double x = 4.0 * t;
    return {to_byte(1.5 - std::abs(x - 3.0)), to_byte(1.5 - std::abs(x - 2.0)),
            to_byte(1.5 - std::abs(x - 1.0))};
}

}  // namespace

Rgb colormap(const std::string& name, double t) {
    t = std::isnan(t) ? 0.0 : std::clamp(t, 0.0, 1.0);
    if (name == "viridis") return lookup(detail::kViridisTable, t);
    if (name == "cividis") return lookup(detail::kCividisTable, t);
    if (name == "jet") return jet(t);
    std::string valid;
    for (const std::string& n : colormap_names()) valid += (valid.empty() ? "" : ", ") + n;
    throw std::invalid_argument("unknown colormap '" + name + "' (valid: " + valid + ")");
}

Rgba colormap_rgba(const std::string& name, double t, std::uint8_t alpha) {
    const Rgb c = colormap(name, t);
    return {c.r, c.g, c.b, alpha};
}

bool is_colormap(const std::string& name) {
    const std::vector<std::string> names = colormap_names();
    return std::find(names.begin(), names.end(), name) != names.end();
}

std::vector<std::string> colormap_names() { return {"viridis", "cividis", "jet"}; }

}  // namespace isph::render
