#include "image_compare.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include "colormap.hpp"

namespace isph::render {
namespace {

void check_image(const Image& img, const char* which) {
    if (img.width < 0 || img.height < 0 ||
        img.rgba.size() != static_cast<std::size_t>(img.width) * img.height * 4) {
        throw std::invalid_argument(std::string("compare_images: image ") + which +
                                    ": size does not match its pixel data");
    }
}

void check_options(const CompareOptions& opt) {
    if (opt.tolerance < 0 || opt.tolerance > 255)
        throw std::invalid_argument("compare_images: tolerance must be in [0, 255], got " +
                                    std::to_string(opt.tolerance));
    if (!(opt.max_fraction >= 0 && opt.max_fraction <= 1))  // also rejects NaN
        throw std::invalid_argument("compare_images: max_fraction must be in [0, 1]");
    if (!is_colormap(opt.colormap))
        throw std::invalid_argument("compare_images: unknown colormap '" + opt.colormap + "'");
}

// A pale grey of the source pixel (composited over white): the scene stays recognisable
// behind the heat map, yet no grey can be mistaken for a colour-map entry.
std::uint8_t faded_grey(const std::uint8_t* p) {
    const double luma = 0.299 * p[0] + 0.587 * p[1] + 0.114 * p[2];
    const double a = p[3] / 255.0;
    const double over_white = luma * a + 255.0 * (1.0 - a);
    return static_cast<std::uint8_t>(std::lround(191.0 + over_white / 4.0));  // 191..255
}

// "%g" with `digits` significant digits
std::string fmt(double v, int digits) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.*g", digits, v);
    return buf;
}

}  // namespace

CompareResult compare_images(const Image& a, const Image& b, const CompareOptions& opt) {
    check_image(a, "A");
    check_image(b, "B");
    check_options(opt);

    CompareResult r;
    r.width = a.width;
    r.height = a.height;
    r.other_width = b.width;
    r.other_height = b.height;
    r.tolerance = opt.tolerance;
    r.max_fraction = opt.max_fraction;
    r.same_size = a.width == b.width && a.height == b.height;
    if (!r.same_size) {
        r.reason = "sizes differ (" + std::to_string(a.width) + "x" + std::to_string(a.height) +
                   " vs " + std::to_string(b.width) + "x" + std::to_string(b.height) + ")";
        return r;
    }

    // colour of each possible max difference, computed once instead of per pixel
    std::array<Rgb, 256> heat;
    for (int d = 0; d < 256; ++d) heat[d] = colormap(opt.colormap, d / 255.0);

    r.pixels = static_cast<std::int64_t>(a.width) * a.height;
    r.diff = Image{a.width, a.height, std::vector<std::uint8_t>(a.rgba.size())};
    std::uint64_t sum_abs = 0, sum_sq = 0;  // exact integer sums: no rounding drift
    for (int y = 0; y < a.height; ++y) {
        for (int x = 0; x < a.width; ++x) {
            const std::size_t i = (static_cast<std::size_t>(y) * a.width + x) * 4;
            const std::uint8_t* pa = a.rgba.data() + i;
            const std::uint8_t* pb = b.rgba.data() + i;
            int pixel_max = 0;
            for (int c = 0; c < 4; ++c) {
                const int d = std::abs(int(pa[c]) - int(pb[c]));
                pixel_max = std::max(pixel_max, d);
                sum_abs += static_cast<std::uint64_t>(d);
                sum_sq += static_cast<std::uint64_t>(d * d);
            }
            r.max_diff = std::max(r.max_diff, pixel_max);
            std::uint8_t* out = r.diff.rgba.data() + i;
            if (pixel_max > opt.tolerance) {
                ++r.differing;
                if (r.bbox.empty()) {
                    r.bbox = {x, y, x, y};
                } else {
                    r.bbox.x0 = std::min(r.bbox.x0, x);
                    r.bbox.x1 = std::max(r.bbox.x1, x);
                    r.bbox.y1 = y;  // rows are scanned in order
                }
                const Rgb c = heat[pixel_max];
                out[0] = c.r, out[1] = c.g, out[2] = c.b;
            } else {
                out[0] = out[1] = out[2] = faded_grey(pa);
            }
            out[3] = 255;
        }
    }
    if (r.pixels > 0) {
        const double channels = 4.0 * static_cast<double>(r.pixels);
        r.fraction = static_cast<double>(r.differing) / static_cast<double>(r.pixels);
        r.mean_abs_diff = static_cast<double>(sum_abs) / channels;
        r.rmse = std::sqrt(static_cast<double>(sum_sq) / channels);
    }
    r.passed = r.fraction <= opt.max_fraction;
    return r;
}

std::string describe(const CompareOptions& opt) {
    return "tolerance " + std::to_string(opt.tolerance) + ", max fraction " +
           fmt(opt.max_fraction, 6);
}

std::string summary_line(const CompareResult& r, const std::string& a_name,
                         const std::string& b_name) {
    std::string line = a_name == b_name ? a_name : a_name + " vs " + b_name;
    line += ": ";
    if (!r.same_size) {
        line += r.reason;
    } else {
        line += std::to_string(r.differing) + " of " + std::to_string(r.pixels) +
                " pixels differ (" + fmt(100.0 * r.fraction, 3) + "%)";
        if (!r.bbox.empty())
            line += " in x " + std::to_string(r.bbox.x0) + ".." + std::to_string(r.bbox.x1) +
                    ", y " + std::to_string(r.bbox.y0) + ".." + std::to_string(r.bbox.y1);
        // the largest difference is reported even when within the tolerance
        line += "; max difference " + std::to_string(r.max_diff) + "/255, RMSE " + fmt(r.rmse, 3);
    }
    CompareOptions used;
    used.tolerance = r.tolerance;
    used.max_fraction = r.max_fraction;
    line += r.passed ? " -> PASS (" : " -> FAIL (";
    return line + describe(used) + ")";
}

}  // namespace isph::render
