#pragma once
/// Exit statuses (docs/interface.md "Exit status") and the exceptions of the boundary that
/// become them: what the file formats throw, and what the program and the Python module catch.
#include <stdexcept>
#include <string>

namespace hexaglide::io {

/// The process exit statuses of docs/interface.md "Exit status". Higher is worse: the piped menu
/// exits with the highest one it met.
enum class ExitStatus : int {
  ok = 0,            ///< done
  no_solution = 1,   ///< unreachable pose, no convergence
  bad_input = 2,     ///< flags, values, files, robot parameters
  write_failed = 3,  ///< an output could not be written (a file, a picture, the report itself)
  internal = 4,      ///< not the user's doing: an internal error (a bug) or no memory left;
                     ///< docs/interface.md "Exit status"
};

/// The worse of two statuses.
inline ExitStatus worst(ExitStatus a, ExitStatus b) { return static_cast<int>(a) >= static_cast<int>(b) ? a : b; }

/// Bad input at the boundary (a flag, a value, an input file, robot parameters): status 2.
/// what() is the whole message, already naming the flag, file or key.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

/// End of input in the middle of an option's prompts: bad input (status 2), and the menu stops
/// even at a terminal, since nothing more can be read.
class EndOfInput : public InputError {
 public:
  explicit EndOfInput(const std::string& message) : InputError(message) {}
};

/// An output file or directory could not be written: status 3. what() names the path.
class OutputError : public std::runtime_error {
 public:
  explicit OutputError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace hexaglide::io
