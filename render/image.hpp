#pragma once
// Image: plain RGBA8 pixels, row 0 at the top. Writers and the hash consume only this.
#include <cstdint>
#include <vector>

namespace isph::render {

struct Image {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> rgba;  // width*height*4, row-major, top row first
};

}  // namespace isph::render
