#pragma once
/// Starting another program (ffmpeg for `video --mp4`) with an argument vector, never through
/// a shell, so that no file name is ever interpreted by one.
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <sys/types.h>

namespace hexaglide::app {

class ScopedChildProcess;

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

/// A program started as run_program() starts it, but reading its standard input from a pipe
/// this process writes (ffmpeg reading raw frames as they are rendered). An interruption stops
/// and reaps it (interrupt_cleanup.hpp); so does the destructor, when finish() was not called.
class PipedProgram {
 public:
  PipedProgram(const std::filesystem::path& program, const std::vector<std::string>& argv,
               const std::filesystem::path& log_file);
  PipedProgram(const PipedProgram&) = delete;
  PipedProgram& operator=(const PipedProgram&) = delete;
  ~PipedProgram();

  /// False when it could not be started (finish() then says why).
  bool started() const { return pid_ > 0; }
  /// Writes all of `bytes` to its standard input. False, and nothing more is written, once it
  /// has stopped reading (it ended: finish() says how). From one thread at a time; a SIGPIPE
  /// it raises is taken on that thread and discarded.
  bool write(const void* bytes, std::size_t size);
  /// Closes its standard input (the end of its input), waits for it to end and says how.
  ProgramResult finish();

 private:
  std::unique_ptr<ScopedChildProcess> watched_;
  pid_t pid_ = -1;
  int input_ = -1;
  int start_error_ = 0;
  bool finished_ = false;
  ProgramResult result_;
};

}  // namespace hexaglide::app
