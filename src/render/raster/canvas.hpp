#pragma once
/// 2-D drawing on an Image after read-back: anti-aliased text (FreeType, DejaVu Sans) and the
/// few filled shapes the annotations need (internal).
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <tuple>
#include <vector>

#include "hexaglide/render/image.hpp"

namespace hexaglide::render::detail {

enum class Weight : std::uint8_t { regular, bold };

enum class Align : std::uint8_t { left, centre, right };

struct TextStyle {
  int size = 16;  ///< pixel size (em height)
  Weight weight = Weight::regular;
  Rgb colour{20, 20, 20};
  int halo = 0;  ///< > 0: a background-coloured outline this many pixels wide, for legibility
  Rgb halo_colour{255, 255, 255};
};

/// Coverage of a piece of text, baseline at (origin_x, origin_y) inside the mask.
struct TextMask {
  int width = 0, height = 0;
  int origin_x = 0, origin_y = 0;
  double advance = 0;  ///< pen advance, pixels
  std::vector<std::uint8_t> alpha;
};

/// Text drawn with the embedded DejaVu fonts. `text` is UTF-8; "^{...}" sets what is inside
/// the braces as a superscript (e.g. "10^{−6}"). Not thread-safe.
class TextPainter {
 public:
  TextPainter();
  ~TextPainter();
  TextPainter(const TextPainter&) = delete;
  TextPainter& operator=(const TextPainter&) = delete;

  /// Width (pixels) of `text` set in `style`.
  double width(std::string_view text, const TextStyle& style);
  /// Height above the baseline of capitals/digits (pixels) at `size`.
  double cap_height(int size, Weight weight);

  /// Draws `text` with its baseline at y, aligned at x (pixels from the top-left).
  void draw(Image& image, double x, double y, std::string_view text, const TextStyle& style, Align align = Align::left);
  /// Draws `text` rotated 90 degrees counter-clockwise (read bottom to top), its baseline at x,
  /// centred on y.
  void draw_vertical_centred(Image& image, double x, double y, std::string_view text, const TextStyle& style);

 private:
  struct Glyph {
    unsigned index = 0;
    int left = 0, top = 0, width = 0, rows = 0;
    long advance = 0;  // 26.6
    std::vector<std::uint8_t> bitmap;
  };
  const Glyph& glyph(Weight weight, int size, char32_t codepoint);
  TextMask layout(std::string_view text, const TextStyle& style);
  void set_size(Weight weight, int size);

  struct FreeType;
  std::unique_ptr<FreeType> ft_;
  std::map<std::tuple<int, int, char32_t>, Glyph> glyphs_;
};

/// Blends `colour` over the pixels of `mask` placed with its origin at (x, y), by coverage
/// times `opacity`. rotate: draw the mask turned 90 degrees counter-clockwise.
void blend_mask(Image& image, const TextMask& mask, int x, int y, Rgb colour, double opacity = 1.0,
                bool rotate = false);

/// Fills [x0, x1) x [y0, y1) with `colour` at `opacity` (clipped to the image).
void fill_rect(Image& image, int x0, int y0, int x1, int y1, Rgb colour, double opacity = 1.0);
/// An anti-aliased disc of radius r centred at (cx, cy) (pixel centres at +0.5).
void fill_disc(Image& image, double cx, double cy, double r, Rgb colour);

/// `value` with `decimals` decimals, a typographic minus (U+2212) and no "-0".
std::string format_fixed(double value, int decimals);

/// Linear mix a + (b - a) t.
Rgb mix(Rgb a, Rgb b, double t);

}  // namespace hexaglide::render::detail
