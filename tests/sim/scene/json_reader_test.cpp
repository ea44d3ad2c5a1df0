// Tests of scene/json_reader.cpp's helpers: edit distance and suggestions, JSON pointers, brief
// values in messages. (The reader's messages themselves are tested through whole scenes, in
// scene_loader_test.cpp and the *_sections_test.cpp files.)
#include "sim/scene/json_reader.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

namespace isph::json_reader_test {
namespace {

using nlohmann::json;

TEST(JsonReader, EditDistanceCountsTranspositionsOnce) {
    EXPECT_EQ(edit_distance("rho0", "rho0"), 0u);
    EXPECT_EQ(edit_distance("rh0", "rho0"), 1u);
    EXPECT_EQ(edit_distance("rhoo0", "rho0"), 1u);
    EXPECT_EQ(edit_distance("ohr0", "rho0"), 2u);
    EXPECT_EQ(edit_distance("", "abc"), 3u);
    EXPECT_EQ(closest_match("colourmap", {"width", "colormap"}), "colormap");
    EXPECT_EQ(closest_match("xyz", {"x", "at"}), "");  // too short to be a misspelling
}

TEST(JsonReader, PointersEscapeSlashAndTilde) {
    EXPECT_EQ(pointer_append("/a", "b/c~d"), "/a/b~1c~0d");
    EXPECT_EQ(pointer_append("", std::size_t{3}), "/3");
}

TEST(JsonReader, LongValuesAreTruncatedInMessages) {
    const json big = json::parse(R"([1,2,3,4,5,6,7,8,9,10,11,12,13,14,15,16,17,18,19,20,21,22])");
    const std::string text = brief_json(big, 20);
    EXPECT_EQ(text.size(), 20u);
    EXPECT_EQ(text.substr(17), "...");
}

}  // namespace
}  // namespace isph::json_reader_test
