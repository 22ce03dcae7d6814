// The interrupt registry (output/interrupt_cleanup.hpp) in a child process that gets SIGTERM:
// thousands of registered files, a path longer than PATH_MAX, a folder of files and a running
// child process are all cleaned up; a released path is left alone.
#include "output/interrupt_cleanup.hpp"

#include <signal.h>
#include <spawn.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <sys/wait.h>

#include "output/subprocess.hpp"
#include "temp_dir.hpp"

extern char** environ;

namespace hexaglide::app {
namespace {

namespace fs = std::filesystem;
using testing::read_file;
using testing::TempDir;

constexpr int kFiles = 3000;

/// "PREFIXk", built piece by piece: `"f" + std::to_string(k)` trips GCC 12's false
/// -Wrestrict (PR 105329).
std::string numbered(const char* prefix, int k, const char* suffix = "") {
  std::string s(prefix);
  s += std::to_string(k);
  s += suffix;
  return s;
}

/// A folder chain below `root` whose full path is longer than PATH_MAX (made with relative
/// steps: no single call sees the whole path). Returns the absolute path of a file in it.
fs::path deep_file(const fs::path& root) {
  const std::string segment(200, 'd');
  fs::path path = root;
  std::error_code ec;
  const fs::path here = fs::current_path();
  fs::current_path(root);
  while (path.native().size() <= PATH_MAX + 100) {
    fs::create_directory(segment);
    fs::current_path(segment);
    path /= segment;
  }
  std::ofstream("deep.txt") << "deep";
  fs::current_path(here);
  return path / "deep.txt";
}

/// Removes what deep_file made (std::filesystem::remove_all cannot: the paths are too long).
void remove_deep(const fs::path& root, const fs::path& file) {
  const fs::path here = fs::current_path();
  fs::current_path(root);
  int depth = 0;
  for (const auto& part : file.parent_path().lexically_relative(root)) {
    fs::current_path(part);
    ++depth;
  }
  std::error_code ec;
  fs::remove(file.filename(), ec);
  for (; depth > 0; --depth) {
    const fs::path name = fs::current_path().filename();
    fs::current_path("..");
    fs::remove(name, ec);
  }
  fs::current_path(here);
}

/// Whether a file exists at an absolute path of any length (stepping down relative to root).
bool deep_exists(const fs::path& root, const fs::path& file) {
  const fs::path here = fs::current_path();
  fs::current_path(root);
  for (const auto& part : file.parent_path().lexically_relative(root)) {
    std::error_code ec;
    fs::current_path(part, ec);
    if (ec) {
      fs::current_path(here);
      return false;
    }
  }
  const bool found = fs::exists(file.filename());
  fs::current_path(here);
  return found;
}

TEST(InterruptCleanup, SigtermRemovesEveryRegisteredTemporaryAndReapsTheChild) {
  TempDir dir;
  const fs::path deep = deep_file(dir.path());
  ASSERT_GT(deep.native().size(), static_cast<std::size_t>(PATH_MAX));
  int ready[2];
  ASSERT_EQ(::pipe(ready), 0);
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ::close(ready[0]);
    install_interrupt_cleanup();
    std::vector<std::unique_ptr<ScopedTempPath>> files;
    for (int k = 0; k < kFiles; ++k) {
      const fs::path p = dir / numbered("f", k);
      files.push_back(std::make_unique<ScopedTempPath>(p));  // registered before it exists
      std::ofstream(p) << k;
    }
    const ScopedTempPath long_one(deep);
    const ScopedTempPath folder(dir / "frames", ScopedTempPath::Kind::folder);
    fs::create_directory(dir / "frames");
    for (int k = 0; k < 50; ++k) std::ofstream(dir / "frames" / numbered("frame_", k, ".png")) << k;
    ScopedTempPath kept(dir / "kept");
    std::ofstream(dir / "kept") << "renamed into place";
    kept.release();
    ScopedChildProcess child;
    pid_t sleeper = -1;
    char sleep_path[] = "/bin/sleep", arg[] = "60";
    char* argv[] = {sleep_path, arg, nullptr};
    posix_spawnattr_t attributes;
    posix_spawnattr_init(&attributes);
    sigset_t none;
    sigemptyset(&none);
    posix_spawnattr_setsigmask(&attributes, &none);
    posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGMASK);
    const int spawned = ::posix_spawn(&sleeper, sleep_path, nullptr, &attributes, argv, environ);
    child.started(spawned == 0 ? sleeper : -1);
    const ssize_t written = ::write(ready[1], &sleeper, sizeof sleeper);
    (void)written;
    for (;;) ::pause();
  }
  ::close(ready[1]);
  pid_t sleeper = -1;
  ASSERT_EQ(::read(ready[0], &sleeper, sizeof sleeper), static_cast<ssize_t>(sizeof sleeper));
  ::close(ready[0]);
  ASSERT_GT(sleeper, 0);
  ASSERT_TRUE(fs::exists(dir / "f0"));
  ASSERT_TRUE(fs::exists(dir / numbered("f", kFiles - 1)));
  ASSERT_TRUE(deep_exists(dir.path(), deep));
  ASSERT_EQ(::kill(pid, SIGTERM), 0);
  int raw = 0;
  ASSERT_EQ(::waitpid(pid, &raw, 0), pid);
  EXPECT_TRUE(WIFSIGNALED(raw) && WTERMSIG(raw) == SIGTERM) << raw;
  // Reaped by the handler before the process ended: no process has that id any more (not
  // even a zombie).
  EXPECT_EQ(::kill(sleeper, 0), -1);
  EXPECT_EQ(errno, ESRCH);
  int left = 0;
  for (int k = 0; k < kFiles; ++k) left += fs::exists(dir / numbered("f", k)) ? 1 : 0;
  EXPECT_EQ(left, 0);
  EXPECT_FALSE(deep_exists(dir.path(), deep)) << "a path longer than PATH_MAX";
  remove_deep(dir.path(), deep);
  EXPECT_FALSE(fs::exists(dir / "frames"));
  EXPECT_EQ(read_file(dir / "kept"), "renamed into place") << "a released path is not removed";
}

TEST(InterruptCleanup, ReleasedRegistrationsCanBeReusedWithoutLimit) {
  // Far more registrations than any fixed table, each released: nothing accumulates (the
  // sanitizer build's leak check would see a node that is not freed).
  for (int k = 0; k < 100000; ++k) {
    ScopedTempPath p(std::string(static_cast<std::size_t>(k % 5000), 'x'));
    ASSERT_TRUE(p.watching());
    ScopedTempPath moved(std::move(p));
    EXPECT_FALSE(p.watching());
    EXPECT_TRUE(moved.watching());
  }
}

// The children run_program starts have no signal blocked (the starting thread blocks the
// interrupting ones meanwhile) and their exit or signal is reported.
TEST(Subprocess, ChildStartsWithNoSignalBlockedAndItsEndIsReported) {
  TempDir dir;
  const fs::path log = dir / "log";
  const ProgramResult mask = run_program("/bin/sh", {"sh", "-c", "grep SigBlk /proc/self/status"}, log);
  ASSERT_TRUE(mask.ok());
  EXPECT_EQ(read_file(log), "SigBlk:\t0000000000000000\n");
  const ProgramResult three = run_program("/bin/sh", {"sh", "-c", "exit 3"}, log);
  EXPECT_TRUE(three.started && three.exited);
  EXPECT_EQ(three.status, 3);
  const ProgramResult killed = run_program("/bin/sh", {"sh", "-c", "kill -TERM $$"}, log);
  EXPECT_TRUE(killed.started && !killed.exited);
  EXPECT_EQ(killed.signal, SIGTERM);
  const ProgramResult missing = run_program(dir / "no-such-program", {"x"}, log);
  EXPECT_FALSE(missing.started);
  EXPECT_EQ(missing.error, ENOENT);
  // Signals are unblocked again on this thread.
  sigset_t now;
  ASSERT_EQ(::pthread_sigmask(SIG_SETMASK, nullptr, &now), 0);
  EXPECT_EQ(sigismember(&now, SIGTERM), 0);
}

}  // namespace
}  // namespace hexaglide::app
