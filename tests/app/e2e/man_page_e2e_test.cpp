// The manual page hexaglide(1) is made from the --help text (src/app/man_page.hpp):
// every subcommand and every option that --help lists is in it, with the same descriptions,
// and the page the build installs is what `hexaglide --man` prints.
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "help_text.hpp"
#include "run.hpp"

namespace hexaglide::app::testing {
namespace {

/// `text` as troff writes it: '-' as \-.
std::string troff(std::string text) {
  std::string out;
  for (const char c : text) out += c == '-' ? std::string("\\-") : std::string(1, c);
  return out;
}

TEST(ManPageE2e, HasEverySubcommandAndOptionOfTheHelp) {
  TempDir dir;
  const Outcome man = run(dir, "--man");
  ASSERT_EQ(man.status, 0) << man.err;
  EXPECT_EQ(man.out.rfind(".TH HEXAGLIDE 1 \"\" \"hexaglide " HEXAGLIDE_VERSION "\" \"User Commands\"\n", 0), 0u);
  const Outcome help = run(dir, "--help");
  ASSERT_EQ(help.status, 0);
  const std::vector<std::string> subcommands = listed(help.out, "Subcommands:");
  ASSERT_GE(subcommands.size(), 10u) << help.out;
  for (const std::string& sub : subcommands) {
    EXPECT_NE(man.out.find(".SS \"hexaglide " + sub + "\"\n"), std::string::npos) << sub;
    const Outcome sub_help = run(dir, sub + " --help");
    ASSERT_EQ(sub_help.status, 0) << sub;
    // The description --help prints first is the one under the subcommand's heading.
    const std::string description = sub_help.out.substr(0, sub_help.out.find('\n'));
    EXPECT_NE(man.out.find(".SS \"hexaglide " + sub + "\"\n" + troff(description) + "\n"), std::string::npos) << sub;
    for (const char* heading : {"Options:", "Options for every subcommand:"})
      for (const std::string& option : listed(sub_help.out, heading)) {
        // "-o,--output-dir" is written "\fB\-o\fR, \fB\-\-output\-dir\fR".
        const std::string last = option.substr(option.rfind(',') + 1);
        EXPECT_NE(man.out.find("\\fB" + troff(last) + "\\fR"), std::string::npos) << sub << " " << option;
      }
  }
  for (const char* section : {".SH EXIT STATUS\n", ".SH ENVIRONMENT\n", ".SH FILES\n", ".SH LICENSE\n"})
    EXPECT_NE(man.out.find(section), std::string::npos) << section;
  EXPECT_NE(man.out.find("HEXAGLIDE_OSMESA"), std::string::npos);
  EXPECT_EQ(man.out.find("--man"), std::string::npos) << "the flag that prints it stays hidden";
}

TEST(ManPageE2e, TheBuiltPageIsWhatTheProgramPrints) {
  TempDir dir;
  const Outcome man = run(dir, "--man");
  std::string built;
  FILE* pipe = ::popen("gzip -dc '" HEXAGLIDE_MAN_PAGE "'", "r");
  ASSERT_NE(pipe, nullptr);
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) built.append(buffer, n);
  ASSERT_EQ(::pclose(pipe), 0);
  EXPECT_EQ(built, man.out);
}

}  // namespace
}  // namespace hexaglide::app::testing
