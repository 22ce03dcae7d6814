#include "raster/canvas.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include <ft2build.h>
#include FT_FREETYPE_H

#include "hexaglide/render/renderer.hpp"
#include "raster/fonts.hpp"

namespace hexaglide::render::detail {

struct TextPainter::FreeType {
  FT_Library library = nullptr;
  FT_Face faces[2] = {nullptr, nullptr};
  int sizes[2] = {0, 0};

  ~FreeType() {
    for (FT_Face face : faces)
      if (face != nullptr) FT_Done_Face(face);
    if (library != nullptr) FT_Done_FreeType(library);
  }
};

TextPainter::TextPainter() : ft_(std::make_unique<FreeType>()) {
  if (FT_Init_FreeType(&ft_->library) != 0) throw RenderError("FreeType could not be initialised");
  const std::span<const unsigned char> fonts[2] = {sans_font(), bold_font()};
  for (int i = 0; i < 2; ++i) {
    if (FT_New_Memory_Face(ft_->library, fonts[i].data(), static_cast<FT_Long>(fonts[i].size()), 0, &ft_->faces[i]) !=
        0)
      throw RenderError("the embedded DejaVu font could not be loaded");
  }
}

TextPainter::~TextPainter() = default;

void TextPainter::set_size(Weight weight, int size) {
  const int w = static_cast<int>(weight);
  if (ft_->sizes[w] == size) return;
  FT_Set_Pixel_Sizes(ft_->faces[w], 0, static_cast<FT_UInt>(size));
  ft_->sizes[w] = size;
}

const TextPainter::Glyph& TextPainter::glyph(Weight weight, int size, char32_t codepoint) {
  const auto key = std::make_tuple(static_cast<int>(weight), size, codepoint);
  auto it = glyphs_.find(key);
  if (it != glyphs_.end()) return it->second;
  set_size(weight, size);
  FT_Face face = ft_->faces[static_cast<int>(weight)];
  Glyph g;
  g.index = FT_Get_Char_Index(face, codepoint);
  if (FT_Load_Glyph(face, g.index, FT_LOAD_RENDER | FT_LOAD_TARGET_LIGHT) == 0) {
    const FT_GlyphSlot slot = face->glyph;
    g.left = slot->bitmap_left;
    g.top = slot->bitmap_top;
    g.width = static_cast<int>(slot->bitmap.width);
    g.rows = static_cast<int>(slot->bitmap.rows);
    g.advance = slot->advance.x;
    g.bitmap.resize(static_cast<std::size_t>(g.width) * g.rows);
    for (int r = 0; r < g.rows; ++r)
      std::copy_n(slot->bitmap.buffer + static_cast<std::ptrdiff_t>(r) * slot->bitmap.pitch, g.width,
                  g.bitmap.begin() + static_cast<std::ptrdiff_t>(r) * g.width);
  }
  return glyphs_.emplace(key, std::move(g)).first->second;
}

namespace {

/// Decodes one UTF-8 sequence at text[i], advancing i; a malformed byte reads as U+FFFD.
char32_t next_codepoint(std::string_view text, std::size_t& i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char b0 = byte(i);
  int extra = 0;
  char32_t cp = 0;
  if (b0 < 0x80) {
    ++i;
    return b0;
  } else if ((b0 & 0xE0) == 0xC0) {
    extra = 1;
    cp = b0 & 0x1F;
  } else if ((b0 & 0xF0) == 0xE0) {
    extra = 2;
    cp = b0 & 0x0F;
  } else if ((b0 & 0xF8) == 0xF0) {
    extra = 3;
    cp = b0 & 0x07;
  } else {
    ++i;
    return 0xFFFD;
  }
  for (int k = 1; k <= extra; ++k) {
    if (i + k >= text.size() || (byte(i + k) & 0xC0) != 0x80) {
      i += k;
      return 0xFFFD;
    }
    cp = (cp << 6) | (byte(i + k) & 0x3F);
  }
  i += extra + 1;
  return cp;
}

struct Run {
  char32_t codepoint;
  bool superscript;
};

std::vector<Run> parse(std::string_view text) {
  std::vector<Run> runs;
  bool super = false;
  for (std::size_t i = 0; i < text.size();) {
    if (!super && text.compare(i, 2, "^{") == 0) {
      super = true;
      i += 2;
      continue;
    }
    if (super && text[i] == '}') {
      super = false;
      ++i;
      continue;
    }
    runs.push_back({next_codepoint(text, i), super});
  }
  return runs;
}

}  // namespace

TextMask TextPainter::layout(std::string_view text, const TextStyle& style) {
  const int size = std::max(4, style.size);
  const int super_size = std::max(4, static_cast<int>(std::lround(size * 0.7)));
  const int rise = static_cast<int>(std::lround(size * 0.38));
  FT_Face face = ft_->faces[static_cast<int>(style.weight)];
  const std::vector<Run> runs = parse(text);

  // First pass: positions (26.6 pen, kerning within runs of one size).
  struct Placed {
    const Glyph* g;
    int x, y;  // bitmap top-left relative to the baseline origin
  };
  std::vector<Placed> placed;
  placed.reserve(runs.size());
  long pen = 0;
  unsigned previous = 0;
  bool previous_super = false;
  for (const Run& run : runs) {
    const int s = run.superscript ? super_size : size;
    const Glyph& g = glyph(style.weight, s, run.codepoint);
    if (previous != 0 && previous_super == run.superscript && FT_HAS_KERNING(face)) {
      set_size(style.weight, s);
      FT_Vector delta{};
      if (FT_Get_Kerning(face, previous, g.index, FT_KERNING_DEFAULT, &delta) == 0) pen += delta.x;
    }
    const int x = static_cast<int>((pen + 32) >> 6) + g.left;
    const int y = -g.top - (run.superscript ? rise : 0);
    placed.push_back({&g, x, y});
    pen += g.advance;
    previous = g.index;
    previous_super = run.superscript;
  }

  int x0 = 0, y0 = 0, x1 = 1, y1 = 1;
  for (const Placed& p : placed) {
    if (p.g->width == 0) continue;
    x0 = std::min(x0, p.x);
    y0 = std::min(y0, p.y);
    x1 = std::max(x1, p.x + p.g->width);
    y1 = std::max(y1, p.y + p.g->rows);
  }
  const int pad = style.halo + 1;
  TextMask mask;
  mask.width = x1 - x0 + 2 * pad;
  mask.height = y1 - y0 + 2 * pad;
  mask.origin_x = -x0 + pad;
  mask.origin_y = -y0 + pad;
  mask.advance = static_cast<double>(pen) / 64.0;
  mask.alpha.assign(static_cast<std::size_t>(mask.width) * mask.height, 0);
  for (const Placed& p : placed) {
    for (int r = 0; r < p.g->rows; ++r) {
      std::uint8_t* row =
          &mask.alpha[static_cast<std::size_t>(mask.origin_y + p.y + r) * mask.width + mask.origin_x + p.x];
      const std::uint8_t* src = &p.g->bitmap[static_cast<std::size_t>(r) * p.g->width];
      for (int c = 0; c < p.g->width; ++c) row[c] = std::max(row[c], src[c]);
    }
  }
  return mask;
}

namespace {

/// The mask grown by `radius` pixels (a disc-shaped max filter), for halos.
TextMask dilate(const TextMask& mask, int radius) {
  TextMask out = mask;
  for (int y = 0; y < mask.height; ++y)
    for (int x = 0; x < mask.width; ++x) {
      std::uint8_t m = 0;
      for (int dy = -radius; dy <= radius; ++dy)
        for (int dx = -radius; dx <= radius; ++dx) {
          if (dx * dx + dy * dy > radius * radius + radius) continue;
          const int sx = x + dx, sy = y + dy;
          if (sx < 0 || sy < 0 || sx >= mask.width || sy >= mask.height) continue;
          m = std::max(m, mask.alpha[static_cast<std::size_t>(sy) * mask.width + sx]);
        }
      out.alpha[static_cast<std::size_t>(y) * mask.width + x] = m;
    }
  return out;
}

}  // namespace

double TextPainter::width(std::string_view text, const TextStyle& style) {
  TextStyle plain = style;
  plain.halo = 0;
  return layout(text, plain).advance;
}

double TextPainter::cap_height(int size, Weight weight) { return glyph(weight, size, U'H').top; }

void TextPainter::draw(Image& image, double x, double y, std::string_view text, const TextStyle& style, Align align) {
  const TextMask mask = layout(text, style);
  double start = x;
  if (align == Align::centre) start -= mask.advance / 2.0;
  if (align == Align::right) start -= mask.advance;
  const int ox = static_cast<int>(std::lround(start));
  const int oy = static_cast<int>(std::lround(y));
  if (style.halo > 0) blend_mask(image, dilate(mask, style.halo), ox, oy, style.halo_colour);
  blend_mask(image, mask, ox, oy, style.colour);
}

void TextPainter::draw_vertical_centred(Image& image, double x, double y, std::string_view text,
                                        const TextStyle& style) {
  const TextMask mask = layout(text, style);
  const int ox = static_cast<int>(std::lround(x));
  const int oy = static_cast<int>(std::lround(y + mask.advance / 2.0));
  if (style.halo > 0) blend_mask(image, dilate(mask, style.halo), ox, oy, style.halo_colour, 1.0, true);
  blend_mask(image, mask, ox, oy, style.colour, 1.0, true);
}

std::string format_fixed(double value, int decimals) {
  if (std::abs(value) < 0.5 * std::pow(10.0, -decimals)) value = 0.0;
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  const std::string s = buffer;
  return s[0] == '-' ? "\u2212" + s.substr(1) : s;
}

Rgb mix(Rgb a, Rgb b, double t) {
  const auto m = [t](std::uint8_t u, std::uint8_t v) {
    return static_cast<std::uint8_t>(std::clamp(std::lround(u + (v - u) * t), 0L, 255L));
  };
  return {m(a.r, b.r), m(a.g, b.g), m(a.b, b.b)};
}

namespace {

inline void blend_pixel(Image& image, int x, int y, Rgb c, double a) {
  if (x < 0 || y < 0 || x >= image.width || y >= image.height || a <= 0.0) return;
  std::uint8_t* p = &image.pixels[(static_cast<std::size_t>(y) * image.width + x) * 3];
  if (a >= 1.0) {
    p[0] = c.r;
    p[1] = c.g;
    p[2] = c.b;
    return;
  }
  p[0] = static_cast<std::uint8_t>(std::lround(p[0] + (c.r - p[0]) * a));
  p[1] = static_cast<std::uint8_t>(std::lround(p[1] + (c.g - p[1]) * a));
  p[2] = static_cast<std::uint8_t>(std::lround(p[2] + (c.b - p[2]) * a));
}

}  // namespace

void blend_mask(Image& image, const TextMask& mask, int x, int y, Rgb colour, double opacity, bool rotate) {
  for (int my = 0; my < mask.height; ++my)
    for (int mx = 0; mx < mask.width; ++mx) {
      const std::uint8_t a = mask.alpha[static_cast<std::size_t>(my) * mask.width + mx];
      if (a == 0) continue;
      const int u = mx - mask.origin_x, v = my - mask.origin_y;  // relative to the origin
      // Counter-clockwise quarter turn: mask right -> picture up, mask down -> picture right.
      const int px = rotate ? x + v : x + u;
      const int py = rotate ? y - u : y + v;
      blend_pixel(image, px, py, colour, opacity * a / 255.0);
    }
}

void fill_rect(Image& image, int x0, int y0, int x1, int y1, Rgb colour, double opacity) {
  x0 = std::max(x0, 0);
  y0 = std::max(y0, 0);
  x1 = std::min(x1, image.width);
  y1 = std::min(y1, image.height);
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) blend_pixel(image, x, y, colour, opacity);
}

void fill_disc(Image& image, double cx, double cy, double r, Rgb colour) {
  const int x0 = static_cast<int>(std::floor(cx - r - 1)), x1 = static_cast<int>(std::ceil(cx + r + 1));
  const int y0 = static_cast<int>(std::floor(cy - r - 1)), y1 = static_cast<int>(std::ceil(cy + r + 1));
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      const double d = std::hypot(x + 0.5 - cx, y + 0.5 - cy);
      blend_pixel(image, x, y, colour, std::clamp(r - d + 0.5, 0.0, 1.0));
    }
}

}  // namespace hexaglide::render::detail
