// sim/distributed/distributed_ppe: the PPE of a real step (still water in a tank, eq. (2.3)
// assembled by the step's own stages from P = 0) cut into contiguous blocks of rows, one a rank,
// and solved by hypre over all ranks. Its product is the one-rank product, its solution the
// one-rank direct solution (CHOLMOD) to 1e-12, the same bits on a second solve, and the solvers
// that need the whole matrix are refused. Run on 1, 2 and 3 ranks.
#include "sim/distributed/distributed_ppe.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "sim/distributed/comm.hpp"
#include "sim/distributed/halo.hpp"
#include "sim/distributed/owned_rows.hpp"
#include "sim/distributed/partition.hpp"
#include "sim/pressure/amg_preconditioner.hpp"
#include "sim/pressure/ppe_solver.hpp"
#include "step/stage_scene.hpp"

namespace isph::distributed::distributed_ppe_test {
namespace {

constexpr Real kDt = 2e-3;

// eq. (2.3) of the first step of still water 0.6 m x 0.4 m at d0 = 0.01 m (2,400 unknowns)
const PpeSystem& still_water_ppe() {
    static const PpeSystem ppe = [] {
        test::StageScene2 sc(test::tank_scene(0.6, 0.4, 0.01));
        std::fill(sc.s.particles.p.begin(), sc.s.particles.p.end(), 0.0);
        sc.geometry();
        predict_velocity<2>(sc.prm, sc.s, sc.ws, kDt);
        assemble_pressure_equation<2>(sc.prm, sc.s, sc.ws, kDt);
        return sc.ws.ppe;
    }();
    return ppe;
}

// this rank's contiguous block of rows: [first, first + count)
DistributedRows block_of(const CsrMatrix& A, std::int64_t* first_out = nullptr) {
    const Ranks me = world();
    const Index first = static_cast<Index>(static_cast<std::int64_t>(A.rows) * me.rank / me.size);
    const Index last =
        static_cast<Index>(static_cast<std::int64_t>(A.rows) * (me.rank + 1) / me.size);
    DistributedRows M;
    M.first_row = first;
    M.rows.rows = last - first;
    M.rows.row_ptr.push_back(0);
    for (Index i = first; i < last; ++i) {
        for (Index k = A.row_ptr[i]; k < A.row_ptr[i + 1]; ++k) {
            M.rows.col.push_back(A.col[k]);
            M.rows.val.push_back(A.val[k]);
        }
        M.rows.row_ptr.push_back(static_cast<Index>(M.rows.col.size()));
    }
    if (first_out) *first_out = first;
    EXPECT_EQ(offset_over_ranks(M.rows.rows), first);  // the blocks tile the rows in rank order
    return M;
}

std::vector<Real> block(const std::vector<Real>& v, const DistributedRows& M) {
    return {v.begin() + M.first_row, v.begin() + M.first_row + M.rows.rows};
}

// the largest |a - b| over all ranks' rows, relative to the largest |b|
Real relative_difference(const std::vector<Real>& a, const std::vector<Real>& b) {
    Real diff = 0, scale = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        diff = std::max(diff, std::abs(a[i] - b[i]));
        scale = std::max(scale, std::abs(b[i]));
    }
    return max_over_ranks(diff) / max_over_ranks(scale);
}

TEST(DistributedPpe, ProductIsTheOneRankProduct) {
    const PpeSystem& ppe = still_water_ppe();
    ASSERT_GT(ppe.A.rows, 2000);
    std::vector<Real> x(static_cast<std::size_t>(ppe.A.rows)), y(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) x[i] = std::sin(0.37 * i) + 0.01 * i;
    ppe.A.multiply(x, y);
    const DistributedRows M = block_of(ppe.A);
    const std::vector<Real> xb = block(x, M);
    std::vector<Real> yb(xb.size());
    multiply_distributed(M, xb, yb);
    // the same products, summed in hypre's order (its diagonal block first): round-off only
    EXPECT_LE(relative_difference(yb, block(y, M)), 1e-14);
}

// the hierarchy's sparser copy, each rank asking the others for their rows' largest entries, is
// the one-rank copy's block to the bit (the same entries, lumped in the same order)
TEST(DistributedPpe, SparserCopyIsTheOneRankCopy) {
    const PpeSystem& ppe = still_water_ppe();
    const CsrMatrix whole = sparsify_lumped(ppe.A, 0.3);
    ASSERT_LT(whole.nnz(), ppe.A.nnz());  // something was dropped
    const DistributedRows S = sparsify_lumped_distributed(block_of(ppe.A), 0.3);
    const DistributedRows expected = block_of(whole);
    EXPECT_EQ(S.first_row, expected.first_row);
    EXPECT_EQ(S.rows.row_ptr, expected.rows.row_ptr);
    EXPECT_EQ(S.rows.col, expected.rows.col);
    EXPECT_TRUE(S.rows.val == expected.rows.val);
}

// the direct one-rank solution is the reference. Its own recomputed residual is 1.1e-13, the
// floor of a residual in double precision on this matrix, so the solvers are asked for 5e-13: the
// solution then agrees to 1e-12 (measured 2e-14 to 3e-14 on 1 to 3 ranks at 5e-13; the test
// prints it)
void check_solution(PpeSolver solver) {
    const PpeSystem& ppe = still_water_ppe();
    std::vector<Real> exact(ppe.b.size(), 0.0);
    const SolveReport direct = solve_cholmod(ppe.A, ppe.b, exact, 1e-12);
    ASSERT_TRUE(direct.converged) << direct.relative_residual;
    const DistributedRows M = block_of(ppe.A);
    const std::vector<Real> b = block(ppe.b, M);
    PpeParams choice;
    choice.solver = solver;
    choice.tolerance = 5e-13;
    choice.max_iterations = 5000;
    std::vector<Real> p(b.size(), 0.0);
    const DistributedReport rep = solve_distributed(choice, M, b, p);
    EXPECT_TRUE(rep.converged) << rep.relative_residual;
    EXPECT_LE(rep.relative_residual, 5e-13);
    const Real diff = relative_difference(p, block(exact, M));
    EXPECT_LE(diff, 1e-12);
    if (world().rank == 0)
        std::printf(
            "%s over %d ranks: %d iterations, residual %.2e (direct: %.2e), "
            "|p - p_direct| / |p| = %.2e\n",
            std::string(solver_name(solver)).c_str(), world().size, rep.iterations,
            rep.relative_residual, direct.relative_residual, diff);
    // a second solve from the same start: the same bits (and the same on every rank's count)
    std::vector<Real> again(b.size(), 0.0);
    const DistributedReport rep2 = solve_distributed(choice, M, b, again);
    EXPECT_EQ(rep2.iterations, rep.iterations);
    EXPECT_TRUE(again == p);
}

TEST(DistributedPpe, AmgPcgIsTheDirectSolution) { check_solution(PpeSolver::AmgPcg); }
TEST(DistributedPpe, JacobiPcgIsTheDirectSolution) { check_solution(PpeSolver::JacobiPcg); }

// the scene's tolerance (1e-9 in 2D) is met on the true residual, from a warm start too
TEST(DistributedPpe, MeetsTheSceneToleranceFromAWarmStart) {
    const PpeSystem& ppe = still_water_ppe();
    const DistributedRows M = block_of(ppe.A);
    const std::vector<Real> b = block(ppe.b, M);
    PpeParams choice;  // amg-pcg at 1e-9
    std::vector<Real> p(b.size(), 0.0);
    const DistributedReport cold = solve_distributed(choice, M, b, p);
    EXPECT_TRUE(cold.converged);
    EXPECT_LE(cold.relative_residual, choice.tolerance);
    const DistributedReport warm = solve_distributed(choice, M, b, p);
    EXPECT_TRUE(warm.converged);
    EXPECT_LT(warm.iterations, cold.iterations);
}

// The distributed system as a distributed run would build it: Zoltan's parts of all particles
// (fluid and wall dummies), each rank's stages 1-5 run on its owned particles and its ghosts, and
// owned_rows() keeping the owned rows with global columns. The halo is two supports deep, so the
// values the owned rows read (div u* from the neighbours' u*, the neighbours' surface flags from
// their densities) are computed on complete neighbourhoods without an exchange between stages.
// The water moves (a smooth velocity field), so u*, div u* and the right-hand side vary. Every
// owned row and right-hand side is the one-rank system's to round-off (the neighbours come in
// another order), and the solution is the one-rank solution to the solver's tolerance.
TEST(DistributedPpe, AssembledOnOwnedAndGhostParticlesIsTheOneRankSystem) {
    const Ranks me = world();
    const std::string scene = test::tank_scene(0.6, 0.4, 0.01);
    auto stir = [](test::StageScene2& sc) {
        for (std::size_t i = 0; i < sc.size(); ++i)
            if (sc.fluid(i)) {
                const Vec<2>& x = sc.x(i);
                sc.s.particles.u[i] = Vec<2>(0.1 * std::sin(7 * x[0]) * std::cos(5 * x[1]),
                                             -0.05 * std::cos(3 * x[0] + 2 * x[1]));
            }
        std::fill(sc.s.particles.p.begin(), sc.s.particles.p.end(), 0.0);
    };
    auto stages_1_to_5 = [](test::StageScene2& sc) {
        sc.geometry();
        predict_velocity<2>(sc.prm, sc.s, sc.ws, kDt);
        assemble_pressure_equation<2>(sc.prm, sc.s, sc.ws, kDt);
    };
    test::StageScene2 whole(scene);
    stir(whole);
    stages_1_to_5(whole);
    const PpeSystem& S = whole.ws.ppe;

    // the parts: every rank offers a round-robin share of the particle indices (the global ids)
    std::vector<Vec<2>> x;
    std::vector<std::int64_t> id;
    for (std::size_t g = me.rank; g < whole.size(); g += me.size) {
        x.push_back(whole.x(g));
        id.push_back(static_cast<std::int64_t>(g));
    }
    const Routing to_owner = route_to(partition<2>(x, id, {PartitionMethod::rcb, 1.05}));
    std::vector<std::int64_t> owned = exchange(to_owner, std::span<const std::int64_t>(id));
    std::sort(owned.begin(), owned.end());
    std::vector<Vec<2>> owned_x;
    for (const std::int64_t g : owned) owned_x.push_back(whole.x(g));
    const Routing halo = find_halo<2>(owned_x, 2 * whole.prm.kernel.support());
    std::vector<std::int64_t> local = owned;
    const std::vector<std::int64_t> ghosts = exchange(halo, std::span<const std::int64_t>(owned));
    local.insert(local.end(), ghosts.begin(), ghosts.end());

    // this rank's particles: owned, then ghosts, with the state's fields as their owners hold them
    test::StageScene2 part(scene);
    Particles<2> mine;
    const Particles<2>& all = whole.s.particles;
    for (const std::int64_t g : local) {
        mine.add(all.x[g], all.u[g], all.m[g], all.rho_ref[g], all.kind[g], all.body[g],
                 all.n_wall[g]);  // with P = 0, as stir() left it
    }
    part.s.particles = mine;
    initialise<2>(part.prm, part.s, part.ws);  // the workspace's size
    for (std::size_t k = 0; k < local.size(); ++k) part.s.grad_p[k] = whole.s.grad_p[local[k]];
    stages_1_to_5(part);
    const OwnedRows R = owned_rows(part.ws.ppe.A, part.ws.ppe.b, part.ws.ppe.row_of_particle,
                                   part.ws.ppe.particle_of_row, owned.size(), halo);

    // every row's global number is the one-rank row of its particle, renumbered: compare each
    // owned row entry by entry through the particles' ids
    EXPECT_EQ(sum_over_ranks(static_cast<std::int64_t>(R.A.rows.rows)), S.A.rows);
    int rows_differing = 0;
    Real worst = 0;
    std::vector<std::int64_t> id_of_global(static_cast<std::size_t>(S.A.rows), -1);
    {
        std::vector<double> ids(static_cast<std::size_t>(S.A.rows), 0.0);
        for (Index r = 0; r < R.A.rows.rows; ++r)
            ids[R.A.first_row + r] = static_cast<double>(local[R.particle_of_row[r]]);
        ids = sum_over_ranks(std::span<const double>(ids));  // every global row's particle
        for (std::size_t k = 0; k < ids.size(); ++k)
            id_of_global[k] = static_cast<std::int64_t>(ids[k]);
    }
    for (Index r = 0; r < R.A.rows.rows; ++r) {
        const std::int64_t g = local[R.particle_of_row[r]];
        const Index sr = S.row_of_particle[g];
        std::vector<std::pair<std::int64_t, Real>> here, there;
        for (Index k = R.A.rows.row_ptr[r]; k < R.A.rows.row_ptr[r + 1]; ++k)
            here.emplace_back(id_of_global[R.A.rows.col[k]], R.A.rows.val[k]);
        for (Index k = S.A.row_ptr[sr]; k < S.A.row_ptr[sr + 1]; ++k)
            there.emplace_back(S.particle_of_row[S.A.col[k]], S.A.val[k]);
        std::sort(here.begin(), here.end());
        std::sort(there.begin(), there.end());
        Real scale = 0;
        for (const auto& e : there) scale = std::max(scale, std::abs(e.second));
        bool same = sr >= 0 && here.size() == there.size();
        for (std::size_t k = 0; same && k < here.size(); ++k) {
            same = here[k].first == there[k].first;
            worst = std::max(worst, std::abs(here[k].second - there[k].second) / scale);
        }
        const Real b_scale = std::max(std::abs(S.b[sr]), 1e-300);
        worst = std::max(worst, std::abs(R.b[r] - S.b[sr]) / std::max(b_scale, scale * 1e-3));
        if (!same) ++rows_differing;
    }
    EXPECT_EQ(rows_differing, 0) << "rank " << me.rank;
    EXPECT_LE(max_over_ranks(worst), 1e-12);

    // the solution: the one-rank solve's to the tolerance asked (at 1e-11: within 1e-9 of it)
    std::vector<Real> exact(S.b.size(), 0.0);
    ASSERT_TRUE(solve_cholmod(S.A, S.b, exact, 1e-12).converged);
    PpeParams choice;
    choice.tolerance = 1e-11;
    std::vector<Real> p(R.b.size(), 0.0);
    EXPECT_TRUE(solve_distributed(choice, R.A, R.b, p).converged);
    Real diff = 0, scale = 0;
    for (Index r = 0; r < R.A.rows.rows; ++r) {
        const Real e = exact[S.row_of_particle[local[R.particle_of_row[r]]]];
        diff = std::max(diff, std::abs(p[r] - e));
        scale = std::max(scale, std::abs(e));
    }
    EXPECT_LE(max_over_ranks(diff) / max_over_ranks(scale), 1e-9);
    const Real worst_anywhere = max_over_ranks(worst);  // collective: outside the rank-0 branch
    if (me.rank == 0)
        std::printf("assembled on %d ranks: %lld ghosts on rank 0 (%zu owned), worst entry %.2e\n",
                    me.size, static_cast<long long>(ghosts.size()), owned.size(), worst_anywhere);
}

TEST(DistributedPpe, SolversThatFactorTheWholeMatrixAreRefused) {
    EXPECT_EQ(distributed_solver_problem(PpeSolver::AmgPcg, 4), "");
    EXPECT_EQ(distributed_solver_problem(PpeSolver::JacobiPcg, 4), "");
    EXPECT_EQ(distributed_solver_problem(PpeSolver::Cholmod, 1), "");
    EXPECT_NE(
        distributed_solver_problem(PpeSolver::Cholmod, 2).find("\"cholmod\" runs on one rank"),
        std::string::npos);
    EXPECT_NE(distributed_solver_problem(PpeSolver::IcPcg, 3).find("use \"amg-pcg\""),
              std::string::npos);
    const PpeSystem& ppe = still_water_ppe();
    const DistributedRows M = block_of(ppe.A);
    const std::vector<Real> b = block(ppe.b, M);
    std::vector<Real> p(b.size(), 0.0);
    PpeParams choice;
    choice.solver = PpeSolver::IcPcg;
    EXPECT_THROW(solve_distributed(choice, M, b, p), std::invalid_argument);  // before hypre
}

}  // namespace
}  // namespace isph::distributed::distributed_ppe_test
