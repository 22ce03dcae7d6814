// The property tests' main: GoogleTest's, with the RapidCheck seed in force printed once, so
// that a CI log names the seed of every property run (RC_PARAMS, tests/property/CMakeLists.txt).
#include <cstdio>
#include <cstdlib>

#include <gtest/gtest.h>

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  const char* params = std::getenv("RC_PARAMS");
  std::printf("RapidCheck parameters: %s\n", params != nullptr ? params : "(none: a random seed)");
  return RUN_ALL_TESTS();
}
