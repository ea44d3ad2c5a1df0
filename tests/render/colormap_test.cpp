#include "render/colormap.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <stdexcept>

namespace isph::render::colormap_test {
namespace {

// matplotlib 3.6 reference values (round(255 * cmap(t))), within one step of 8-bit rounding
void expect_near(Rgb got, Rgb want, int tol = 1) {
    EXPECT_LE(std::abs(got.r - want.r), tol) << "r " << int(got.r) << " vs " << int(want.r);
    EXPECT_LE(std::abs(got.g - want.g), tol) << "g " << int(got.g) << " vs " << int(want.g);
    EXPECT_LE(std::abs(got.b - want.b), tol) << "b " << int(got.b) << " vs " << int(want.b);
}

TEST(Colormap, ViridisKnownValues) {
    expect_near(colormap("viridis", 0.0), {68, 1, 84});
    expect_near(colormap("viridis", 0.5), {33, 145, 140});
    expect_near(colormap("viridis", 1.0), {253, 231, 37});
}

TEST(Colormap, CividisKnownValues) {
    expect_near(colormap("cividis", 0.0), {0, 34, 78});
    expect_near(colormap("cividis", 0.5), {125, 124, 120});
    expect_near(colormap("cividis", 1.0), {254, 232, 56});
}

TEST(Colormap, JetIsClassicMatlabJet) {
    expect_near(colormap("jet", 0.0), {0, 0, 128});
    expect_near(colormap("jet", 0.125), {0, 0, 255});
    expect_near(colormap("jet", 0.5), {128, 255, 128});
    expect_near(colormap("jet", 0.875), {255, 0, 0});
    expect_near(colormap("jet", 1.0), {128, 0, 0});
}

TEST(Colormap, ClampsOutOfRangeAndNan) {
    for (const std::string& name : colormap_names()) {
        EXPECT_EQ(colormap(name, -3.0), colormap(name, 0.0)) << name;
        EXPECT_EQ(colormap(name, 7.0), colormap(name, 1.0)) << name;
        EXPECT_EQ(colormap(name, std::nan("")), colormap(name, 0.0)) << name;
    }
}

TEST(Colormap, InterpolatesBetweenTableEntries) {
    // halfway between entries 0 and 1 lies between their colours
    const Rgb a = colormap("viridis", 0.0), b = colormap("viridis", 1.0 / 255.0);
    const Rgb m = colormap("viridis", 0.5 / 255.0);
    EXPECT_GE(m.b, std::min(a.b, b.b));
    EXPECT_LE(m.b, std::max(a.b, b.b));
    // viridis gets monotonically lighter in green
    int prev = -1;
    for (int k = 0; k <= 100; ++k) {
        const int g = colormap("viridis", k / 100.0).g;
        EXPECT_GE(g, prev);
        prev = g;
    }
}

TEST(Colormap, UnknownNameListsValidOnes) {
    try {
        colormap("rainbow", 0.5);
        FAIL() << "expected std::invalid_argument";
    } catch (const std::invalid_argument& e) {
        const std::string msg = e.what();
        EXPECT_NE(msg.find("rainbow"), std::string::npos) << msg;
        EXPECT_NE(msg.find("viridis, cividis, jet"), std::string::npos) << msg;
    }
}

TEST(Colormap, NamesAndPredicate) {
    const std::vector<std::string> names = colormap_names();
    ASSERT_EQ(names.size(), 3u);
    EXPECT_EQ(names.front(), "viridis");  // the default comes first
    for (const std::string& n : names) EXPECT_TRUE(is_colormap(n));
    EXPECT_FALSE(is_colormap("Viridis"));
    EXPECT_FALSE(is_colormap(""));
}

TEST(Colormap, RgbaCarriesAlpha) {
    const Rgba c = colormap_rgba("jet", 0.5, 77);
    EXPECT_EQ(c[3], 77);
    EXPECT_EQ(c[1], 255);
}

}  // namespace
}  // namespace isph::render::colormap_test
