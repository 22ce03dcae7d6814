#include "output/subprocess.hpp"

#include <fcntl.h>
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

ProgramResult run_program(const std::filesystem::path& program, const std::vector<std::string>& argv,
                          const std::filesystem::path& log_file) {
  ProgramResult result;
  std::vector<char*> args;
  args.reserve(argv.size() + 1);
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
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
  // Registered before it starts: an interruption stops and reaps it (interrupt_cleanup.hpp).
  ScopedChildProcess watched;
  pid_t pid = -1;
  const int spawned = ::posix_spawn(&pid, program.c_str(), &actions, &attributes, args.data(), environ);
  watched.started(spawned == 0 ? pid : -1);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attributes);
  if (spawned != 0) {
    result.error = spawned;
    return result;
  }
  result.started = true;
  // Waited for without reaping (WNOWAIT): while registered, its pid stays its own.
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

}  // namespace hexaglide::app
