// The free-surface line of a block of particles on a d0 lattice is a closed contour on the
// block's edge (d0/2 beyond the outermost particles, where their discs end), whose length is
// the block's perimeter less what its rounded corners cut off; no fluid, no line.
#include "render/surface_line.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

namespace isph::render::surface_line_test {
namespace {

// particles at ((i + 1/2) d0, (j + 1/2) d0) filling [0, W] x [0, H]
std::vector<Point2> block(float W, float H, float d0) {
    std::vector<Point2> p;
    for (int j = 0; (j + 0.5f) * d0 < H; ++j)
        for (int i = 0; (i + 0.5f) * d0 < W; ++i) p.push_back({(i + 0.5f) * d0, (j + 0.5f) * d0});
    return p;
}

// distance from the boundary of [0, W] x [0, H]
double to_box_edge(const Point2& q, double W, double H) {
    const double x = q[0], y = q[1];
    const double dx = std::max({-x, 0.0, x - W}), dy = std::max({-y, 0.0, y - H});
    if (dx > 0 || dy > 0) return std::hypot(dx, dy);
    return std::min({x, W - x, y, H - y});
}

TEST(SurfaceLine, BlockIsOutlinedOnItsEdge) {
    const float d0 = 0.05f, W = 1.0f, H = 0.5f;
    const std::vector<Segment2> s = surface_line(block(W, H, d0), d0);
    ASSERT_FALSE(s.empty());
    double length = 0, worst = 0;
    for (const Segment2& g : s) {
        length += std::hypot(g[1][0] - g[0][0], g[1][1] - g[0][1]);
        for (const Point2& q : g) {
            // away from the corners the line runs along the edge
            const bool near_corner =
                (q[0] < 2 * d0 || q[0] > W - 2 * d0) && (q[1] < 2 * d0 || q[1] > H - 2 * d0);
            if (!near_corner) worst = std::max(worst, to_box_edge(q, W, H));
        }
    }
    EXPECT_LT(worst, 0.25 * d0) << "the line strays from the block's edge";
    const double perimeter = 2 * (W + H);
    EXPECT_NEAR(length, perimeter, 0.05 * perimeter);
    // closed: every endpoint is shared by exactly two segments
    std::map<std::pair<long, long>, int> ends;
    for (const Segment2& g : s)
        for (const Point2& q : g) ++ends[{std::lround(q[0] * 1e5), std::lround(q[1] * 1e5)}];
    for (const auto& [key, count] : ends) EXPECT_EQ(count, 2);
}

TEST(SurfaceLine, NoFluidNoLine) {
    EXPECT_TRUE(surface_line({}, 0.01f).empty());
    // a lone particle: a small closed loop around it, within one d0
    const std::vector<Segment2> s = surface_line({{0.3f, 0.4f}}, 0.1f);
    for (const Segment2& g : s)
        for (const Point2& q : g) EXPECT_LT(std::hypot(q[0] - 0.3f, q[1] - 0.4f), 0.1f);
}

}  // namespace
}  // namespace isph::render::surface_line_test
