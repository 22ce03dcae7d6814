// What --help and a mistyped command line tell a new user (docs/interface.md "Subcommands",
// "Exit status"): every flag names what it takes, a subcommand's own flags come first and the
// common ones once under their heading, and a typo is bad input naming the closest name.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "help_text.hpp"
#include "run.hpp"

namespace hexaglide::app::testing {
namespace {

constexpr const char* kCommonHeading = "Options for every subcommand:";

/// The subcommands as the program lists them, so that a new one is covered without a word here.
std::vector<std::string> subcommands(const TempDir& dir) {
  const Outcome help = run(dir, "--help");
  EXPECT_EQ(help.status, 0) << help.err;
  return listed(help.out, "Subcommands:");
}

TEST(HelpE2e, EveryFlagOfEverySubcommandNamesWhatItTakes) {
  TempDir dir;
  const std::vector<std::string> subs = subcommands(dir);
  ASSERT_GE(subs.size(), 17u) << "the menu and the sixteen subcommands at least";
  for (const std::string& sub : subs) {
    const Outcome help = run(dir, sub + " --help");
    ASSERT_EQ(help.status, 0) << sub << ": " << help.err;
    EXPECT_EQ(help.out.find("TEXT"), std::string::npos) << sub << ":\n" << help.out;
    // The own flags first ("Options:", with -h), the common ones after, once, under their heading.
    const std::vector<std::string> own = listed(help.out, "Options:"), common = listed(help.out, kCommonHeading);
    EXPECT_EQ(count(help.out, kCommonHeading), 1) << sub;
    EXPECT_LT(help.out.find("\nOptions:\n"), help.out.find(kCommonHeading)) << sub;
    EXPECT_EQ(common, (std::vector<std::string>{"--robot", "-o,--output-dir", "--json", "--width", "--height",
                                                "--no-images", "--version"}))
        << sub;
    EXPECT_EQ(count(help.out, "--robot FILE"), 1) << sub;
    for (const std::string& flag : own) EXPECT_NE(flag, "--robot") << sub;
  }
}

TEST(HelpE2e, FlagsNameTheirValuesAsTheInterfaceDoes) {
  TempDir dir;
  for (const auto& [sub, shown] :
       std::vector<std::pair<std::string, std::string>>{{"draw", "  --pose POSE "},
                                                        {"singularities", "  --step MM "},
                                                        {"singularities", "  --max-angle RAD "},
                                                        {"fk", "  --actuators Z6 "},
                                                        {"fk", "  --method newton|seed=newton "},
                                                        {"ball", "  --path circle|figure8|FILE "},
                                                        {"draw", "  --robot FILE "},
                                                        {"draw", "  -o,--output-dir DIR=hexaglide_output"},
                                                        {"draw", "  --width W=1024 "}}) {
    const Outcome help = run(dir, sub + " --help");
    EXPECT_NE(help.out.find(shown), std::string::npos) << sub << " lacks '" << shown << "':\n" << help.out;
  }
}

TEST(HelpE2e, AMistypedFlagIsBadInputNamingTheClosest) {
  TempDir dir;
  const Outcome r = run(dir, "draw --pos 0,0,400,0,0,0");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, "error: unknown flag --pos for draw; did you mean --pose? (hexaglide draw --help lists them)\n");
  // With its value after '=', among the common flags, and without a subcommand.
  EXPECT_EQ(run(dir, "singularities --max-angel=0.5").err,
            "error: unknown flag --max-angel for singularities; did you mean --max-angle? (hexaglide "
            "singularities --help lists them)\n");
  EXPECT_EQ(run(dir, "jacobian --no-image").err,
            "error: unknown flag --no-image for jacobian; did you mean --no-images? (hexaglide jacobian --help "
            "lists them)\n");
  const Outcome root = run(dir, "--robt r.json");
  EXPECT_EQ(root.status, 2);
  EXPECT_EQ(root.err, "error: unknown flag --robt; did you mean --robot? (hexaglide --help lists them)\n");
  // Nothing near: no guess.
  const Outcome far = run(dir, "draw --colour red");
  EXPECT_EQ(far.status, 2);
  EXPECT_EQ(far.err, "error: unknown flag --colour for draw (hexaglide draw --help lists them)\n");
}

TEST(HelpE2e, AMistypedSubcommandIsBadInputNamingTheClosest) {
  TempDir dir;
  const Outcome r = run(dir, "drw --pose 0,0,400,0,0,0");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, "error: unknown subcommand 'drw'; did you mean draw? (hexaglide --help lists them)\n");
  EXPECT_EQ(run(dir, "jacobain").err,
            "error: unknown subcommand 'jacobain'; did you mean jacobian? (hexaglide --help lists them)\n");
  EXPECT_EQ(run(dir, "frobnicate").err, "error: unknown subcommand 'frobnicate' (hexaglide --help lists them)\n");
}

TEST(HelpE2e, OtherRefusalsOfTheCommandLineAreErrorsToo) {
  TempDir dir;
  const Outcome r = run(dir, "check");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "error: --trajectory is required\n");
}

}  // namespace
}  // namespace hexaglide::app::testing
