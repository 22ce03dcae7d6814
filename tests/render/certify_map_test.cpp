// The certification picture (certify.png): the tiles in their colours where they belong, the
// witness marked, same input same bytes.
#include <cstdlib>

#include <gtest/gtest.h>

#include "hexaglide/render/renderer.hpp"
#include "shared_renderer.hpp"

namespace hr = hexaglide::render;
using hexaglide::CertifyTile;
using hexaglide::Range;
using hexaglide::TileVerdict;

namespace {

using hexaglide::testing::thesis_robot;

/// The certification pictures here are 800 x 600.
hr::Renderer& map_renderer() { return hexaglide::testing::shared_renderer(800, 600); }

/// Pixels of (about) colour c, and the mean x of them.
struct Found {
  int count = 0;
  double mean_x = 0, mean_y = 0;
};
Found find(const hr::Image& image, hr::Rgb c) {
  Found f;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const hr::Rgb p = image.at(x, y);
      if (std::abs(p.r - c.r) + std::abs(p.g - c.g) + std::abs(p.b - c.b) <= 6) {
        ++f.count;
        f.mean_x += x;
        f.mean_y += y;
      }
    }
  if (f.count > 0) {
    f.mean_x /= f.count;
    f.mean_y /= f.count;
  }
  return f;
}

hr::CertifyMap sample_map() {
  hr::CertifyMap map;
  map.title = "certify test";
  map.subtitle = "certified left, pruned right, undecided at the top";
  map.region = {{-500, 500}, {-500, 500}};
  map.tiles = {CertifyTile{{100, 400}, {-300, 300}, TileVerdict::outside},
               CertifyTile{{-400, -100}, {-300, 300}, TileVerdict::certified},
               CertifyTile{{-80, 80}, {250, 500}, TileVerdict::undecided}};
  map.witness_xy = hexaglide::Vector2(0.0, -400.0);
  return map;
}

TEST(CertifyMap, TilesAreWhereTheyBelongInTheirColours) {
  const hr::Image image = map_renderer().draw_certify_map(thesis_robot(), sample_map());
  ASSERT_EQ(image.width, 800);
  ASSERT_EQ(image.height, 600);
  const Found certified = find(image, {120, 196, 120});
  const Found outside = find(image, {222, 224, 228});
  const Found undecided = find(image, {245, 150, 50});
  const Found witness = find(image, {190, 0, 30});
  // Each tile is a block of its colour (the legend's swatches are small next to them).
  EXPECT_GT(certified.count, 5000);
  EXPECT_GT(outside.count, 5000);
  EXPECT_GT(undecided.count, 800);
  EXPECT_GT(witness.count, 50);
  // Certified on the left of the pruned tile, at the same height; undecided above them both
  // (y grows upward in the world, downward in the picture).
  EXPECT_LT(certified.mean_x + 100, outside.mean_x);
  EXPECT_NEAR(certified.mean_y, outside.mean_y, 20);
  EXPECT_LT(undecided.mean_y + 50, certified.mean_y);
}

TEST(CertifyMap, SameInputGivesTheSameBytes) {
  EXPECT_EQ(map_renderer().draw_certify_map(thesis_robot(), sample_map()),
            map_renderer().draw_certify_map(thesis_robot(), sample_map()));
}

}  // namespace
