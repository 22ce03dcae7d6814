// Interrupted and failed runs leave things as they were (docs/interface.md "Files": written whole or
// not at all): no file behind, not even a hidden temporary; no ffmpeg left running; an earlier
// video's frames untouched by a video that fails half-way.
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <sstream>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include "run.hpp"

extern char** environ;

namespace hexaglide::app::testing {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

bool has_any_file(const fs::path& dir) {
  std::error_code ec;
  return fs::is_directory(dir, ec) && fs::directory_iterator(dir, ec) != fs::directory_iterator();
}

/// Starts `hexaglide ARGS` in `dir` with the environment plus `extra` (NAME=value overrides).
pid_t start(const TempDir& dir, const std::vector<std::string>& args,
            const std::map<std::string, std::string>& extra = {}) {
  std::vector<std::string> env;
  for (char** e = environ; *e != nullptr; ++e) {
    const std::string entry = *e;
    if (!extra.contains(entry.substr(0, entry.find('=')))) env.push_back(entry);
  }
  for (const auto& [name, value] : extra) {
    // Appended piece by piece: `name + "="` trips GCC 12's false -Wrestrict (PR 105329).
    std::string entry = name;
    entry += '=';
    entry += value;
    env.push_back(entry);
  }
  std::vector<std::string> argv{HEXAGLIDE_BINARY};
  argv.insert(argv.end(), args.begin(), args.end());
  const pid_t pid = ::fork();
  if (pid == 0) {
    std::vector<char*> a, e;
    for (std::string& s : argv) a.push_back(s.data());
    for (std::string& s : env) e.push_back(s.data());
    a.push_back(nullptr);
    e.push_back(nullptr);
    if (::chdir(dir.path().c_str()) != 0) ::_exit(126);
    ::execve(HEXAGLIDE_BINARY, a.data(), e.data());
    ::_exit(127);
  }
  return pid;
}

/// Polls `ready` every millisecond for up to 60 s; true when it held.
bool wait_for(const std::function<bool()>& ready) {
  const auto deadline = Clock::now() + std::chrono::seconds(60);
  while (Clock::now() < deadline) {
    if (ready()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return false;
}

/// Sends `sig` to `pid` and waits for it; the raw wait status.
int signal_and_wait(pid_t pid, int sig) {
  ::kill(pid, sig);
  int raw = 0;
  while (::waitpid(pid, &raw, 0) < 0 && errno == EINTR) {
  }
  return raw;
}

/// Every file of a folder by name, with its bytes.
std::map<std::string, std::string> contents_of(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const std::string& name : names_in(dir)) files[name] = read_file(dir / name);
  return files;
}

/// Whether `dir` holds a hidden temporary folder of the video's frames with a file in it.
bool frames_being_written(const fs::path& dir, fs::path* temp = nullptr) {
  for (const std::string& name : names_in(dir))
    if (name.starts_with(".video.tmp.") && has_any_file(dir / name)) {
      if (temp != nullptr) *temp = dir / name;
      return true;
    }
  return false;
}

/// True while a process `pid` exists (running or a zombie).
bool process_exists(pid_t pid) { return ::kill(pid, 0) == 0 || errno != ESRCH; }

TEST(InterruptE2e, SigintRemovesTheUnfinishedOutput) {
  TempDir dir;
  {
    // Long enough to be caught in the middle: 2 million poses.
    std::ofstream poses(dir / "poses.csv");
    poses << "t,x,y,z,rx,ry,rz\n";
    for (int k = 0; k < 2000000; ++k) poses << k << ",0,0,400,0,0,0.1\n";
  }
  const pid_t pid = start(dir, {"ik", "--trajectory", "poses.csv", "-o", "out"});
  ASSERT_GT(pid, 0);
  // Interrupt once the temporary output exists (and so is being written).
  const bool writing = wait_for([&] { return has_any_file(dir / "out"); });
  const int raw = signal_and_wait(pid, SIGINT);
  ASSERT_TRUE(writing) << "the run never started its output";
  if (WIFEXITED(raw) && WEXITSTATUS(raw) == 0) GTEST_SKIP() << "the run finished before the signal arrived";
  EXPECT_TRUE(WIFSIGNALED(raw) && WTERMSIG(raw) == SIGINT);
  EXPECT_FALSE(has_any_file(dir / "out")) << "a file was left in " << dir / "out";
}

/// How many threads process `pid` has (/proc/PID/status), 0 when it is gone.
int threads_of(pid_t pid) {
  std::istringstream status(read_file(fs::path("/proc") / std::to_string(pid) / "status"));
  for (std::string line; std::getline(status, line);)
    if (line.rfind("Threads:", 0) == 0) return std::atoi(line.c_str() + 8);
  return 0;
}

// Ctrl-C while a study's workers compute (both threads seen running): the run ends by the
// signal, and the output folder is as it was: the earlier sweep.csv byte for byte, nothing new,
// no temporary.
TEST(InterruptE2e, SigintStopsASweepAndLeavesTheEarlierStudy) {
  TempDir dir;
  dir.write("study.json", R"({"vary": {"rail_offset": {"from": 300, "to": 400, "step": 5}},
                              "figures": {"singularities": {}}})");
  fs::create_directories(dir / "out");
  dir.write("out/sweep.csv", "design,rail_offset,first_singular_angle,error\n0,300,0,\n");
  const std::string earlier = read_file(dir / "out/sweep.csv");
  const pid_t pid = start(dir, {"sweep", "study.json", "--jobs", "2", "-o", "out"});
  ASSERT_GT(pid, 0);
  const bool working = wait_for([&] { return threads_of(pid) >= 2; });
  const int raw = signal_and_wait(pid, SIGINT);
  ASSERT_TRUE(working) << "the workers never started";
  EXPECT_TRUE(WIFSIGNALED(raw) && WTERMSIG(raw) == SIGINT) << raw;
  EXPECT_EQ(names_in(dir / "out"), std::set<std::string>{"sweep.csv"});
  EXPECT_EQ(read_file(dir / "out/sweep.csv"), earlier);
}

/// An `ffmpeg` for the tests, first on PATH: it writes into its output file (the last
/// argument), records its process id, then sleeps (`exec`: the same process), ignoring
/// SIGTERM when `stubborn`, so that the run is sure to be caught while it works.
fs::path fake_ffmpeg(const TempDir& dir, bool stubborn) {
  fs::create_directories(dir / "bin");
  const fs::path script = dir.write("bin/ffmpeg", std::string("#!/bin/sh\n") + (stubborn ? "trap '' TERM\n" : "") +
                                                      "for last; do :; done\nprintf partial > \"$last\"\n"
                                                      "echo $$ > \"$FAKE_FFMPEG_PID\"\nexec sleep 60\n");
  fs::permissions(script, fs::perms::owner_all);
  return dir / "bin";
}

/// `video --mp4` with the fake ffmpeg, sent SIGTERM while ffmpeg runs (it reads none of the
/// frames fed to it, so the run waits on it): ffmpeg is stopped and reaped before the run ends
/// (no process of that id is left, not even a zombie), and nothing is left: not the frames
/// (not all written), no mp4, no temporary, no log.
void expect_sigterm_stops_ffmpeg(bool stubborn) {
  TempDir dir;
  const fs::path bin = fake_ffmpeg(dir, stubborn);
  const fs::path pid_file = dir / "ffmpeg.pid";
  const pid_t pid = start(dir, {"video", "--mp4", "--frames", "3", "--width", "160", "--height", "120", "-o", "out"},
                          {{"PATH", bin.string() + ":/usr/bin:/bin"}, {"FAKE_FFMPEG_PID", pid_file.string()}});
  ASSERT_GT(pid, 0);
  const bool started = wait_for([&] { return read_file(pid_file).find('\n') != std::string::npos; });
  const std::set<std::string> before = names_in(dir / "out");
  const auto sent = Clock::now();
  const int raw = signal_and_wait(pid, SIGTERM);
  const double seconds = std::chrono::duration<double>(Clock::now() - sent).count();
  ASSERT_TRUE(started) << "ffmpeg never started";
  const pid_t ffmpeg = std::atoi(read_file(pid_file).c_str());
  ASSERT_GT(ffmpeg, 0);
  int temporaries = 0;
  for (const std::string& name : before) temporaries += name.starts_with(".video.mp4.tmp.") ? 1 : 0;
  EXPECT_EQ(temporaries, 2) << "the mp4 and ffmpeg's log were being written";
  EXPECT_TRUE(WIFSIGNALED(raw) && WTERMSIG(raw) == SIGTERM) << raw;
  EXPECT_FALSE(process_exists(ffmpeg)) << "ffmpeg (" << ffmpeg << ") is still there";
  EXPECT_EQ(names_in(dir / "out"), std::set<std::string>{});
  // An ffmpeg that ignores SIGTERM gets SIGKILL after 2 s; one that obeys ends at once.
  if (stubborn) {
    EXPECT_GE(seconds, 1.9);
  } else {
    EXPECT_LT(seconds, 1.9);
  }
  if (process_exists(ffmpeg)) ::kill(ffmpeg, SIGKILL);
}

TEST(InterruptE2e, SigtermDuringMp4StopsAndReapsFfmpegAndLeavesNoTemporary) { expect_sigterm_stops_ffmpeg(false); }

TEST(InterruptE2e, AnFfmpegThatIgnoresSigtermIsKilled) { expect_sigterm_stops_ffmpeg(true); }

/// The first child process of `parent` whose command is `name`, or -1 (from /proc/PID/stat:
/// "pid (comm) state ppid ...").
pid_t child_named(pid_t parent, const std::string& name) {
  std::error_code ec;
  for (fs::directory_iterator it("/proc", ec), end; !ec && it != end; it.increment(ec)) {
    const std::string id = it->path().filename().string();
    if (id.find_first_not_of("0123456789") != std::string::npos) continue;
    const std::string stat = read_file(it->path() / "stat");
    const std::size_t open = stat.find('('), close = stat.rfind(')');
    if (open == std::string::npos || close == std::string::npos) continue;
    int ppid = 0;
    char state = 0;
    if (std::sscanf(stat.c_str() + close + 1, " %c %d", &state, &ppid) != 2 || ppid != parent) continue;
    if (stat.substr(open + 1, close - open - 1) == name) return std::atoi(stat.c_str());
  }
  return -1;
}

// The same with the real ffmpeg, caught while it encodes the frames fed to it: its log file
// appears when it starts, then its process is looked for.
TEST(InterruptE2e, SigtermDuringARealFfmpegStopsIt) {
  if (std::system("command -v ffmpeg >/dev/null 2>&1") != 0) GTEST_SKIP() << "ffmpeg is not on PATH";
  TempDir dir;
  const pid_t pid = start(dir, {"video", "--mp4", "--frames", "60", "--to", "100,50,500,0.3,0,0", "--width", "640",
                                "--height", "480", "-o", "out"});
  ASSERT_GT(pid, 0);
  pid_t ffmpeg = -1;
  int raw = 0;
  bool ended = false;
  wait_for([&] {
    for (const std::string& name : names_in(dir / "out"))
      if (name.starts_with(".video.mp4.tmp.") && name.ends_with(".log")) ffmpeg = child_named(pid, "ffmpeg");
    ended = ::waitpid(pid, &raw, WNOHANG) == pid;
    return ffmpeg > 0 || ended;
  });
  if (ffmpeg <= 0) GTEST_SKIP() << (ended ? "the run ended before ffmpeg was seen" : "ffmpeg never started");
  raw = signal_and_wait(pid, SIGTERM);
  EXPECT_TRUE(WIFSIGNALED(raw) && WTERMSIG(raw) == SIGTERM) << raw;
  EXPECT_FALSE(process_exists(ffmpeg));
  EXPECT_EQ(names_in(dir / "out"), std::set<std::string>{});
}

// A video whose frame k cannot be written (a folder stands where it must go, planted in the
// new frames' temporary folder while the run is stopped) ends with status 3, naming the frame,
// and leaves the earlier video's frames byte for byte as they were, and no temporary.
TEST(VideoFailureE2e, AFailedWriteInTheMiddleLeavesTheEarlierVideo) {
  TempDir dir;
  ASSERT_EQ(run(dir, "video --frames 4 --to 0,0,450,0,0,0 --width 160 --height 120 -o out").status, 0);
  const std::map<std::string, std::string> earlier = contents_of(dir / "out/video");
  ASSERT_EQ(earlier.size(), 4u);

  constexpr int kFrames = 400;
  const pid_t pid = start(dir, {"video", "--frames", std::to_string(kFrames), "--to", "100,0,500,0.2,0,0", "--width",
                                "160", "--height", "120", "-o", "out"});
  ASSERT_GT(pid, 0);
  fs::path temp;
  const bool seen = wait_for([&] { return frames_being_written(dir / "out", &temp); });
  ASSERT_TRUE(seen) << "the new frames' temporary folder never appeared";
  // Stopped, the run writes nothing; frames are written in order, so with m files there (the
  // last perhaps half-written), frame m + 3 is not begun.
  ::kill(pid, SIGSTOP);
  const int m = static_cast<int>(names_in(temp).size());
  ASSERT_LE(m + 3, kFrames) << "the run was nearly done when caught";
  char blocked[32];
  std::snprintf(blocked, sizeof blocked, "frame_%04d.png", m + 3);
  fs::create_directory(temp / blocked);
  ::kill(pid, SIGCONT);
  int raw = 0;
  ASSERT_EQ(::waitpid(pid, &raw, 0), pid);
  ASSERT_TRUE(WIFEXITED(raw)) << raw;
  EXPECT_EQ(WEXITSTATUS(raw), 3);

  EXPECT_EQ(names_in(dir / "out"), (std::set<std::string>{"video"})) << "the temporary folder is gone";
  EXPECT_EQ(contents_of(dir / "out/video"), earlier) << "the earlier video's frames changed";
}

// Interrupted while it writes its frames, a video leaves the earlier one's frames as they were
// and its temporary folder goes.
TEST(VideoFailureE2e, AnInterruptionInTheMiddleLeavesTheEarlierVideo) {
  TempDir dir;
  ASSERT_EQ(run(dir, "video --frames 3 --to 0,0,450,0,0,0 --width 160 --height 120 -o out").status, 0);
  const std::map<std::string, std::string> earlier = contents_of(dir / "out/video");
  const pid_t pid = start(
      dir, {"video", "--frames", "400", "--to", "100,0,500,0.2,0,0", "--width", "160", "--height", "120", "-o", "out"});
  ASSERT_GT(pid, 0);
  const bool writing = wait_for([&] { return frames_being_written(dir / "out"); });
  const int raw = signal_and_wait(pid, SIGINT);
  ASSERT_TRUE(writing) << "the new frames' temporary folder never appeared";
  if (WIFEXITED(raw) && WEXITSTATUS(raw) == 0) GTEST_SKIP() << "the run finished before the signal arrived";
  EXPECT_TRUE(WIFSIGNALED(raw) && WTERMSIG(raw) == SIGINT) << raw;
  EXPECT_EQ(names_in(dir / "out"), (std::set<std::string>{"video"}));
  EXPECT_EQ(contents_of(dir / "out/video"), earlier);
}

// The error message names the frame that could not be written, and nothing is announced.
TEST(VideoFailureE2e, AnUnwritableOutputIsThreeAndNamesThePath) {
  TempDir dir;
  dir.write("out", "a file where the output directory should be");
  const Outcome r = run(dir, "video --frames 2 --to 0,0,450,0,0,0 --width 160 --height 120 -o out/sub");
  EXPECT_EQ(r.status, 3);
  EXPECT_NE(r.err.find("out/sub"), std::string::npos) << r.err;
  EXPECT_EQ(r.out.find("Wrote"), std::string::npos) << r.out;
  // A file where the frames' folder must go: the frames are written, the swap refuses.
  fs::create_directory(dir / "out2");
  dir.write("out2/video", "not a folder");
  const Outcome taken = run(dir, "video --frames 2 --to 0,0,450,0,0,0 --width 160 --height 120 -o out2");
  EXPECT_EQ(taken.status, 3);
  EXPECT_NE(taken.err.find("out2/video"), std::string::npos) << taken.err;
  EXPECT_EQ(read_file(dir / "out2/video"), "not a folder");
  EXPECT_EQ(names_in(dir / "out2"), (std::set<std::string>{"video"}));
}

}  // namespace
}  // namespace hexaglide::app::testing
