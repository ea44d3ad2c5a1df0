// The water entry of a free-falling cylinder (scenes/validation/water_entry_cylinder.json,
// D = 0.11 m, density ratio 1, 2.955 m/s at entry) against the BEM of
// data/reference/water_entry_cylinder_ratio1.csv at D/22, with and without the ventilation of
// its cavity (Params::body_ventilation, free_surface.hpp), and ventilate_bodies() on a
// hand-made particle set.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "run_scene.hpp"
#include "sim/core/neighbour_grid.hpp"
#include "sim/surface/free_surface.hpp"

namespace isph::water_entry_test {
namespace {

constexpr Real kD = 0.11, kG = 9.81;
constexpr Real kGap = 0.01, kContact = 0.0034037;  // the scene's start above the water [m, s]

// (t sqrt(g/D), penetration / D) of the BEM, up to t sqrt(g/D) = t_max
std::vector<std::pair<Real, Real>> bem(Real t_max) {
    std::ifstream f(std::string(ISPH_REFERENCE_DIR) + "/water_entry_cylinder_ratio1.csv");
    std::vector<std::pair<Real, Real>> rows;
    std::string line;
    while (std::getline(f, line)) {
        if (line.empty() || line[0] == '#' || line.rfind("density", 0) == 0) continue;
        std::stringstream ss(line);
        std::string ratio, kind, t, pen;
        std::getline(ss, ratio, ',');
        std::getline(ss, kind, ',');
        std::getline(ss, t, ',');
        std::getline(ss, pen, ',');
        if (kind == "BEM_numerical" && std::stod(t) > 0 && std::stod(t) <= t_max)
            rows.emplace_back(std::stod(t), std::stod(pen));
    }
    return rows;
}

// the largest |penetration - BEM| / D at the BEM's times up to t sqrt(g/D) = t_max, and its sign
Real entry_error(const std::vector<std::string>& sets, Real t_max) {
    test::Run2 r("validation/water_entry_cylinder.json", sets);
    const Real y0 = r.s.bodies[0].centre[1];
    const Real t_end = kContact + t_max * std::sqrt(kD / kG);
    std::vector<Real> ts{r.s.time}, pen{-kGap / kD};
    while (r.s.time < t_end) {
        advance<2>(r.prm, r.s, r.ws, t_end);
        ts.push_back((r.s.time - kContact) * std::sqrt(kG / kD));
        pen.push_back((y0 - kGap - r.s.bodies[0].centre[1]) / kD);
    }
    ts[0] = -kContact * std::sqrt(kG / kD);
    const auto ref = bem(t_max);
    EXPECT_GE(ref.size(), 5u) << "BEM rows not found under " << ISPH_REFERENCE_DIR;
    Real worst = 0;
    for (const auto& [t, p] : ref) {
        std::size_t k = 1;
        while (k + 1 < ts.size() && ts[k] < t) ++k;
        const Real w = (t - ts[k - 1]) / (ts[k] - ts[k - 1]);
        const Real e = pen[k - 1] + w * (pen[k] - pen[k - 1]) - p;
        if (std::abs(e) > std::abs(worst)) worst = e;
    }
    return worst;
}

TEST(WaterEntry, VentilatedCylinderFollowsTheBemAtD22) {
    // to t sqrt(g/D) = 0.6 (penetration 1.1 D): within 0.03 D of the BEM (the bound; the
    // BEM and Sun et al. 2018 differ by up to 0.036 D there). Measured: +0.017 D at most
    EXPECT_LT(std::abs(entry_error({}, 0.6)), 0.03);
}

TEST(WaterEntry, WithoutVentilationTheWaterClingsAndTheCylinderSinksTooDeep) {
    // the cause, measured: the water beside the body near the surface holds it under suction
    // and pulls it down (+0.068 D at t sqrt(g/D) = 0.59, +0.10 D by 1.1)
    EXPECT_GT(entry_error({"method.body_ventilation=false"}, 0.6), 0.05);
}

TEST(WaterEntry, VentilationLiftsOnlySuctionBesideABodyNearTheSurface) {
    // a row of fluid particles, a body particle at the left end
    Particles<2> pa;
    const Real d0 = 0.01;
    for (int i = 0; i < 8; ++i)
        pa.add(Vec<2>(i * d0, 0), Vec<2>::Zero(), 0.1, 1000, Kind::Fluid, -1);
    pa.add(Vec<2>(-d0, 0), Vec<2>::Zero(), 0.1, 1000, Kind::Solid, 0);
    const QuinticKernel<2> kernel{1.3 * d0};
    CellGrid<2> grid;
    NeighbourList<2> nb;
    build_neighbours<2>(pa.x, kernel, grid, nb);
    // the body reaches particles 0-2 (3h = 3.9 d0, particle 2 is 3 d0 from it); 0, 1 and 5 are
    // near the surface, 2 is not
    std::vector<std::uint8_t> near{1, 1, 0, 0, 0, 1, 0, 0, 1};
    std::vector<Real> p{-100, 50, -100, -100, -100, -100, -100, -100, -300};
    EXPECT_EQ(ventilate_bodies<2>(pa, nb, near, p), 1);
    // suction beside the body near the surface is lifted to 0; a pressure, a suction deeper
    // down, far from the body, or in the body is kept
    const std::vector<Real> want{0, 50, -100, -100, -100, -100, -100, -100, -300};
    EXPECT_EQ(p, want);
}

}  // namespace
}  // namespace isph::water_entry_test
