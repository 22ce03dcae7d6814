#pragma once
/// The picture of a certification (`certify.png`): the boxes of the branch and bound projected
/// on the (x, y) plane, coloured by what was found in them, over the base hexagon.
#include <optional>
#include <string>
#include <vector>

#include "hexaglide/certify/certify.hpp"

namespace hexaglide::render {

/// What draw_certify_map draws.
struct CertifyMap {
  std::string title;
  /// One line under the title (the answer, the limit, the counts).
  std::string subtitle;
  /// The region searched (drawn as a dashed outline).
  CertifyRegion region;
  /// The boxes' projections, best verdicts first (as CertifyResult::tiles).
  std::vector<CertifyTile> tiles;
  /// Where the witness' centre C is (mm), when there is one, and what the mark is called
  /// beside it and in the legend (the proven singular segment, for a singular answer).
  std::optional<Vector2> witness_xy;
  std::string witness_label = "witness";
  std::string witness_legend = "witness (other sign)";
};

}  // namespace hexaglide::render
