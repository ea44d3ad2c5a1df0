// Tests of app/probe_table.cpp: the CSV header carries names and units, a probe without fluid near
// it leaves an empty cell (never NaN), and each probe type samples its sim/state/probes.hpp value.
#include "app/probe_table.hpp"

#include <gtest/gtest.h>

#include "sim/scene/scene_builder.hpp"
#include "sim/state/probes.hpp"

namespace isph::probe_table_test {
namespace {

ProbeSpec probe(const std::string& type, const std::string& name, const Vec3d& at, double x) {
    ProbeSpec p;
    p.type = type;
    p.name = name;
    p.at = at;
    p.x = x;
    return p;
}

std::vector<ProbeSpec> three_probes() {
    ProbeSpec p = probe("pressure", "p_far", {5.0, 5.0, 0.0}, 0.0);
    ProbeSpec h = probe("surface_height", "h", {0, 0, 0}, 0.0);
    ProbeSpec f = probe("front", "front", {0, 0, 0}, 0.0);
    return {p, h, f};
}

Particles<2> column() {
    Particles<2> pa;
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 2; ++i)
            pa.add(Vec<2>(0.0625 + 0.125 * i, 0.0625 + 0.125 * j), Vec<2>::Zero(), 10.0, 1000.0,
                   Kind::Fluid, -1);
    return pa;
}

Params<2> params() {
    Params<2> prm;
    prm.d0 = 0.125;  // binary fractions: the CSV text is exact
    prm.kernel = QuinticKernel<2>{0.16};
    return prm;
}

TEST(ProbeTable, HeaderHasNamesAndUnits) {
    ProbeTable t(three_probes());
    EXPECT_EQ(t.csv(), "time [s],p_far [Pa],h [m],front [m]\n");
}

TEST(ProbeTable, MissingValuesAreEmptyCells) {
    ProbeTable t(three_probes());
    const Params<2> prm = params();
    t.sample<2>(0.5, prm, column());
    t.sample<2>(1.0, prm, Particles<2>{});
    EXPECT_EQ(t.csv(),
              "time [s],p_far [Pa],h [m],front [m]\n"
              "0.5,,0.5,0.25\n"
              "1,,,\n");
    EXPECT_EQ(t.rows(), 2u);
}

TEST(ProbeTable, SamplesMatchTheProbeFunctions) {
    const Params<2> prm = params();
    Particles<2> pa = column();
    for (std::size_t i = 0; i < pa.size(); ++i) pa.p[i] = 100.0 * static_cast<double>(i);
    const ProbeSpec p = probe("pressure", "p", {0.1, 0.1, 0.0}, 0.0);
    EXPECT_EQ(sample_probe<2>(p, prm, pa), pressure_at<2>(pa, Vec<2>(0.1, 0.1), prm.kernel));
    const ProbeSpec h = probe("surface_height", "h", {0, 0, 0}, 0.1875);
    EXPECT_EQ(sample_probe<2>(h, prm, pa), surface_height<2>(pa, 0.1875, prm.d0));
    const ProbeSpec f = probe("front", "f", {0, 0, 0}, 0.0);
    EXPECT_EQ(sample_probe<2>(f, prm, pa), surge_front<2>(pa, prm.d0));
    EXPECT_EQ(probe_unit(p), "Pa");
    EXPECT_EQ(probe_unit(h), "m");
}

}  // namespace
}  // namespace isph::probe_table_test
