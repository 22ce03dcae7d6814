#pragma once
// The renderer tests' set-up, shared by render_test.cpp and certify_map_test.cpp: one renderer
// of each size for the whole test program (making an OSMesa context costs about 0.1 s) and the
// thesis' robot they draw.
#include <map>
#include <memory>
#include <utility>

#include "hexaglide/model/robot.hpp"
#include "hexaglide/render/renderer.hpp"

namespace hexaglide::testing {

/// The renderer of `width` x `height` pixels, made on first use and never destroyed: at exit,
/// Mesa's own exit handlers (registered when the first renderer loaded it, so run before a
/// static's destructor) have torn down what a context's destruction would use.
inline render::Renderer& shared_renderer(int width, int height) {
  static auto* renderers = new std::map<std::pair<int, int>, std::unique_ptr<render::Renderer>>;
  std::unique_ptr<render::Renderer>& r = (*renderers)[{width, height}];
  if (!r) r = std::make_unique<render::Renderer>(width, height);
  return *r;
}

/// The thesis' robot (default parameters).
inline const Robot& thesis_robot() {
  static const Robot robot;
  return robot;
}

}  // namespace hexaglide::testing
