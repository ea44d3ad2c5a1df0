#include "colorbar.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <utility>

namespace isph::render {
namespace {

// relative slack so that ticks landing on vmin/vmax survive floating-point rounding
constexpr double kTickSlack = 1e-9;

// power of ten at or below |x| (x != 0)
int decade(double x) { return static_cast<int>(std::floor(std::log10(std::abs(x)) + kTickSlack)); }

}  // namespace

std::vector<double> nice_ticks(double vmin, double vmax, int max_ticks) {
    if (!std::isfinite(vmin) || !std::isfinite(vmax)) {
        throw std::invalid_argument("nice_ticks: bounds must be finite");
    }
    if (max_ticks < 2) throw std::invalid_argument("nice_ticks: max_ticks must be >= 2");
    if (vmin > vmax) std::swap(vmin, vmax);
    const double span = vmax - vmin;
    if (span <= 0.0) return {vmin};

    // the smallest 1-2-5 step whose multiples inside the range number at most max_ticks;
    // start a decade below span / max_ticks, since the count also depends on alignment
    const int e0 = static_cast<int>(std::floor(std::log10(span / max_ticks))) - 1;
    for (int e = e0;; ++e) {
        for (double m : {1.0, 2.0, 5.0}) {
            const double step = m * std::pow(10.0, e);
            // slack relative to the multiples' size, so huge offsets (1e5 + 1e-3) still work
            const double k_lo = vmin / step, k_hi = vmax / step;
            const double k0 = std::ceil(k_lo - kTickSlack * std::max(1.0, std::abs(k_lo)));
            const double k1 = std::floor(k_hi + kTickSlack * std::max(1.0, std::abs(k_hi)));
            if (k1 - k0 + 1 > max_ticks || k1 < k0) continue;
            std::vector<double> ticks;
            for (double k = k0; k <= k1; k += 1.0) {
                const double v = k * step;  // k * step, not accumulated: no drift
                ticks.push_back(std::abs(v) < step * kTickSlack ? 0.0 : v);
            }
            return ticks;
        }
    }
}

double tick_step(const std::vector<double>& ticks) {
    return ticks.size() < 2 ? 0.0 : ticks[1] - ticks[0];
}

std::string format_tick(double value, double step) {
    if (!std::isfinite(value)) return value > 0 ? "inf" : (value < 0 ? "-inf" : "nan");
    step = std::abs(step);
    if (step == 0.0 || !std::isfinite(step)) step = value == 0.0 ? 1.0 : std::abs(value);
    if (std::abs(value) < step * kTickSlack) value = 0.0;

    const int step_decade = decade(step);
    const int value_decade = value == 0.0 ? step_decade : decade(value);
    char buf[64];
    if (value != 0.0 && (value_decade >= 5 || step_decade <= -4)) {
        // scientific: mantissa digits down to the step's decade, exponent without padding
        const int digits = std::max(0, value_decade - step_decade);
        std::snprintf(buf, sizeof buf, "%.*e", digits, value);
        std::string s = buf;
        const std::size_t e = s.find('e');
        std::string mantissa = s.substr(0, e);
        const int exponent = std::stoi(s.substr(e + 1));
        return mantissa + "e" + std::to_string(exponent);
    }
    // decimals of the step itself (0.25 needs two, 0.2 one), capped for steps like 1/3
    int decimals = std::max(0, -step_decade);
    for (double scaled = step * std::pow(10.0, decimals);
         decimals < -step_decade + 3 && std::abs(scaled - std::round(scaled)) > 1e-6 * scaled;
         scaled *= 10.0) {
        ++decimals;
    }
    std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
    std::string s = buf;
    if (s[0] == '-' && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1);  // "-0.0"
    return s;
}

}  // namespace isph::render
