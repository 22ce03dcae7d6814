#pragma once
/// Starting another program (ffmpeg for `video --mp4`) with an argument vector, never through
/// a shell, so that no file name is ever interpreted by one.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace hexaglide::app {

/// The first executable regular file `name` in the directories of `path_variable` (the PATH
/// syntax: directories separated by ':', an empty entry is the current directory), or nothing.
/// `name` must not contain '/'.
std::optional<std::filesystem::path> find_on_path(const std::string& name, const char* path_variable);

/// How a program ended.
struct ProgramResult {
  bool started = false;  ///< false: posix_spawn failed (`error` is its errno)
  int error = 0;
  bool exited = false;  ///< it exited (else a signal ended it: `signal`)
  int status = 0;       ///< its exit status when `exited`
  int signal = 0;
  bool ok() const { return started && exited && status == 0; }
};

/// Runs `program` with `argv` (argv[0] included) and the current environment, its standard
/// input from /dev/null and its standard output and error appended to `log_file`; waits for it.
ProgramResult run_program(const std::filesystem::path& program, const std::vector<std::string>& argv,
                          const std::filesystem::path& log_file);

}  // namespace hexaglide::app
