#pragma once
// The free surface as a line: the 0.5 level of a smoothed colour field of the fluid particles,
// traced by marching squares. Pure geometry, in world coordinates [m]; no GL here.
#include <array>
#include <vector>

namespace isph::render {

using Point2 = std::array<float, 2>;
using Segment2 = std::array<Point2, 2>;

/// Segments of the level c = 1/2 of c(x) = sum_j w(|x - x_j|) / c_full, with
/// w(r) = (1 - r^2/R^2)^3 for r < R = 2 d0 and c_full the sum over a full d0 lattice (so c is
/// about 1 inside the fluid and 0 outside; the level lies about d0/2 beyond the outermost
/// particles, where a disc of diameter d0 ends). Grid cells of d0/2; saddles resolved by the
/// cell centre's value.
std::vector<Segment2> surface_line(const std::vector<Point2>& fluid, float d0);

}  // namespace isph::render
