// The closest known name to a typo (src/app/input/closest_name.hpp), for "did you mean".
#include "input/closest_name.hpp"

#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace hexaglide::app {
namespace {

TEST(ClosestName, EditDistanceCountsInsertionsDeletionsChangesAndSwaps) {
  EXPECT_EQ(edit_distance("--pos", "--pose"), 1u);
  EXPECT_EQ(edit_distance("--pose", "--pos"), 1u);
  EXPECT_EQ(edit_distance("jacobain", "jacobian"), 1u) << "two neighbours swapped are one edit";
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
  EXPECT_EQ(edit_distance("", "abc"), 3u);
  EXPECT_EQ(edit_distance("abc", ""), 3u);
  EXPECT_EQ(edit_distance("draw", "draw"), 0u);
  EXPECT_EQ(edit_distance("ca", "abc"), 3u) << "a swapped pair is not edited again (optimal string alignment)";
}

TEST(ClosestName, ATypoGetsTheNearestNameAndAnotherWordNone) {
  const std::vector<std::string> flags{"--help", "--pose", "--robot", "-o", "--output-dir", "--points"};
  EXPECT_EQ(closest_name("--pos", flags), "--pose");
  EXPECT_EQ(closest_name("--rbot", flags), "--robot");
  EXPECT_EQ(closest_name("--output-dri", flags), "--output-dir");
  EXPECT_EQ(closest_name("--colour", flags), std::nullopt);
  EXPECT_EQ(closest_name("-x", flags), "-o") << "one change allowed even for a short name";
  const std::vector<std::string> subcommands{"menu", "draw", "fk", "video", "id", "ik"};
  EXPECT_EQ(closest_name("drw", subcommands), "draw");
  EXPECT_EQ(closest_name("fx", subcommands), "fk");
  EXPECT_EQ(closest_name("ix", subcommands), "id") << "id and ik are one change away: ties go to the first";
  EXPECT_EQ(closest_name("frobnicate", subcommands), std::nullopt);
  EXPECT_EQ(closest_name("x", std::vector<std::string>{}), std::nullopt);
}

}  // namespace
}  // namespace hexaglide::app
