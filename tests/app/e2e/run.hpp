#pragma once
// Runs the hexaglide binary as a user or a script would: input piped from a file (so stdin is
// not a terminal), stdout and stderr captured separately, the exit status returned.
#include <cstdlib>
#include <string>

#include <sys/wait.h>

#include "temp_dir.hpp"
#include "thesis_values.hpp"

namespace hexaglide::app::testing {

struct Outcome {
  int status = -1;
  std::string out;
  std::string err;
};

/// Runs `hexaglide ARGS < input` in `dir` (ARGS are shell words, quote them as in a shell).
/// `env`: variable assignments put before the command, e.g. "PATH=".
inline Outcome run(const TempDir& dir, const std::string& args, const std::string& input = "",
                   const std::string& env = "") {
  dir.write(".stdin", input);
  const std::string command = "cd '" + dir.path().string() + "' && " + env + " '" HEXAGLIDE_BINARY "' " + args +
                              " < .stdin > .stdout 2> .stderr";
  const int raw = std::system(command.c_str());
  Outcome r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = read_file(dir / ".stdout");
  r.err = read_file(dir / ".stderr");
  return r;
}

/// `--actuators '[1410 1540.9 1510.3 1019.1 931 1297.9]'`: the thesis' example heights (Fig. 4.2).
inline std::string thesis_actuators_flag() {
  std::string s = "--actuators '";  // piece by piece: GCC 12's false -Wrestrict (PR 105329)
  s += thesis::example_heights_text();
  s += '\'';
  return s;
}

/// How often `needle` occurs in `haystack`.
inline int count(const std::string& haystack, const std::string& needle) {
  int n = 0;
  for (std::size_t at = haystack.find(needle); at != std::string::npos; at = haystack.find(needle, at + 1)) ++n;
  return n;
}

}  // namespace hexaglide::app::testing
