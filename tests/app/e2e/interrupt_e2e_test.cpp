// An interrupted run leaves no file behind, not even its hidden temporary (interface.md
// "Files": written whole or not at all).
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "run.hpp"

namespace hexaglide::app::testing {
namespace {

namespace fs = std::filesystem;

bool has_any_file(const fs::path& dir) {
  std::error_code ec;
  return fs::is_directory(dir, ec) && fs::directory_iterator(dir, ec) != fs::directory_iterator();
}

TEST(InterruptE2e, SigintRemovesTheUnfinishedOutput) {
  TempDir dir;
  {
    // Long enough to be caught in the middle: 2 million poses.
    std::ofstream poses(dir / "poses.csv");
    poses << "t,x,y,z,rx,ry,rz\n";
    for (int k = 0; k < 2000000; ++k) poses << k << ",0,0,400,0,0,0.1\n";
  }
  const fs::path out = dir / "out";
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const std::string poses = (dir / "poses.csv").string(), out_dir = out.string();
    ::execl(HEXAGLIDE_BINARY, HEXAGLIDE_BINARY, "ik", "--trajectory", poses.c_str(), "-o", out_dir.c_str(),
            static_cast<char*>(nullptr));
    ::_exit(127);
  }
  // Interrupt once the temporary output exists (and so is being written).
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  bool writing = false;
  while (!writing && std::chrono::steady_clock::now() < deadline) {
    writing = has_any_file(out);
    if (!writing) std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  ::kill(pid, SIGINT);
  int raw = 0;
  ASSERT_EQ(::waitpid(pid, &raw, 0), pid);
  ASSERT_TRUE(writing) << "the run never started its output";
  if (WIFEXITED(raw) && WEXITSTATUS(raw) == 0) GTEST_SKIP() << "the run finished before the signal arrived";
  EXPECT_TRUE(WIFSIGNALED(raw) && WTERMSIG(raw) == SIGINT);
  EXPECT_FALSE(has_any_file(out)) << "a file was left in " << out;
}

}  // namespace
}  // namespace hexaglide::app::testing
