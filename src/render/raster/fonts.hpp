#pragma once
/// The DejaVu fonts embedded in the library (internal).
#include <cstddef>
#include <span>

namespace hexaglide::render::detail {

/// DejaVu Sans, as the bytes of its TrueType file.
std::span<const unsigned char> sans_font();
/// DejaVu Sans Bold.
std::span<const unsigned char> bold_font();

}  // namespace hexaglide::render::detail
