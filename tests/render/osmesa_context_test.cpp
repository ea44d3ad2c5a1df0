#include "render/osmesa_context.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace isph::render::osmesa_context_test {
namespace {

TEST(OsmesaContext, ReportsRendererAndVersion) {
    OsmesaContext ctx(64, 32);
    EXPECT_EQ(ctx.width(), 64);
    EXPECT_EQ(ctx.height(), 32);
    EXPECT_FALSE(ctx.renderer().empty());
    EXPECT_NE(ctx.renderer(), "(unknown)");
    EXPECT_NE(ctx.version().find("Mesa"), std::string::npos) << ctx.version();
    ctx.make_current();  // rebinding is allowed any number of times
}

TEST(OsmesaContext, TwoContextsCoexist) {
    OsmesaContext a(16, 16), b(32, 8);
    a.make_current();
    b.make_current();
    EXPECT_EQ(a.renderer(), b.renderer());
}

TEST(OsmesaContext, RejectsEmptySize) { EXPECT_THROW(OsmesaContext(0, 10), std::invalid_argument); }

}  // namespace
}  // namespace isph::render::osmesa_context_test
