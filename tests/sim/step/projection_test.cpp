// Stages 5 and 6 of the step (sim/step/projection.cpp): the pressure Poisson equation, eq.
// (2.3) with the Laplacian of eq. (2.16), assembled and solved on still water, where its
// solution is the hydrostatic pressure rho g (H - y) (the walls' Neumann term balances u* = dt g),
// and the diagnosis of a solve that cannot converge.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "sim/state/diagnostics.hpp"
#include "stage_scene.hpp"

namespace isph::projection_test {
namespace {

using test::StageScene2;

constexpr Real kW = 1.0, kH = 0.5, kD0 = 0.025, kDt = 2e-3;

std::string still_water(const std::string& solver) {
    return test::tank_scene(kW, kH, kD0, R"(, "solver": )" + solver);
}

// stages 1-6 of one step from P = 0 (so that the answer is the solve's, not the hydrostatic
// initial state's warm start); the lagged gradient stays the still water's rho0 g
SolveReport project(StageScene2& sc, Index* rows = nullptr) {
    std::fill(sc.s.particles.p.begin(), sc.s.particles.p.end(), 0.0);
    sc.geometry();
    predict_velocity<2>(sc.prm, sc.s, sc.ws, kDt);
    const Index r = assemble_pressure_equation<2>(sc.prm, sc.s, sc.ws, kDt);
    if (rows) *rows = r;
    return solve_pressure<2>(sc.prm, sc.s, sc.ws, kDt);
}

// the largest |P - P_exact| over the fluid, as a fraction of rho g H
template <class Exact>
Real worst_error(const StageScene2& sc, Exact&& exact) {
    Real worst = 0;
    for (std::size_t i = 0; i < sc.size(); ++i)
        if (sc.fluid(i)) worst = std::max(worst, std::abs(sc.s.particles.p[i] - exact(sc.x(i)[1])));
    return worst / (sc.prm.rho0 * 9.81 * kH);
}

// the paper's P = 0 at the surface particles, whose centres are d0/2 below the water's edge:
// the hydrostatic pressure from there, rho g (H - d0/2 - y)
TEST(Projection, StillWaterIsHydrostaticFromTheSurfaceRow) {
    StageScene2 sc(still_water(R"({"type": "jacobi-pcg", "tolerance": 1e-12})"));
    Index rows = 0;
    const SolveReport rep = project(sc, &rows);
    EXPECT_TRUE(rep.converged);
    // the unknowns: the fluid less its top row (walls are off the matrix under the mirror rule)
    EXPECT_EQ(rows, 40 * 20 - 40);
    const Real rg = sc.prm.rho0 * 9.81;
    const Real err = worst_error(sc, [&](Real y) { return rg * (kH - 0.5 * kD0 - y); });
    std::printf(
        "[ measure ] P = 0 rows: max |P - rho g (H - d0/2 - y)| = %.3e rho g H, %d "
        "iterations\n",
        err, static_cast<int>(rep.iterations));
    // the corrected Laplacian and the mirror rule are exact for a linear P, so what is left
    // is the solver's 1e-12 residual through the matrix's condition (measured 7e-14); the
    // offset of the Dirichlet row (d0/2, 2.5% of rho g H here) or a factor on dt is far above
    EXPECT_LT(err, 1e-10);
    // the surface row holds exactly the Dirichlet value
    for (std::size_t i = 0; i < sc.size(); ++i)
        if (sc.ws.surface[i]) {
            EXPECT_EQ(sc.s.particles.p[i], 0.0) << "particle " << i;
        }
}

// surface_pressure "half_spacing": each surface particle holds rho g d0/2 (the pressure half a
// spacing below the water's edge), so P = rho g (H - y) everywhere, surface row included
TEST(Projection, StillWaterIsHydrostaticWithHalfSpacingSurfaceValues) {
    StageScene2 sc(still_water(R"({"type": "jacobi-pcg", "tolerance": 1e-12})"),
                   {"method.surface_pressure=\"half_spacing\""});
    const SolveReport rep = project(sc);
    EXPECT_TRUE(rep.converged);
    const Real rg = sc.prm.rho0 * 9.81;
    const Real err = worst_error(sc, [&](Real y) { return rg * (kH - y); });
    std::printf("[ measure ] half spacing: max |P - rho g (H - y)| = %.3e rho g H\n", err);
    EXPECT_LT(err, 1e-10);  // as above: the solver's residual (measured 5e-14)
}

// the solve is warm-started from P^n: from the hydrostatic P itself a converged solve takes
// (almost) no iteration, and the answer is the same
TEST(Projection, WarmStartFromTheAnswerNeedsNoIterations) {
    StageScene2 sc(still_water(R"({"type": "jacobi-pcg", "tolerance": 1e-9})"));
    project(sc);
    const std::vector<Real> p1 = sc.s.particles.p;
    predict_velocity<2>(sc.prm, sc.s, sc.ws, kDt);
    assemble_pressure_equation<2>(sc.prm, sc.s, sc.ws, kDt);
    const SolveReport rep = solve_pressure<2>(sc.prm, sc.s, sc.ws, kDt);
    EXPECT_LE(rep.iterations, 1);
    for (std::size_t i = 0; i < sc.size(); ++i)
        if (sc.fluid(i)) {
            EXPECT_NEAR(sc.s.particles.p[i], p1[i], 1e-6 * sc.prm.rho0 * 9.81 * kH);
        }
}

// one CG iteration cannot reach 1e-12 from P = 0: the run stops with the solver's name, the
// residual and the settings to change
TEST(Projection, SolveThatCannotConvergeThrowsNamingTheSolver) {
    StageScene2 sc(
        still_water(R"({"type": "jacobi-pcg", "tolerance": 1e-12, "max_iterations": 1})"));
    sc.s.step = 3;
    try {
        project(sc);
        FAIL() << "a solve of 1 iteration converged to 1e-12";
    } catch (const SimulationDiverged& e) {
        const std::string msg = e.what();
        EXPECT_NE(msg.find("pressure Poisson solve (jacobi-pcg, 760 unknowns) did not converge "
                           "at step 3"),
                  std::string::npos)
            << msg;
        EXPECT_NE(msg.find("max_iterations 1)"), std::string::npos) << msg;
        EXPECT_EQ(e.step(), 3);
    }
}

}  // namespace
}  // namespace isph::projection_test
