#include "image_hash.hpp"

#include <cstdio>

namespace isph::render {
namespace {

constexpr std::uint64_t kFnvOffset = 0xcbf29ce484222325ULL;
constexpr std::uint64_t kFnvPrime = 0x100000001b3ULL;

void mix(std::uint64_t& h, std::uint8_t byte) {
    h ^= byte;
    h *= kFnvPrime;
}

void mix_u32(std::uint64_t& h, std::uint32_t v) {
    for (int k = 0; k < 4; ++k) mix(h, static_cast<std::uint8_t>(v >> (8 * k)));
}

}  // namespace

std::string image_hash(const Image& image) {
    std::uint64_t h = kFnvOffset;
    mix_u32(h, static_cast<std::uint32_t>(image.width));
    mix_u32(h, static_cast<std::uint32_t>(image.height));
    for (std::uint8_t byte : image.rgba) mix(h, byte);
    char hex[17];
    std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
    return hex;
}

}  // namespace isph::render
