// State records (sim/state/checkpoint.hpp): a state written and read back into a fresh run of the
// same scene continues bit-identically (bodies and the kept AMG hierarchy included); a truncated
// record or one of another scene is refused.
#include "sim/state/checkpoint.hpp"

#include <gtest/gtest.h>

#include "run_scene.hpp"
#include "sim/pressure/solver_cache_io.hpp"

namespace isph::checkpoint_test {
namespace {

// the floating box at d0 = 0.01 m: fluid, walls and a rigid body
const std::vector<std::string> kCoarseBox = {"d0=0.01"};

std::string record_of(const test::Run2& r) {
    ByteWriter w;
    write_state<2>(w, r.s);
    write_solver_cache(w, r.s.solver);
    return w.take();
}

TEST(Checkpoint, RecordReadIntoAFreshRunContinuesBitIdentical) {
    test::Run2 a("floating_box.json", kCoarseBox);
    a.s.solver.keep_setup_matrix = true;
    a.run_to(0.05);
    const std::string bytes = record_of(a);
    const int setups = a.s.solver.setups;
    ASSERT_NE(a.s.solver.amg_age % a.prm.ppe.amg_reuse, 0)
        << "pick a time inside a hierarchy's life, so that the restored one is used";
    a.run_to(0.1);

    test::Run2 b("floating_box.json", kCoarseBox);
    b.s.solver.keep_setup_matrix = true;
    ByteReader r(bytes);
    read_state<2>(r, b.s);
    read_solver_cache(r, b.s.solver, b.ws.amg, b.prm.ppe.amg);
    EXPECT_EQ(r.remaining(), 0u);
    EXPECT_EQ(b.s.solver.setups, setups);
    EXPECT_DOUBLE_EQ(b.s.time, 0.05);
    b.run_to(0.1);
    EXPECT_EQ(a.s.step, b.s.step);
    EXPECT_EQ(isph::state_hash<2>(a.s), isph::state_hash<2>(b.s));
    EXPECT_EQ(a.s.bodies[0].centre, b.s.bodies[0].centre);
    EXPECT_EQ(a.s.solver.setups, b.s.solver.setups);
}

TEST(Checkpoint, TruncatedOrForeignRecordsAreRefused) {
    test::Run2 a("floating_box.json", kCoarseBox);
    a.s.solver.keep_setup_matrix = true;
    a.run_to(0.01);
    const std::string bytes = record_of(a);
    for (std::size_t cut : {std::size_t{0}, std::size_t{7}, bytes.size() / 3, bytes.size() - 1}) {
        test::Run2 b("floating_box.json", kCoarseBox);
        ByteReader r(std::string_view(bytes).substr(0, cut));
        EXPECT_THROW(
            {
                read_state<2>(r, b.s);
                read_solver_cache(r, b.s.solver, b.ws.amg, b.prm.ppe.amg);
            },
            CheckpointError)
            << "cut at " << cut;
    }
    // the same scene at another resolution has other particles
    test::Run2 fine("floating_box.json", {"d0=0.008"});
    ByteReader r(bytes);
    EXPECT_THROW(read_state<2>(r, fine.s), CheckpointError);
    // a failed read leaves the state as it was
    EXPECT_EQ(isph::state_hash<2>(fine.s),
              isph::state_hash<2>(test::Run2("floating_box.json", {"d0=0.008"}).s));
}

}  // namespace
}  // namespace isph::checkpoint_test
