// Times whole processes for scripts/bench_startup.sh:
//   process_timer RUNS CMD [ARGS...]
// runs CMD RUNS times one after the other (standard output and error to /dev/null) and
// prints "median_ms min_ms median_max_rss_kb": wall-clock time from fork to the end of the
// child, and the child's peak resident set size (wait4's ru_maxrss). Fails if a run fails.
#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s RUNS CMD [ARGS...]\n", argv[0]);
    return 2;
  }
  const int runs = std::atoi(argv[1]);
  std::vector<double> ms;
  std::vector<long> rss_kb;
  for (int i = 0; i < runs; ++i) {
    const auto start = std::chrono::steady_clock::now();
    const pid_t pid = ::fork();
    if (pid == 0) {
      const int null = ::open("/dev/null", O_WRONLY);
      ::dup2(null, STDOUT_FILENO);
      ::dup2(null, STDERR_FILENO);
      ::execvp(argv[2], argv + 2);
      ::_exit(127);
    }
    int status = 0;
    rusage usage{};
    ::wait4(pid, &status, 0, &usage);
    const auto end = std::chrono::steady_clock::now();
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
      std::fprintf(stderr, "process_timer: %s failed (status %d)\n", argv[2], status);
      return 1;
    }
    ms.push_back(std::chrono::duration<double, std::milli>(end - start).count());
    rss_kb.push_back(usage.ru_maxrss);
  }
  const auto median = [](auto v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  };
  std::printf("%.2f %.2f %ld\n", median(ms), *std::min_element(ms.begin(), ms.end()), median(rss_kb));
  return 0;
}
