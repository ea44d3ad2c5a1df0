#pragma once
// Digest of an Image, for determinism tests, golden files and --print-hash.
#include <cstdint>
#include <string>

#include "image.hpp"

namespace isph::render {

/// 64-bit FNV-1a over width and height (each as 4 little-endian bytes) and then the raw RGBA
/// bytes, as 16 lowercase hex digits. Not cryptographic: it detects change, nothing more.
std::string image_hash(const Image& image);

}  // namespace isph::render
