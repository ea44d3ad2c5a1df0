#pragma once
// Text on top of a rendered Image (tick numbers, colour-bar label, title, time stamp), drawn on
// the CPU with FreeType so it looks the same on every machine with the same font and FreeType.
#include <string>

#include "frame.hpp"
#include "image.hpp"

typedef struct FT_LibraryRec_* FT_Library;
typedef struct FT_FaceRec_* FT_Face;

namespace isph::render {

/// Horizontal placement of a string relative to the x passed to TextOverlay::draw.
enum class TextAnchor { kLeft, kCenter, kRight };

/// Size of a string in pixels; ascent/descent are the font's line metrics (not the string's).
struct TextExtent {
    int width = 0;    // advance width [px]
    int ascent = 0;   // above the baseline [px]
    int descent = 0;  // below the baseline [px], >= 0
};

/// The font the build was configured with (CMake ISPH_FONT_PATH).
std::string default_font_path();

/// One FreeType face, loaded once and reused for every string (RAII owner of FT_Library and
/// FT_Face). Not thread-safe: use one instance per thread.
class TextOverlay {
   public:
    /// Loads the TrueType/OpenType font at `font_path`; throws std::runtime_error if it cannot.
    explicit TextOverlay(const std::string& font_path = default_font_path());
    ~TextOverlay();
    TextOverlay(const TextOverlay&) = delete;
    TextOverlay& operator=(const TextOverlay&) = delete;

    /// Extent of UTF-8 `text` at `pixel_size` (the em height in pixels).
    TextExtent measure(const std::string& text, int pixel_size);

    /// Alpha-blends UTF-8 `text` into `image` with its baseline at row `baseline_y` and its
    /// anchor point at column `x`. Pixels outside the image are clipped.
    void draw(Image& image, const std::string& text, int x, int baseline_y, int pixel_size,
              Rgba color, TextAnchor anchor = TextAnchor::kLeft);

   private:
    void set_size(int pixel_size);

    FT_Library library_ = nullptr;
    FT_Face face_ = nullptr;
    int pixel_size_ = 0;
};

}  // namespace isph::render
