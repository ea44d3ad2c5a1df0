#include "render/text_overlay.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

#include "render/image_hash.hpp"

namespace isph::render::text_overlay_test {
namespace {

Image blank(int w, int h) {
    return Image{w, h, std::vector<std::uint8_t>(static_cast<std::size_t>(w) * h * 4, 255)};
}

// bounding box of pixels that differ from white: {x0, y0, x1, y1}, x1/y1 exclusive
std::array<int, 4> ink_box(const Image& img) {
    std::array<int, 4> b{img.width, img.height, 0, 0};
    for (int y = 0; y < img.height; ++y) {
        for (int x = 0; x < img.width; ++x) {
            const std::uint8_t* p = img.rgba.data() + (y * img.width + x) * 4;
            if (p[0] != 255 || p[1] != 255 || p[2] != 255) {
                b = {std::min(b[0], x), std::min(b[1], y), std::max(b[2], x + 1),
                     std::max(b[3], y + 1)};
            }
        }
    }
    return b;
}

TEST(TextOverlay, MeasureGrowsWithTextAndSize) {
    TextOverlay text;
    const TextExtent a = text.measure("p [Pa]", 16);
    EXPECT_GT(a.width, 20);
    EXPECT_LT(a.width, 16 * 6);
    EXPECT_GT(a.ascent, 8);
    EXPECT_GT(a.descent, 0);
    EXPECT_GT(text.measure("p [Pa] extra", 16).width, a.width);
    EXPECT_GT(text.measure("p [Pa]", 32).width, a.width);
    EXPECT_EQ(text.measure("", 16).width, 0);
}

TEST(TextOverlay, DrawsInkWhereAskedWithAntialiasing) {
    TextOverlay text;
    Image img = blank(120, 40);
    text.draw(img, "t = 0.25 s", 10, 28, 16, {0, 0, 0, 255});
    const std::array<int, 4> b = ink_box(img);
    EXPECT_GE(b[0], 9);  // starts at x (minus a pixel of bearing)
    EXPECT_LE(b[0], 13);
    EXPECT_LE(b[3], 28 + 5);   // nothing far below the baseline
    EXPECT_GE(b[1], 28 - 16);  // nor above the em box
    EXPECT_NEAR(b[2] - 10, text.measure("t = 0.25 s", 16).width, 3);
    // grey levels at glyph edges: coverage is blended, not thresholded
    int grey = 0;
    for (std::size_t i = 0; i < img.rgba.size(); i += 4)
        grey += img.rgba[i] > 0 && img.rgba[i] < 255;
    EXPECT_GT(grey, 10);
}

TEST(TextOverlay, AnchorsAlignTheString) {
    TextOverlay text;
    Image right = blank(200, 40);
    text.draw(right, "1500", 150, 28, 16, {0, 0, 0, 255}, TextAnchor::kRight);
    EXPECT_NEAR(ink_box(right)[2], 150, 2);
    Image centre = blank(200, 40);
    text.draw(centre, "1500", 100, 28, 16, {0, 0, 0, 255}, TextAnchor::kCenter);
    const std::array<int, 4> b = ink_box(centre);
    EXPECT_NEAR(0.5 * (b[0] + b[2]), 100, 2);
}

TEST(TextOverlay, DeterministicAndClipped) {
    TextOverlay a, b;
    Image i1 = blank(64, 24), i2 = blank(64, 24);
    a.draw(i1, "Höhe ρ", -5, 18, 14, {200, 0, 0, 255});  // UTF-8, partly off the left edge
    b.draw(i2, "Höhe ρ", -5, 18, 14, {200, 0, 0, 255});
    EXPECT_EQ(image_hash(i1), image_hash(i2));
    a.draw(i1, "off the bottom", 0, 500, 14, {0, 0, 0, 255});  // entirely outside: no-op
    EXPECT_EQ(image_hash(i1), image_hash(i2));
}

TEST(TextOverlay, MissingFontThrows) {
    EXPECT_THROW(TextOverlay("/nonexistent/font.ttf"), std::runtime_error);
}

}  // namespace
}  // namespace isph::render::text_overlay_test
