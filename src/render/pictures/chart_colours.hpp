#pragma once
/// The colours the figures share for their text, axes and grids (plots, stacked bars, the
/// workspace section, the path, the robot's labels).
#include "hexaglide/render/image.hpp"

namespace hexaglide::render::detail {

inline constexpr Rgb kInk{25, 27, 32};     ///< text and the strongest lines
inline constexpr Rgb kMuted{85, 90, 100};  ///< secondary text
inline constexpr Rgb kAxis{70, 74, 82};    ///< axes and ticks
inline constexpr Rgb kGrid{226, 229, 234};

}  // namespace hexaglide::render::detail
