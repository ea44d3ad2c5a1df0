#include "render/image_hash.hpp"

#include <gtest/gtest.h>

namespace isph::render::image_hash_test {
namespace {

TEST(ImageHash, KnownFnv1aValues) {
    // independently computed: FNV-1a 64 over LE32(w), LE32(h), then the bytes
    EXPECT_EQ(image_hash(Image{}), "a8c7f832281a39c5");
    EXPECT_EQ(image_hash(Image{1, 1, {1, 2, 3, 4}}), "ef73dc3a80c8da6d");
}

TEST(ImageHash, SensitiveToEveryByteAndToShape) {
    Image a{2, 2, std::vector<std::uint8_t>(16, 200)};
    const std::string h = image_hash(a);
    EXPECT_EQ(h.size(), 16u);
    EXPECT_EQ(image_hash(a), h);
    for (std::size_t i = 0; i < a.rgba.size(); ++i) {
        Image b = a;
        b.rgba[i] ^= 1;
        EXPECT_NE(image_hash(b), h) << i;
    }
    Image wide{4, 1, a.rgba};
    EXPECT_NE(image_hash(wide), h);
}

}  // namespace
}  // namespace isph::render::image_hash_test
