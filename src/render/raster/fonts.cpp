#include "raster/fonts.hpp"

// The font files are pulled into .rodata by the assembler (paths from CMake), so the renderer
// needs no font file at run time.
#define HEXAGLIDE_EMBED(symbol, path)                             \
  __asm__(                                                        \
      ".pushsection .rodata\n"                                    \
      ".balign 16\n"                                              \
      ".globl " #symbol "\n.hidden " #symbol "\n" #symbol         \
      ":\n"                                                       \
      ".incbin \"" path                                           \
      "\"\n"                                                      \
      ".globl " #symbol "_end\n.hidden " #symbol "_end\n" #symbol \
      "_end:\n"                                                   \
      ".popsection\n")

HEXAGLIDE_EMBED(hexaglide_font_sans, HEXAGLIDE_FONT_SANS);
HEXAGLIDE_EMBED(hexaglide_font_bold, HEXAGLIDE_FONT_BOLD);

extern "C" {
__attribute__((visibility("hidden"))) extern const unsigned char hexaglide_font_sans[];
__attribute__((visibility("hidden"))) extern const unsigned char hexaglide_font_sans_end[];
__attribute__((visibility("hidden"))) extern const unsigned char hexaglide_font_bold[];
__attribute__((visibility("hidden"))) extern const unsigned char hexaglide_font_bold_end[];
}

namespace hexaglide::render::detail {

std::span<const unsigned char> sans_font() {
  return {hexaglide_font_sans, static_cast<std::size_t>(hexaglide_font_sans_end - hexaglide_font_sans)};
}

std::span<const unsigned char> bold_font() {
  return {hexaglide_font_bold, static_cast<std::size_t>(hexaglide_font_bold_end - hexaglide_font_bold)};
}

}  // namespace hexaglide::render::detail
