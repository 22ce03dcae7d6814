// Times whole processes for scripts/bench_startup.sh:
//   process_timer RUNS CMD1 [ARGS...] [-- CMD2 [ARGS...]]...
// runs each command RUNS times, the commands taking turns (so that a change of the machine's
// load touches them alike), standard output and error to /dev/null, and prints one line per
// command: "median_ms best_ms median_max_rss_kb", the wall-clock time from fork to the end of
// the child and its peak resident set size (wait4's ru_maxrss). Fails if a run fails.
#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include <sys/resource.h>
#include <sys/wait.h>

namespace {

struct Samples {
  std::vector<char*> argv;  // null-terminated
  std::vector<double> ms;
  std::vector<long> rss_kb;
};

template <class T>
T median(std::vector<T> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

/// Runs argv once; false if it did not exit with 0.
bool run_once(Samples& s) {
  const auto start = std::chrono::steady_clock::now();
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int null = ::open("/dev/null", O_WRONLY);
    ::dup2(null, STDOUT_FILENO);
    ::dup2(null, STDERR_FILENO);
    ::execvp(s.argv[0], s.argv.data());
    ::_exit(127);
  }
  int status = 0;
  rusage usage{};
  ::wait4(pid, &status, 0, &usage);
  const auto end = std::chrono::steady_clock::now();
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) return false;
  s.ms.push_back(std::chrono::duration<double, std::milli>(end - start).count());
  s.rss_kb.push_back(usage.ru_maxrss);
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s RUNS CMD [ARGS...] [-- CMD [ARGS...]]...\n", argv[0]);
    return 2;
  }
  const int runs = std::atoi(argv[1]);
  std::vector<Samples> commands(1);
  for (int i = 2; i < argc; ++i) {
    if (std::strcmp(argv[i], "--") == 0) {
      commands.emplace_back();
      continue;
    }
    commands.back().argv.push_back(argv[i]);
  }
  for (Samples& s : commands) s.argv.push_back(nullptr);
  for (int r = 0; r < runs; ++r) {
    for (Samples& s : commands) {
      if (!run_once(s)) {
        std::fprintf(stderr, "process_timer: %s failed\n", s.argv[0]);
        return 1;
      }
    }
  }
  for (const Samples& s : commands)
    std::printf("%.2f %.2f %ld\n", median(s.ms), *std::min_element(s.ms.begin(), s.ms.end()), median(s.rss_kb));
  return 0;
}
