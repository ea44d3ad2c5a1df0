// Wave gauges (app/wave_gauges.hpp): the crest refinement, and a coarse solitary wave from the
// piston paddle end to end (isph-render on scenes/wave_paddle.json, run.json's "wave").
#include "app/wave_gauges.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "app_test_util.hpp"

namespace isph::wave_gauges_test {
namespace {

// samples of a parabola at uneven times: the refined crest is its vertex, to round-off
TEST(WaveGauges, CrestOfAParabolaIsItsVertex) {
    std::vector<double> t;
    std::vector<std::optional<double>> v;
    for (double s = 0; s <= 1.0; s += 0.013 + 0.004 * std::sin(40 * s)) {
        t.push_back(s);
        v.push_back(0.12 - 3.0 * (s - 0.4321) * (s - 0.4321));
    }
    const std::optional<Crest> c = crest_of(t, v);
    ASSERT_TRUE(c.has_value());
    EXPECT_NEAR(c->time, 0.4321, 1e-12);
    EXPECT_NEAR(c->eta, 0.12, 1e-12);
    // a sech^2 crest sampled every 5 ms: amplitude to 1e-4 H, time to 1 ms
    t.clear();
    v.clear();
    for (double s = 0; s <= 4.0; s += 0.005) {
        t.push_back(s);
        v.push_back(0.09 / std::pow(std::cosh(2.5 * (s - 2.0013)), 2));
    }
    const std::optional<Crest> d = crest_of(t, v);
    EXPECT_NEAR(d->eta, 0.09, 1e-4 * 0.09);
    EXPECT_NEAR(d->time, 2.0013, 1e-3);
    // gaps (no fluid at the gauge) are skipped, an empty record has no crest
    EXPECT_FALSE(crest_of({0.0, 1.0}, {std::nullopt, std::nullopt}).has_value());
}

// H/d = 0.3 in a 5 m tank at d0 = 0.02 m (15 particles over the depth, 3750 fluid particles):
// crest at 3 m within the 5% of H (asked at d0 = 0.01 m; measured here 2.1% low, 2.5%
// without the velocity filter) and celerity from 1 to 3 m within 3% of sqrt(g (d + H)) (measured
// -2.1%, -1.7% without). Also: the crest reaches
// each gauge later than the one before, and gauges.csv has a row a step.
TEST(WaveGauges, CoarseSolitaryWaveHasItsHeightAndCelerity) {
    const auto dir = testing::fresh_dir("wave_gauges_coarse");
    const std::string scene = std::string(ISPH_SOURCE_DIR) + "/scenes/wave_paddle.json";
    const std::string args =
        testing::quoted(scene) + " --out " + testing::quoted(dir.string()) +
        " --quiet --set wave.H_over_d=0.3 --set time.end=3.2" +
        testing::short_paddle_tank("5", "4.7") +
        " --set 'probes=[{\"type\":\"wave_gauge\",\"name\":\"g1\",\"x\":1.0,\"level\":0.3},"
        "{\"type\":\"wave_gauge\",\"name\":\"g2\",\"x\":2.0,\"level\":0.3},"
        "{\"type\":\"wave_gauge\",\"name\":\"g3\",\"x\":3.0,\"level\":0.3}]'"
        " --set 'figure.times=[1.0]' --set output.video=false";
    const testing::CommandResult r = testing::run_isph(dir, args);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const nlohmann::json run = nlohmann::json::parse(testing::read_text(dir / "run.json"));
    const nlohmann::json& w = run.at("wave");
    const double H = w.at("theory").at("H"), c = w.at("theory").at("celerity");
    EXPECT_NEAR(H, 0.09, 1e-12);
    ASSERT_EQ(w.at("gauges").size(), 3u);
    double t_prev = 0;
    for (const auto& g : w.at("gauges")) {
        ASSERT_TRUE(g.contains("crest_time")) << g.dump();
        EXPECT_TRUE(g.at("crest_passed").get<bool>());
        EXPECT_GT(g.at("crest_time").get<double>(), t_prev) << g.dump();
        t_prev = g.at("crest_time");
    }
    const double crest3 = w.at("gauges").at(2).at("crest_eta");
    EXPECT_NEAR(crest3, H, 0.05 * H);
    const double t1 = w.at("gauges").at(0).at("crest_time"),
                 t3 = w.at("gauges").at(2).at("crest_time");
    EXPECT_NEAR(2.0 / (t3 - t1), c, 0.03 * c);
    std::printf(
        "[ wave     ] H/d 0.3, d0 0.02: crest at 3 m %.4f m (%.1f%% of H), celerity 1-3 m %.3f m/s "
        "(%+.1f%%)\n",
        crest3, 100 * crest3 / H, 2.0 / (t3 - t1), 100 * (2.0 / (t3 - t1) - c) / c);
    // the gauges file has a row a step (plus t = 0)
    const std::string csv = testing::read_text(dir / "gauges.csv");
    EXPECT_EQ(static_cast<long long>(std::count(csv.begin(), csv.end(), '\n')),
              run.at("steps").get<long long>() + 2);
}

// the paddle, the beach and the gauges on 1 and 2 threads: the same state and the same gauges,
// bit for bit (2 m tank, d0 = 0.02 m, 0.4 s)
TEST(WaveGauges, OneAndTwoThreadsGiveTheSameWave) {
    const auto dir = testing::fresh_dir("wave_gauges_threads");
    const std::string scene =
        testing::quoted(std::string(ISPH_SOURCE_DIR) + "/scenes/wave_paddle.json") +
        " --quiet --set wave.H_over_d=0.6 --set time.end=0.4" +
        testing::short_paddle_tank("2", "1.7") +
        " --set output.frames=true"  // the frames' hashes are compared too
        " --set 'probes=[{\"type\":\"wave_gauge\",\"name\":\"g\",\"x\":0.8,\"level\":0.3},"
        "{\"type\":\"run_up\",\"name\":\"r\",\"x\":1.7,\"level\":0.3}]'"
        " --set 'figure.times=[0.1]' --set output.video=false";
    for (const char* t : {"1", "2"}) {
        const testing::CommandResult r = testing::run_isph(
            dir, scene + " --threads " + t + " --out " + testing::quoted((dir / t).string()));
        ASSERT_EQ(r.exit_code, 0) << r.err;
    }
    const nlohmann::json a = nlohmann::json::parse(testing::read_text(dir / "1" / "run.json"));
    const nlohmann::json b = nlohmann::json::parse(testing::read_text(dir / "2" / "run.json"));
    EXPECT_EQ(a.at("final_state_hash"), b.at("final_state_hash"));
    EXPECT_FALSE(a.at("final_image_hash").is_null());
    EXPECT_EQ(a.at("final_image_hash"), b.at("final_image_hash"));
    EXPECT_EQ(a.at("threads"), 1);
    EXPECT_EQ(b.at("threads"), 2);
    EXPECT_TRUE(testing::read_text(dir / "1" / "gauges.csv") ==
                testing::read_text(dir / "2" / "gauges.csv"));
    // by 0.4 s the crest (at the paddle at T_G / 2 = 0.91 s) has not reached the gauge at 0.8 m
    EXPECT_FALSE(a.at("wave").at("gauges").at(0).at("crest_passed").get<bool>());
    EXPECT_FALSE(a.at("wave").at("gauges").at(0).contains("crest_eta"));
    EXPECT_TRUE(a.at("wave").at("celerity").empty());
}

}  // namespace
}  // namespace isph::wave_gauges_test
