// Tests of render/image_compare: counts, error measures and bounding box against hand-made
// changes, the tolerance and max_fraction thresholds, the heat map, and size mismatches.
#include "render/image_compare.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include "render/colormap.hpp"

namespace isph::render::image_compare_test {
namespace {

// a non-uniform opaque test image, so the faded background is not one flat grey
Image pattern(int w, int h) {
    Image img{w, h, std::vector<std::uint8_t>(static_cast<std::size_t>(w) * h * 4)};
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            std::uint8_t* p = img.rgba.data() + (y * w + x) * 4;
            p[0] = static_cast<std::uint8_t>(40 + x * 3);
            p[1] = static_cast<std::uint8_t>(60 + y * 5);
            p[2] = static_cast<std::uint8_t>((x * 7 + y * 13) & 0x7f);
            p[3] = 255;
        }
    }
    return img;
}

std::uint8_t* px(Image& img, int x, int y) { return img.rgba.data() + (y * img.width + x) * 4; }
const std::uint8_t* px(const Image& img, int x, int y) {
    return img.rgba.data() + (y * img.width + x) * 4;
}
bool is_grey(const std::uint8_t* p) { return p[0] == p[1] && p[1] == p[2]; }

TEST(ImageCompare, IdenticalImagesPassWithZeroDifference) {
    const Image a = pattern(20, 10);
    const CompareResult r = compare_images(a, a);
    EXPECT_TRUE(r.same_size);
    EXPECT_TRUE(r.passed);
    EXPECT_TRUE(r.reason.empty());
    EXPECT_EQ(r.pixels, 200);
    EXPECT_EQ(r.differing, 0);
    EXPECT_EQ(r.fraction, 0.0);
    EXPECT_EQ(r.max_diff, 0);
    EXPECT_EQ(r.mean_abs_diff, 0.0);
    EXPECT_EQ(r.rmse, 0.0);
    EXPECT_TRUE(r.bbox.empty());
    ASSERT_EQ(r.diff.width, 20);
    ASSERT_EQ(r.diff.height, 10);
    ASSERT_EQ(r.diff.rgba.size(), 200u * 4);
    for (int y = 0; y < 10; ++y)
        for (int x = 0; x < 20; ++x) {
            EXPECT_TRUE(is_grey(px(r.diff, x, y))) << x << "," << y;
            EXPECT_GE(px(r.diff, x, y)[0], 191) << x << "," << y;  // pale
        }
    EXPECT_EQ(summary_line(r, "f.png", "f.png"),
              "f.png: 0 of 200 pixels differ (0%); max difference 0/255, RMSE 0 -> PASS "
              "(tolerance 0, max fraction 0)");
}

// three pixels changed: (2,1) red +3, (7,4) green -2, (5,8) alpha -1
struct ImageCompareSmallChange : ::testing::Test {
    Image a = pattern(12, 9);
    Image b = [this] {
        Image c = a;
        px(c, 2, 1)[0] += 3;
        px(c, 7, 4)[1] -= 2;
        px(c, 5, 8)[3] -= 1;
        return c;
    }();
};

TEST_F(ImageCompareSmallChange, PassesAtToleranceOfTheLargestChange) {
    CompareOptions opt;
    opt.tolerance = 3;
    const CompareResult r = compare_images(a, b, opt);
    EXPECT_TRUE(r.passed);
    EXPECT_EQ(r.differing, 0);
    EXPECT_EQ(r.max_diff, 3);  // reported even when within the tolerance
    EXPECT_TRUE(r.bbox.empty());
    EXPECT_DOUBLE_EQ(r.mean_abs_diff, (3.0 + 2.0 + 1.0) / (12 * 9 * 4));
    EXPECT_DOUBLE_EQ(r.rmse, std::sqrt((9.0 + 4.0 + 1.0) / (12 * 9 * 4)));
}

TEST_F(ImageCompareSmallChange, FailsBelowItCountingOnlyPixelsAboveTheTolerance) {
    CompareOptions opt;
    opt.tolerance = 1;  // (2,1) and (7,4) exceed it, (5,8) does not
    const CompareResult r = compare_images(a, b, opt);
    EXPECT_FALSE(r.passed);
    EXPECT_EQ(r.differing, 2);
    EXPECT_DOUBLE_EQ(r.fraction, 2.0 / 108);
    EXPECT_EQ(r.max_diff, 3);
    EXPECT_EQ(r.bbox, (DiffBox{2, 1, 7, 4}));
    EXPECT_FALSE(is_grey(px(r.diff, 2, 1)));
    EXPECT_FALSE(is_grey(px(r.diff, 7, 4)));
    EXPECT_TRUE(is_grey(px(r.diff, 5, 8)));  // within the tolerance: background

    opt.tolerance = 0;  // now all three count
    const CompareResult r0 = compare_images(a, b, opt);
    EXPECT_FALSE(r0.passed);
    EXPECT_EQ(r0.differing, 3);
    EXPECT_EQ(r0.bbox, (DiffBox{2, 1, 7, 8}));
    EXPECT_EQ(summary_line(r0, "before/f.png", "after/f.png"),
              "before/f.png vs after/f.png: 3 of 108 pixels differ (2.78%) in x 2..7, y 1..8; "
              "max difference 3/255, RMSE 0.18 -> FAIL (tolerance 0, max fraction 0)");
}

TEST_F(ImageCompareSmallChange, MaxFractionAllowsThatManyPixels) {
    CompareOptions opt;
    opt.max_fraction = 3.0 / 108;  // exactly the share that differs
    EXPECT_TRUE(compare_images(a, b, opt).passed);
    opt.max_fraction = 2.0 / 108;
    const CompareResult r = compare_images(a, b, opt);
    EXPECT_FALSE(r.passed);
    EXPECT_EQ(r.differing, 3);
}

TEST(ImageCompare, VeryDifferentImageFailsAndTheHeatMapMarksTheChange) {
    const Image a = pattern(16, 8);
    Image b = a;
    for (int y = 2; y <= 5; ++y)
        for (int x = 3; x <= 10; ++x) {
            std::uint8_t* p = px(b, x, y);
            p[0] = static_cast<std::uint8_t>(255 - p[0]);
            p[1] = 0;
            p[2] = 255;
        }
    CompareOptions opt;
    opt.tolerance = 10;
    opt.max_fraction = 0.1;
    const CompareResult r = compare_images(a, b, opt);
    EXPECT_FALSE(r.passed);
    EXPECT_EQ(r.differing, 32);
    EXPECT_DOUBLE_EQ(r.fraction, 0.25);
    EXPECT_EQ(r.bbox, (DiffBox{3, 2, 10, 5}));
    ASSERT_EQ(r.diff.width, 16);
    ASSERT_EQ(r.diff.height, 8);
    ASSERT_EQ(r.diff.rgba.size(), 16u * 8 * 4);
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 16; ++x) {
            const std::uint8_t* d = px(r.diff, x, y);
            EXPECT_EQ(d[3], 255);
            const bool inside = x >= 3 && x <= 10 && y >= 2 && y <= 5;
            if (!inside) {
                EXPECT_TRUE(is_grey(d)) << x << "," << y;
                continue;
            }
            // coloured by this pixel's max channel difference through the jet map
            const std::uint8_t* pa = px(a, x, y);
            const std::uint8_t* pb = px(b, x, y);
            int m = 0;
            for (int c = 0; c < 4; ++c) m = std::max(m, std::abs(int(pa[c]) - int(pb[c])));
            const Rgb want = colormap("jet", m / 255.0);
            EXPECT_EQ((Rgb{d[0], d[1], d[2]}), want) << x << "," << y;
            EXPECT_FALSE(is_grey(d)) << x << "," << y;
        }
}

TEST(ImageCompare, HeatMapUsesTheChosenColormap) {
    const Image a{1, 1, {0, 0, 0, 255}};
    const Image b{1, 1, {255, 0, 0, 255}};
    CompareOptions opt;
    opt.colormap = "viridis";
    const CompareResult r = compare_images(a, b, opt);
    const Rgb top = colormap("viridis", 1.0);
    EXPECT_EQ((Rgb{r.diff.rgba[0], r.diff.rgba[1], r.diff.rgba[2]}), top);
}

TEST(ImageCompare, SizeMismatchFailsWithAReason) {
    const Image a = pattern(16, 8);
    const Image b = pattern(8, 16);
    const CompareResult r = compare_images(a, b);
    EXPECT_FALSE(r.same_size);
    EXPECT_FALSE(r.passed);
    EXPECT_EQ(r.reason, "sizes differ (16x8 vs 8x16)");
    EXPECT_TRUE(r.diff.rgba.empty());
    EXPECT_EQ(summary_line(r, "x.png", "x.png"),
              "x.png: sizes differ (16x8 vs 8x16) -> FAIL (tolerance 0, max fraction 0)");
    EXPECT_FALSE(compare_images(a, Image{}).passed);  // an empty image is just another size
}

TEST(ImageCompare, RejectsBadOptionsAndMalformedImages) {
    const Image a = pattern(4, 4);
    CompareOptions opt;
    opt.tolerance = 256;
    EXPECT_THROW(compare_images(a, a, opt), std::invalid_argument);
    opt = {};
    opt.max_fraction = std::nan("");
    EXPECT_THROW(compare_images(a, a, opt), std::invalid_argument);
    opt = {};
    opt.colormap = "rainbow";
    EXPECT_THROW(compare_images(a, a, opt), std::invalid_argument);
    Image broken = a;
    broken.rgba.pop_back();
    EXPECT_THROW(compare_images(a, broken), std::invalid_argument);
}

}  // namespace
}  // namespace isph::render::image_compare_test
