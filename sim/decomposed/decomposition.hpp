#pragma once
// Decomposition<D>: one simulation over several MPI ranks. Every rank owns a part of the
// particles (Zoltan's, sim/distributed/partition.hpp) and, for each step, receives as ghosts the
// other ranks' particles within two kernel supports of its own. It then runs the one-process step
// (advance(), sim/step/isph_step.hpp) on its owned particles and ghosts, with itself as the
// step's RankCoupling: dt and the shifting speed are the largest over all ranks, the PPE's owned
// rows are solved as one hypre system over all ranks (sim/distributed/distributed_ppe.hpp), and
// the ghosts take their owners' pressure after the solve and their velocity after the correction.
// Two supports, because the owned rows of stages 1-5 read values that a ghost one support out
// computes from its own neighbours (div u*, the surface flags). After the step the ghosts are
// dropped: only owned values are ever kept. So a ghost beyond one support of every owned
// particle is a neighbour only (no row of its own in the neighbour list), and the stages whose
// ghost results are overwritten or dropped (the ghosts' PPE rows, the correction, shifting)
// skip the ghosts.
//
// New parts are made at an output time once the load has drifted (the largest rank's work in the
// last step, its particles with ghosts and its PPE rows, over the mean above kRepartitionAbove),
// and from the state alone: the particles go first to the rank of their id's block, then to
// Zoltan's part of that. So parts made from a gathered state (a resume) are the parts the run made
// from its own. Between repartitions a particle keeps its owner wherever it moves (the halo follows
// the positions, so the results do not depend on it, only the balance does), and the PPE's
// hierarchy is kept between steps as on one rank (amg_reuse), keyed by the owned particle: new
// parts set up a new one.
//
// Moving walls (the paddle) follow their trajectory on every rank, each rank placing its local
// wall particles. Rigid bodies: every rank holds every body's state and moves it alike. A rank
// steps a model whose bodies and moving walls list its local particles of them (owned, then
// ghosts: rank_model()), and a body's sums run over the owned ones and then over the ranks in
// rank order (RankSums), so that the bodies and their particles are the same bits on every rank.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "sim/distributed/comm.hpp"
#include "sim/distributed/distributed_ppe.hpp"
#include "sim/distributed/partition.hpp"
#include "sim/model/params.hpp"
#include "sim/state/sim_state.hpp"
#include "sim/step/isph_step.hpp"

namespace isph {

/// What a scene models that a run over `ranks` ranks cannot (yet) split, or "" if nothing. Each
/// problem names the scene's JSON path that asks for it.
struct DecompositionProblem {
    std::string pointer;  // the scene's JSON path, e.g. "/bodies"
    std::string what;
};
template <int D>
DecompositionProblem decomposition_problem(const Params<D>& prm, int ranks);

template <int D>
class Decomposition final : public RankCoupling<D> {
   public:
    /// Rank 0's `whole` (built, or read from a checkpoint; its particles in global id order) is
    /// dealt out, the other ranks' are not read; each rank keeps its part (collective).
    /// `halo_supports`: the ghosts' depth in kernel supports (2 is what the step needs; less is
    /// for the tests that show it).
    Decomposition(const SimState<D>& whole, distributed::PartitionOptions options,
                  Real halo_supports = 2);

    /// One step of every rank's particles, landing on t_next as advance() does (collective).
    /// The report's counts and extremes are over all ranks.
    StepReport advance(const Params<D>& prm, StepWorkspace<D>& ws, Real t_next);

    /// New parts from the state alone (collective): see the file's comment.
    void repartition();
    /// repartition() if the load drifted past kRepartitionAbove (collective); returns whether.
    bool rebalance();
    static constexpr double kRepartitionAbove = 1.10;

    /// The whole state in global id order into `whole` on rank 0, or on every rank if
    /// `everywhere` (collective). Other ranks get the time, step and dt only.
    void gather(SimState<D>& whole, bool everywhere = false) const;

    /// This rank's own particles (between steps: no ghosts), and the time, step and dt.
    const SimState<D>& owned() const { return s_; }
    /// Their global ids (each one's index in the whole state), in ascending order.
    std::span<const std::int64_t> owned_ids() const { return {id_.data(), n_owned_}; }

    /// f(particles) with this rank's ghosts within one kernel support `support` of its owned
    /// particles, after its owned_count() own particles, which come first; the ghosts are
    /// dropped again after (collective). For an output that sums over the neighbours of the
    /// owned particles: one support is all such a sum reads, where a step needs its halo's.
    template <class F>
    void with_ghosts(Real support, F&& f) {
        add_ghosts(support, 1);
        struct Drop {
            Decomposition& d;
            ~Drop() { d.drop_ghosts(); }
        } drop{*this};
        f(static_cast<const Particles<D>&>(s_.particles));
    }

    Real largest(Real local) const override;
    std::size_t owned_count() const override { return n_owned_; }
    std::vector<Real> from_all_ranks(std::span<const Real> mine) const override;
    SolveReport solve(const PpeParams& choice, PpeSystem& ppe, std::span<Real> p_rows) override;
    void refresh(GhostRefresh point, SimState<D>& s) override;
    std::span<const std::uint8_t> rows_needed() const override { return rows_needed_; }

   private:
    /// The largest rank's share of the last step's work over the mean (1: balanced; collective).
    double load_imbalance() const;
    /// The ghosts within `supports` kernel supports, and which of them get neighbour rows.
    void add_ghosts(Real support, Real supports);
    void drop_ghosts();
    /// Takes the owned fluid that left the domain out, with its ids (not collective); returns
    /// those ids.
    std::vector<std::int64_t> take_out_leaving_fluid(const Params<D>& prm);
    /// After every rank took out the ids `gone`, the ids that stay renumbered as the whole
    /// state's indices on every rank (collective). Returns how many left over all ranks.
    Index renumber_after_removal(const std::vector<std::int64_t>& gone);
    /// The model this rank steps: `prm`, with its bodies' and moving walls' particle lists (and
    /// q_body, x0) those of the local particles, in local index order (owned, then ghosts);
    /// `prm` if it has neither.
    const Params<D>& rank_model(const Params<D>& prm);

    distributed::PartitionOptions options_;
    Real halo_supports_;
    SimState<D> s_;                 // owned particles in ascending id, then the ghosts in a step
    std::vector<std::int64_t> id_;  // each particle's global id (its index in the whole state)
    std::size_t n_owned_ = 0;
    std::int64_t n_whole_ = 0;               // the particles of all ranks (the whole state's size)
    distributed::Routing halo_;              // this step's ghosts
    std::vector<std::uint8_t> rows_needed_;  // rows_needed() of this step's particles
    std::int64_t ppe_rows_ = 0;              // the last solve's unknowns over all ranks
    std::size_t owned_rows_ = 0;             // and this rank's
    double last_work_ = 0;                   // load_imbalance()'s measure of the last step here
    distributed::DistributedHierarchy hierarchy_;  // amg-pcg's, kept between steps
    Params<D> rank_model_;                         // rank_model()'s, made from ...
    const Params<D>* rank_model_of_ = nullptr;     // ... this model
};

}  // namespace isph
