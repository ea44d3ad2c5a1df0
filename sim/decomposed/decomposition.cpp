#include "sim/decomposed/decomposition.hpp"

#include <algorithm>
#include <stdexcept>
#include <type_traits>

#include "sim/boundaries/open_boundary.hpp"
#include "sim/boundaries/wall_leak.hpp"
#include "sim/distributed/distributed_ppe.hpp"
#include "sim/distributed/halo.hpp"
#include "sim/distributed/owned_rows.hpp"
#include "sim/state/diagnostics.hpp"

namespace isph {

namespace {

// every array of a rank's particles: the state's own, the lagged pressure gradient and the ids
template <int D, class F>
void each_field(SimState<D>& s, std::vector<std::int64_t>& id, F&& f) {
    s.particles.for_each_array(f);
    f(s.grad_p);
    f(id);
}

// the particles sent per `route`, then in ascending id (collective)
template <int D>
void migrate(SimState<D>& s, std::vector<std::int64_t>& id, const distributed::Routing& route) {
    each_field(s, id, [&](auto& v) {
        using T = typename std::decay_t<decltype(v)>::value_type;
        v = distributed::exchange<T>(route, std::span<const T>(v.data(), v.size()));
    });
    const std::vector<std::int32_t> order = distributed::order_by_id(id);
    each_field(s, id, [&](auto& v) {
        std::decay_t<decltype(v)> sorted(v.size());
        for (std::size_t k = 0; k < order.size(); ++k) sorted[k] = v[order[k]];
        v.swap(sorted);
    });
}

// what Zoltan balances: a fluid or body particle brings a PPE row besides its neighbour sums,
// about four times a wall dummy's work in the 1 m column's stage times (integer weights, whose
// sums are exact in any order)
double work_of(Kind k) { return k == Kind::Wall ? 1.0 : 4.0; }

// the rank whose block of ids [n r / N, n (r + 1) / N) holds id g
int block_rank(std::int64_t g, std::int64_t n, int ranks) {
    int r = static_cast<int>(g * ranks / std::max<std::int64_t>(n, 1));
    while (r + 1 < ranks && n * (r + 1) / ranks <= g) ++r;
    while (r > 0 && n * r / ranks > g) --r;
    return r;
}

// every value of a body's state, for rank 0's to reach every rank
template <int D, class F>
void each_value(BodyState<D>& b, F&& f) {
    for_each_component(b.centre, f);
    for_each_component(b.orientation, f);
    for_each_component(b.velocity, f);
    for_each_component(b.omega, f);
    for_each_component(b.force, f);
    for_each_component(b.torque, f);
}

// rank 0's body states on every rank (a resumed run's are read there only; collective)
template <int D>
void bodies_of_rank_0(std::vector<BodyState<D>>& bodies) {
    std::vector<Real> mine;
    for (BodyState<D>& b : bodies) each_value(b, [&](Real& v) { mine.push_back(v); });
    const std::vector<Real> all = distributed::gather_to_all(std::span<const Real>(mine));
    std::size_t at = 0;
    for (BodyState<D>& b : bodies) each_value(b, [&](Real& v) { v = all[at++]; });
}

// throws the lowest failing rank's SimulationDiverged on every rank, once some rank failed
// (collective)
[[noreturn]] void throw_first_failure(const std::string& failure, long long step, Real time) {
    const Real t_failed = distributed::max_over_ranks(failure.empty() ? 0.0 : time);
    std::vector<std::int64_t> mine{step, static_cast<std::int64_t>(failure.size())};
    for (const char c : failure) mine.push_back(static_cast<unsigned char>(c));
    std::vector<int> count;
    const std::vector<std::int64_t> all = distributed::gather_to_all(mine, count);
    std::size_t at = 0;
    for (std::size_t r = 0; r < count.size(); at += static_cast<std::size_t>(count[r++])) {
        if (all[at + 1] == 0) continue;
        std::string what;
        for (std::int64_t k = 0; k < all[at + 1]; ++k)
            what += static_cast<char>(all[at + 2 + static_cast<std::size_t>(k)]);
        throw SimulationDiverged("rank " + std::to_string(r) + ": " + what, all[at], t_failed);
    }
    throw std::logic_error("throw_first_failure: no rank failed");
}

}  // namespace

template <int D>
DecompositionProblem decomposition_problem(const Params<D>& prm, int ranks) {
    if (ranks <= 1) return {};
    const std::string solver = distributed::distributed_solver_problem(prm.ppe.solver, ranks);
    if (!solver.empty()) return {"/solver/type", solver};
    return {};
}

template <int D>
Decomposition<D>::Decomposition(const SimState<D>& whole, distributed::PartitionOptions options,
                                Real halo_supports)
    : options_(options), halo_supports_(halo_supports) {
    const distributed::Ranks me = distributed::world();
    // rank 0's time, step and dt for all (a resumed run's come from its checkpoint there)
    const double mine[3] = {whole.time, static_cast<double>(whole.step), whole.dt_prev};
    const std::vector<double> all = distributed::gather_to_all(std::span<const double>(mine));
    s_.time = all[0];
    s_.step = static_cast<long long>(all[1]);
    s_.dt_prev = all[2];
    s_.bodies = whole.bodies;
    bodies_of_rank_0(s_.bodies);
    if (me.rank == 0) {
        s_.particles = whole.particles;
        s_.grad_p = whole.grad_p;
        id_.resize(whole.particles.size());
        for (std::size_t g = 0; g < id_.size(); ++g) id_[g] = static_cast<std::int64_t>(g);
    }
    n_owned_ = id_.size();
    // to the blocks of ids, then Zoltan's parts
    repartition();
}

template <int D>
void Decomposition<D>::repartition() {
    const distributed::Ranks me = distributed::world();
    const std::int64_t n = distributed::sum_over_ranks(static_cast<std::int64_t>(n_owned_));
    n_whole_ = n;
    // first to the blocks of ids, so that Zoltan sees the same input whatever the parts were
    std::vector<int> to(n_owned_);
    for (std::size_t i = 0; i < n_owned_; ++i) to[i] = block_rank(id_[i], n, me.size);
    migrate(s_, id_, distributed::route_to(to));
    const Particles<D>& pa = s_.particles;
    std::vector<double> weight(pa.size());
    for (std::size_t i = 0; i < pa.size(); ++i) weight[i] = work_of(pa.kind[i]);
    to = distributed::partition<D>(pa.x, id_, options_, weight);
    migrate(s_, id_, distributed::route_to(to));
    n_owned_ = id_.size();
    hierarchy_.forget();  // its rows were the old parts' particles
}

template <int D>
double Decomposition<D>::load_imbalance() const {
    return distributed::imbalance(last_work_);
}

template <int D>
bool Decomposition<D>::rebalance() {
    if (load_imbalance() <= kRepartitionAbove) return false;
    repartition();
    return true;
}

template <int D>
void Decomposition<D>::add_ghosts(Real support, Real supports) {
    halo_ = distributed::find_halo<D>(std::span<const Vec<D>>(s_.particles.x.data(), n_owned_),
                                      supports * support);
    each_field(s_, id_, [&](auto& v) {
        using T = typename std::decay_t<decltype(v)>::value_type;
        const std::vector<T> ghosts =
            distributed::exchange<T>(halo_, std::span<const T>(v.data(), n_owned_));
        v.insert(v.end(), ghosts.begin(), ghosts.end());
    });
    // a ghost within one support of an owned particle is within the halo's reach of it, so
    // that owned particle is one this rank sends as a ghost: only those are looked at
    std::vector<char> sent(n_owned_, 0);
    for (const std::int32_t i : halo_.send_index) sent[static_cast<std::size_t>(i)] = 1;
    std::vector<Vec<D>> edge;
    for (std::size_t i = 0; i < n_owned_; ++i)
        if (sent[i]) edge.push_back(s_.particles.x[i]);
    const std::vector<std::uint8_t> inner = distributed::within_reach<D>(
        edge, std::span<const Vec<D>>(s_.particles.x).subspan(n_owned_), support);
    rows_needed_.assign(n_owned_, 1);
    rows_needed_.insert(rows_needed_.end(), inner.begin(), inner.end());
}

template <int D>
void Decomposition<D>::drop_ghosts() {
    each_field(s_, id_, [&](auto& v) { v.resize(n_owned_); });
}

template <int D>
const Params<D>& Decomposition<D>::rank_model(const Params<D>& prm) {
    if (prm.bodies.empty() && prm.moving_walls.empty()) return prm;
    if (rank_model_of_ != &prm) {
        rank_model_ = prm;
        rank_model_.particles_built = -1;  // local indices: nothing was taken out of them
        rank_model_of_ = &prm;
    }
    for (BodyModel<D>& m : rank_model_.bodies) {
        m.particles.clear();
        m.q_body.clear();
    }
    for (MovingWall<D>& w : rank_model_.moving_walls) {
        w.particles.clear();
        w.x0.clear();
    }
    const Particles<D>& pa = s_.particles;
    // the whole model's lists are in index order, that is in id order; they hold walls and
    // bodies, which come after all the fluid, so the fluid taken out lowered their ids by as many
    const std::int64_t removed = prm.particles_built < 0 ? 0 : prm.particles_built - n_whole_;
    auto at_of = [&](const std::vector<Index>& whole, std::size_t i) {
        const auto built = static_cast<Index>(id_[i] + removed);
        const auto at = std::lower_bound(whole.begin(), whole.end(), built);
        if (at == whole.end() || *at != built)
            throw std::logic_error("Decomposition: particle " + std::to_string(id_[i]) +
                                   " is not one of its body's or wall's");
        return static_cast<std::size_t>(at - whole.begin());
    };
    for (std::size_t i = 0; i < pa.size(); ++i) {
        if (pa.kind[i] == Kind::Wall && pa.body[i] >= 0 &&
            static_cast<std::size_t>(pa.body[i]) < prm.walls.size() &&
            prm.walls[static_cast<std::size_t>(pa.body[i])].moving >= 0) {
            const auto m =
                static_cast<std::size_t>(prm.walls[static_cast<std::size_t>(pa.body[i])].moving);
            const std::size_t k = at_of(prm.moving_walls[m].particles, i);
            rank_model_.moving_walls[m].particles.push_back(static_cast<Index>(i));
            rank_model_.moving_walls[m].x0.push_back(prm.moving_walls[m].x0[k]);
            continue;
        }
        if (pa.kind[i] != Kind::Solid) continue;
        const auto b = static_cast<std::size_t>(pa.body[i]);
        const std::size_t k = at_of(prm.bodies[b].particles, i);
        rank_model_.bodies[b].particles.push_back(static_cast<Index>(i));
        rank_model_.bodies[b].q_body.push_back(prm.bodies[b].q_body[k]);
    }
    return rank_model_;
}

template <int D>
std::vector<Real> Decomposition<D>::from_all_ranks(std::span<const Real> mine) const {
    return distributed::gather_to_all(mine);
}

template <int D>
StepReport Decomposition<D>::advance(const Params<D>& prm, StepWorkspace<D>& ws, Real t_next) {
    add_ghosts(prm.kernel.support(), halo_supports_);
    const Params<D>& stepped = rank_model(prm);
    // a failure found on one rank stops every rank, with its diagnosis: the ranks agree on
    // whether any failed after the step and after the checks of its end
    std::string failure;
    long long failed_step = 0;
    Real failed_time = 0;
    auto attempt = [&](auto&& f) {
        try {
            f();
        } catch (const SimulationDiverged& e) {
            failure = e.what();
            failed_step = e.step();
            failed_time = e.time();
        }
        if (distributed::max_over_ranks(failure.empty() ? 0.0 : 1.0) > 0) {
            drop_ghosts();  // the state stays what the owners hold
            throw_first_failure(failure, failed_step, failed_time);
        }
    };
    StepReport rep;
    ws.ranks = this;
    attempt([&] { rep = isph::advance<D>(stepped, s_, ws, t_next); });
    ws.ranks = nullptr;
    // the report's values over the owned particles of all ranks (a ghost's are its owner's)
    Index surface = 0;
    for (std::size_t i = 0; i < n_owned_; ++i) surface += ws.surface[i];
    rep.surface_particles = static_cast<Index>(distributed::sum_over_ranks(std::int64_t{surface}));
    rep.ppe_rows = static_cast<Index>(ppe_rows_);
    rep.pushed_out = static_cast<Index>(distributed::sum_over_ranks(std::int64_t{rep.pushed_out}));
    rep.ventilated = static_cast<Index>(distributed::sum_over_ranks(std::int64_t{rep.ventilated}));
    // the step's work here: every local particle's stages, and the PPE rows three times over
    // (counts, not times: the decision to repartition must not depend on the machine's load)
    last_work_ = static_cast<double>(s_.particles.size()) + 3.0 * static_cast<double>(owned_rows_);
    rep.p_max = distributed::max_over_ranks(rep.p_max);
    rep.p_min = distributed::min_over_ranks(rep.p_min);
    rep.closest_pair = distributed::min_over_ranks(rep.closest_pair);
    drop_ghosts();
    // the checks of the step's end (advance() leaves them to the coupling) on the owned
    // particles: a ghost near the halo's edge moved on a cut neighbourhood
    Index inside = 0;
    std::vector<std::int64_t> gone;
    attempt([&] {
        inside = check_walls_hold<D>(prm, s_.particles, s_.step - 1, s_.time);
        // the domain as an open boundary, in the one-process step's order
        if (prm.remove_leaving_fluid) gone = take_out_leaving_fluid(prm);
        check_state<D>(prm, s_);
    });
    rep.inside_walls = static_cast<Index>(distributed::sum_over_ranks(std::int64_t{inside}));
    if (prm.remove_leaving_fluid) rep.removed = renumber_after_removal(gone);
    return rep;
}

template <int D>
std::vector<std::int64_t> Decomposition<D>::take_out_leaving_fluid(const Params<D>& prm) {
    std::vector<std::uint8_t> kept;
    std::vector<std::int64_t> gone;
    if (remove_leaving_fluid<D>(prm, s_, &kept) == 0) return gone;
    // the ids go with their particles at once, so that a failure found after this (the
    // state's check) leaves the owned arrays and ids of one length
    std::size_t w = 0;
    for (std::size_t i = 0; i < id_.size(); ++i) {
        if (kept[i])
            id_[w++] = id_[i];
        else
            gone.push_back(id_[i]);
    }
    id_.resize(w);
    n_owned_ = w;
    return gone;
}

template <int D>
Index Decomposition<D>::renumber_after_removal(const std::vector<std::int64_t>& gone) {
    // most steps take nothing out: a sum over the ranks says so, cheaper than the gather
    if (distributed::sum_over_ranks(static_cast<std::int64_t>(gone.size())) == 0) return 0;
    std::vector<int> count;
    std::vector<std::int64_t> all = distributed::gather_to_all(gone, count);
    // every id less the ids taken out below it: each particle's index in the whole state, as
    // the one-process step leaves it (fluid first, so a wall's or body's less all of them)
    std::sort(all.begin(), all.end());
    for (std::int64_t& g : id_) g -= std::lower_bound(all.begin(), all.end(), g) - all.begin();
    n_whole_ -= static_cast<std::int64_t>(all.size());
    hierarchy_.forget();  // its rows' keys are the owned particles' indices, which moved
    return static_cast<Index>(all.size());
}

template <int D>
void Decomposition<D>::gather(SimState<D>& whole, bool everywhere) const {
    SimState<D> all = s_;
    std::vector<std::int64_t> id = id_;
    if (everywhere) {
        const int ranks = distributed::world().size;
        std::vector<int> rank;
        std::vector<std::int32_t> index;
        for (std::size_t i = 0; i < n_owned_; ++i)
            for (int r = 0; r < ranks; ++r) {
                rank.push_back(r);
                index.push_back(static_cast<std::int32_t>(i));
            }
        migrate(all, id, distributed::route_pairs(rank, index));
    } else {
        migrate(all, id, distributed::route_to(std::vector<int>(n_owned_, 0)));
    }
    whole.time = s_.time;
    whole.step = s_.step;
    whole.dt_prev = s_.dt_prev;
    whole.bodies = s_.bodies;
    if (!everywhere && distributed::world().rank != 0) return;
    whole.particles = std::move(all.particles);
    whole.grad_p = std::move(all.grad_p);
}

template <int D>
Real Decomposition<D>::largest(Real local) const {
    return distributed::max_over_ranks(local);
}

template <int D>
SolveReport Decomposition<D>::solve(const PpeParams& choice, PpeSystem& ppe,
                                    std::span<Real> p_rows) {
    const distributed::OwnedRows o = distributed::owned_rows(ppe.A, ppe.b, ppe.row_of_particle,
                                                             ppe.particle_of_row, n_owned_, halo_);
    // the owned rows are copied for hypre: the local matrix is not read again this step, and
    // it would be the copy's size again at the peak of the setup
    std::vector<Index>().swap(ppe.A.col);
    std::vector<Real>().swap(ppe.A.val);
    std::vector<Real> p(o.particle_of_row.size());
    for (std::size_t k = 0; k < p.size(); ++k)
        p[k] = p_rows[static_cast<std::size_t>(ppe.row_of_particle[o.particle_of_row[k]])];
    const distributed::DistributedReport d = distributed::solve_distributed(
        choice, o.A, o.b, p, &hierarchy_, {o.particle_of_row, static_cast<std::int32_t>(n_owned_)});
    // every local row: an owned one its solution, a ghost's 0 (the step's GhostRefresh::Pressure
    // gives the ghosts their owners' P once the Dirichlet values are in)
    std::vector<Real> p_particle(s_.particles.size(), 0.0);
    for (std::size_t k = 0; k < p.size(); ++k) p_particle[o.particle_of_row[k]] = p[k];
    for (Index r = 0; r < ppe.A.rows; ++r) p_rows[r] = p_particle[ppe.particle_of_row[r]];
    owned_rows_ = p.size();
    ppe_rows_ = distributed::sum_over_ranks(static_cast<std::int64_t>(p.size()));
    SolveReport rep;
    rep.iterations = d.iterations;
    rep.relative_residual = d.relative_residual;
    rep.converged = d.converged;
    rep.preconditioner_setup = d.preconditioner_setup;
    rep.setup_seconds = d.setup_seconds;
    return rep;
}

template <int D>
void Decomposition<D>::refresh(GhostRefresh point, SimState<D>& s) {
    if (point == GhostRefresh::Pressure)
        distributed::refresh_ghosts(halo_, std::span<Real>(s.particles.p), n_owned_);
    else
        distributed::refresh_ghosts(halo_, std::span<Vec<D>>(s.particles.u), n_owned_);
}

template DecompositionProblem decomposition_problem<2>(const Params<2>&, int);
template DecompositionProblem decomposition_problem<3>(const Params<3>&, int);
template class Decomposition<2>;
template class Decomposition<3>;

}  // namespace isph
