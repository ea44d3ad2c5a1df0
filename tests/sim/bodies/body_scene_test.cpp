// The bodies of a scene as the loader and the builder make them: bad bodies refused with their
// JSON pointer, a cylinder laid as a circle of particles.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "body_run.hpp"
#include "sim/bodies/rigid_body.hpp"

namespace isph::body_scene_test {
namespace {

// bodies are validated like the rest of the scene
TEST(RigidBody, BadBodiesAreRejectedWithThePointer) {
    auto message = [](const std::string& patch_from, const std::string& patch_to) {
        std::string t = fixed_body_scene(0.5);
        t.replace(t.find(patch_from), patch_from.size(), patch_to);
        try {
            parse_scene_text(t, "bad.json", {});
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_NE(message("\"prescribed\"", "\"wobbly\"").find("/bodies/0/motion"), std::string::npos);
    EXPECT_NE(message("[0.4, 0.05]", "[-0.05, 0.05]").find("crosses /walls/0"), std::string::npos);
    EXPECT_NE(
        message("\"density_ratio\": ", "\"density_ratio\": -").find("/bodies/0/density_ratio"),
        std::string::npos);
    const std::string two =
        message("\"motion\": \"prescribed\"}]",
                "\"motion\": \"prescribed\"}, {\"name\": \"c\", \"box\": {\"min\": [0.5, 0.1], "
                "\"max\": [0.7, 0.2]}, \"density_ratio\": 1}]");
    EXPECT_NE(two.find("/bodies/1/box"), std::string::npos) << two;
    EXPECT_NE(two.find("overlaps body \"b\""), std::string::npos) << two;
}

// a cylinder body: either "box" or "cylinder"; a radius of at least d0; inside the domain and
// clear of the walls like a box; the loader names the JSON path
TEST(RigidBody, BadCylindersAreRejectedWithThePointer) {
    auto message = [](const std::string& body) {
        std::string t = fixed_body_scene(0.5);
        const std::string from = "\"box\": {\"min\": [0.4, 0.05], \"max\": [0.6, 0.15]}";
        t.replace(t.find(from), from.size(), body);
        try {
            parse_scene_text(t, "bad.json", {});
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_EQ(message(R"("cylinder": {"centre": [0.5, 0.1], "radius": 0.05})"), "no error");
    const std::string both = message(
        R"("box": {"min": [0.4, 0.05], "max": [0.6, 0.15]}, "cylinder": {"centre": [0.5, 0.1], "radius": 0.05})");
    EXPECT_NE(both.find("/bodies/0/cylinder"), std::string::npos) << both;
    EXPECT_NE(both.find("either \"box\" or \"cylinder\""), std::string::npos) << both;
    const std::string small = message(R"("cylinder": {"centre": [0.5, 0.1], "radius": 0.005})");
    EXPECT_NE(small.find("/bodies/0/cylinder/radius"), std::string::npos) << small;
    const std::string out = message(R"("cylinder": {"centre": [1.08, 0.1], "radius": 0.05})");
    EXPECT_NE(out.find("/bodies/0/cylinder"), std::string::npos) << out;
    EXPECT_NE(out.find("inside the domain"), std::string::npos) << out;
    const std::string wall = message(R"("cylinder": {"centre": [0.03, 0.1], "radius": 0.05})");
    EXPECT_NE(wall.find("crosses /walls/0"), std::string::npos) << wall;
    const std::string extra =
        message(R"("cylinder": {"centre": [0.5, 0.1], "radius": 0.05, "length": 1})");
    EXPECT_NE(extra.find("/bodies/0/cylinder/length"), std::string::npos) << extra;
}

// a 2D cylinder is a circle of lattice particles: its mass is rho_b pi R^2 within the lattice's
// staircase, and its centre where the scene puts it
TEST(RigidBody, CylinderIsACircleOfParticles) {
    std::string t = fixed_body_scene(0.5);
    const std::string from = "\"box\": {\"min\": [0.4, 0.05], \"max\": [0.6, 0.15]}";
    t.replace(t.find(from), from.size(), R"("cylinder": {"centre": [0.5, 0.1], "radius": 0.05})");
    BodyRun r(t);
    const BodyModel<2>& m = r.prm.bodies[0];
    EXPECT_EQ(m.shape, BodyShape::Cylinder);
    const Real exact = 500.0 * std::numbers::pi * 0.05 * 0.05;
    EXPECT_NEAR(m.mass, exact, 0.03 * exact);
    EXPECT_NEAR(r.s.bodies[0].centre.x(), 0.5, 1e-12);
    EXPECT_NEAR(r.s.bodies[0].centre.y(), 0.1, 1e-12);
    for (Index i : m.particles) EXPECT_LT((r.s.particles.x[i] - Vec<2>(0.5, 0.1)).norm(), 0.05);
    // no fluid node inside it or within d0/2 of its surface
    for (std::size_t i = 0; i < r.s.particles.size(); ++i) {
        if (r.s.particles.kind[i] == Kind::Fluid) {
            EXPECT_GE(body_signed_distance<2>(m, r.s.bodies[0], r.s.particles.x[i]),
                      0.5 * 0.01 * (1 - 1e-9));
        }
    }
}

}  // namespace
}  // namespace isph::body_scene_test
