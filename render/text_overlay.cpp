#include "text_overlay.hpp"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <stdexcept>
#include <vector>

namespace isph::render {
namespace {

// UTF-8 -> code points; a malformed sequence becomes U+FFFD and decoding goes on
std::vector<char32_t> decode_utf8(const std::string& s) {
    std::vector<char32_t> out;
    for (std::size_t i = 0; i < s.size();) {
        const auto c = static_cast<unsigned char>(s[i]);
        int len = c < 0x80           ? 1
                  : (c >> 5) == 0x6  ? 2
                  : (c >> 4) == 0xe  ? 3
                  : (c >> 3) == 0x1e ? 4
                                     : 0;
        if (len == 0 || i + len > s.size()) {
            out.push_back(0xfffd);
            ++i;
            continue;
        }
        char32_t cp = len == 1 ? c : c & (0x7f >> len);
        bool ok = true;
        for (int k = 1; k < len; ++k) {
            const auto cc = static_cast<unsigned char>(s[i + k]);
            ok = ok && (cc >> 6) == 0x2;
            cp = (cp << 6) | (cc & 0x3f);
        }
        out.push_back(ok ? cp : 0xfffd);
        i += ok ? len : 1;
    }
    return out;
}

std::uint8_t blend(int src, int dst, int a) {
    return static_cast<std::uint8_t>((src * a + dst * (255 - a) + 127) / 255);
}

}  // namespace

std::string default_font_path() {
#ifdef ISPH_FONT_PATH
    return ISPH_FONT_PATH;
#else
    return "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
#endif
}

TextOverlay::TextOverlay(const std::string& font_path) {
    if (FT_Error e = FT_Init_FreeType(&library_)) {
        throw std::runtime_error("FreeType initialisation failed (error " + std::to_string(e) +
                                 ")");
    }
    if (FT_Error e = FT_New_Face(library_, font_path.c_str(), 0, &face_)) {
        FT_Done_FreeType(library_);
        throw std::runtime_error("cannot load font '" + font_path + "' (FreeType error " +
                                 std::to_string(e) + ")");
    }
}

TextOverlay::~TextOverlay() {
    FT_Done_Face(face_);
    FT_Done_FreeType(library_);
}

void TextOverlay::set_size(int pixel_size) {
    pixel_size = std::max(1, pixel_size);
    if (pixel_size == pixel_size_) return;
    if (FT_Error e = FT_Set_Pixel_Sizes(face_, 0, pixel_size)) {
        throw std::runtime_error("FreeType cannot set pixel size " + std::to_string(pixel_size) +
                                 " (error " + std::to_string(e) + ")");
    }
    pixel_size_ = pixel_size;
}

TextExtent TextOverlay::measure(const std::string& text, int pixel_size) {
    set_size(pixel_size);
    TextExtent ext;
    ext.ascent = static_cast<int>((face_->size->metrics.ascender + 63) >> 6);
    ext.descent = static_cast<int>((-face_->size->metrics.descender + 63) >> 6);
    FT_Pos pen = 0;  // 26.6 fixed point
    FT_UInt prev = 0;
    for (char32_t cp : decode_utf8(text)) {
        const FT_UInt glyph = FT_Get_Char_Index(face_, cp);
        if (prev != 0 && FT_HAS_KERNING(face_)) {
            FT_Vector k;
            if (FT_Get_Kerning(face_, prev, glyph, FT_KERNING_DEFAULT, &k) == 0) pen += k.x;
        }
        if (FT_Load_Glyph(face_, glyph, FT_LOAD_DEFAULT) == 0) pen += face_->glyph->advance.x;
        prev = glyph;
    }
    ext.width = static_cast<int>((pen + 63) >> 6);
    return ext;
}

void TextOverlay::draw(Image& image, const std::string& text, int x, int baseline_y, int pixel_size,
                       Rgba color, TextAnchor anchor) {
    if (text.empty()) return;
    if (anchor != TextAnchor::kLeft) {
        const int w = measure(text, pixel_size).width;
        x -= anchor == TextAnchor::kCenter ? w / 2 : w;
    }
    set_size(pixel_size);
    FT_Pos pen = static_cast<FT_Pos>(x) << 6;  // 26.6 fixed point
    FT_UInt prev = 0;
    for (char32_t cp : decode_utf8(text)) {
        const FT_UInt glyph = FT_Get_Char_Index(face_, cp);
        if (prev != 0 && FT_HAS_KERNING(face_)) {
            FT_Vector k;
            if (FT_Get_Kerning(face_, prev, glyph, FT_KERNING_DEFAULT, &k) == 0) pen += k.x;
        }
        prev = glyph;
        if (FT_Load_Glyph(face_, glyph, FT_LOAD_RENDER) != 0) continue;
        const FT_GlyphSlot slot = face_->glyph;
        const FT_Bitmap& bm = slot->bitmap;

        // blend the 8-bit coverage bitmap at the glyph's bearing, clipped to the image
        const int gx = static_cast<int>(pen >> 6) + slot->bitmap_left;
        const int gy = baseline_y - slot->bitmap_top;
        for (unsigned row = 0; row < bm.rows; ++row) {
            const int y = gy + static_cast<int>(row);
            if (y < 0 || y >= image.height) continue;
            for (unsigned col = 0; col < bm.width; ++col) {
                const int px = gx + static_cast<int>(col);
                if (px < 0 || px >= image.width) continue;
                const int coverage = bm.buffer[row * bm.pitch + col];
                const int a = (coverage * color[3] + 127) / 255;
                if (a == 0) continue;
                std::uint8_t* d =
                    image.rgba.data() + (static_cast<std::size_t>(y) * image.width + px) * 4;
                d[0] = blend(color[0], d[0], a);
                d[1] = blend(color[1], d[1], a);
                d[2] = blend(color[2], d[2], a);
                d[3] = static_cast<std::uint8_t>(a + (d[3] * (255 - a) + 127) / 255);
            }
        }
        pen += slot->advance.x;
    }
}

}  // namespace isph::render
