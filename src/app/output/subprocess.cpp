#include "output/subprocess.hpp"

#include <fcntl.h>
#include <pthread.h>
#include <signal.h>
#include <spawn.h>
#include <unistd.h>

#include <cerrno>
#include <string_view>

#include <sys/stat.h>
#include <sys/wait.h>

#include "output/interrupt_cleanup.hpp"

extern char** environ;

namespace hexaglide::app {

std::optional<std::filesystem::path> find_on_path(const std::string& name, const char* path_variable) {
  if (path_variable == nullptr || name.empty() || name.find('/') != std::string::npos) return std::nullopt;
  std::string_view rest = path_variable;
  for (;;) {
    const std::size_t colon = rest.find(':');
    const std::string_view dir = rest.substr(0, colon);
    const std::filesystem::path candidate = std::filesystem::path(dir.empty() ? "." : std::string(dir)) / name;
    struct stat st {};
    if (::stat(candidate.c_str(), &st) == 0 && S_ISREG(st.st_mode) && ::access(candidate.c_str(), X_OK) == 0)
      return candidate;
    if (colon == std::string_view::npos) return std::nullopt;
    rest.remove_prefix(colon + 1);
  }
}

namespace {

/// Starts `program` as run_program() documents, its standard input read from `input` (a pipe's
/// read end) or /dev/null when it is -1, registered in `watched`. Returns 0 or posix_spawn's error.
int spawn(const std::filesystem::path& program, const std::vector<std::string>& argv,
          const std::filesystem::path& log_file, int input, ScopedChildProcess& watched, pid_t& pid) {
  std::vector<char*> args;
  args.reserve(argv.size() + 1);
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (input >= 0)
    posix_spawn_file_actions_adddup2(&actions, input, STDIN_FILENO);
  else
    posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log_file.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0600);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  // The child starts with no signal blocked (this thread blocks the interrupting ones while it
  // starts it) and their default actions.
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  sigset_t none, defaults;
  sigemptyset(&none);
  sigemptyset(&defaults);
  for (int sig : {SIGINT, SIGTERM, SIGHUP, SIGPIPE}) sigaddset(&defaults, sig);
  posix_spawnattr_setsigmask(&attributes, &none);
  posix_spawnattr_setsigdefault(&attributes, &defaults);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
  const int spawned = ::posix_spawn(&pid, program.c_str(), &actions, &attributes, args.data(), environ);
  watched.started(spawned == 0 ? pid : -1);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attributes);
  return spawned;
}

/// Waits for the started child `pid` to end, without reaping it while registered in `watched`
/// (WNOWAIT: its pid stays its own), then reaps it.
ProgramResult wait_for(pid_t pid, ScopedChildProcess& watched) {
  ProgramResult result;
  result.started = true;
  siginfo_t info{};
  while (::waitid(P_PID, static_cast<id_t>(pid), &info, WEXITED | WNOWAIT) < 0) {
    if (errno != EINTR) {
      result.error = errno;
      return result;
    }
  }
  watched.release();
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (info.si_code == CLD_EXITED) {
    result.exited = true;
    result.status = info.si_status;
  } else {
    result.signal = info.si_status;
  }
  return result;
}

}  // namespace

ProgramResult run_program(const std::filesystem::path& program, const std::vector<std::string>& argv,
                          const std::filesystem::path& log_file) {
  // Registered before it starts: an interruption stops and reaps it (interrupt_cleanup.hpp).
  ScopedChildProcess watched;
  pid_t pid = -1;
  if (const int error = spawn(program, argv, log_file, -1, watched, pid); error != 0) {
    ProgramResult result;
    result.error = error;
    return result;
  }
  return wait_for(pid, watched);
}

PipedProgram::PipedProgram(const std::filesystem::path& program, const std::vector<std::string>& argv,
                           const std::filesystem::path& log_file) {
  int ends[2];
  if (::pipe2(ends, O_CLOEXEC) != 0) {
    start_error_ = errno;
    return;
  }
  watched_ = std::make_unique<ScopedChildProcess>();
  pid_t pid = -1;
  start_error_ = spawn(program, argv, log_file, ends[0], *watched_, pid);
  ::close(ends[0]);
  if (start_error_ != 0) {
    ::close(ends[1]);
    watched_.reset();
    return;
  }
  pid_ = pid;
  input_ = ends[1];
}

PipedProgram::~PipedProgram() {
  if (started() && !finished_) {
    // Not finished (an exception on the way): its output is unwanted.
    ::kill(pid_, SIGKILL);
    finish();
  }
}

bool PipedProgram::write(const void* bytes, std::size_t size) {
  if (input_ < 0) return false;
  // SIGPIPE, raised on this thread by a write to a pipe nobody reads, is blocked here and then
  // discarded: the write's EPIPE says the same.
  sigset_t pipe_signal, previous;
  sigemptyset(&pipe_signal);
  sigaddset(&pipe_signal, SIGPIPE);
  pthread_sigmask(SIG_BLOCK, &pipe_signal, &previous);
  const char* p = static_cast<const char*>(bytes);
  bool ok = true;
  while (size > 0) {
    const ssize_t n = ::write(input_, p, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      ok = false;
      break;
    }
    p += n;
    size -= static_cast<std::size_t>(n);
  }
  if (!ok) {
    const timespec now{0, 0};
    while (sigtimedwait(&pipe_signal, nullptr, &now) == SIGPIPE) {
    }
    ::close(input_);
    input_ = -1;
  }
  pthread_sigmask(SIG_SETMASK, &previous, nullptr);
  return ok;
}

ProgramResult PipedProgram::finish() {
  if (finished_) return result_;
  finished_ = true;
  if (input_ >= 0) ::close(input_);
  input_ = -1;
  if (!started()) {
    result_.error = start_error_;
    return result_;
  }
  result_ = wait_for(pid_, *watched_);
  return result_;
}

}  // namespace hexaglide::app
