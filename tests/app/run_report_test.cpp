// Tests of app/run_report.cpp's summary line (run.json and --profile are checked end to end in
// run_test.cpp): the counts, the optional notes on removed fluid and snapped walls.
#include "app/run_report.hpp"

#include <gtest/gtest.h>

namespace isph::run_report_test {
namespace {

RunSummary summary() {
    RunSummary s;
    s.out_dir = "output/dam_break";
    s.steps = 1234;
    s.frames = 86;
    s.simulated_time = 0.34;
    s.wall_time = 12.34;
    return s;
}

TEST(SummaryLine, CountsTimesAndWhereTheOutputIs) {
    EXPECT_EQ(summary_line("dam_break", summary()),
              "dam_break: 86 frames, 1234 steps to t = 0.34 s in 12.3 s; output in "
              "output/dam_break");
}

TEST(SummaryLine, NamesRemovedFluidAndSnappedWalls) {
    RunSummary s = summary();
    s.fluid_removed = 7;
    s.walls_snapped = "walls[1] by 2.5 mm";
    EXPECT_EQ(summary_line("dam_break", s),
              "dam_break: 86 frames, 1234 steps to t = 0.34 s in 12.3 s; 7 fluid particles left "
              "the domain; walls put on the d0 lattice: walls[1] by 2.5 mm; output in "
              "output/dam_break");
}

}  // namespace
}  // namespace isph::run_report_test
