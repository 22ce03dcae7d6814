#include "output/interrupt_cleanup.hpp"

#include <dirent.h>
#include <fcntl.h>
#include <pthread.h>
#include <time.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <climits>
#include <cstring>
#include <memory>
#include <mutex>
#include <string>
#include <utility>

#include <sys/wait.h>

namespace hexaglide::app {

namespace detail {

/// One registered temporary or child. Everything but `state` is written before the node is
/// published and never changed after, so that a handler reading it concurrently sees it whole.
struct CleanupNode {
  enum Type { file, folder, child };
  /// For a child: kSpawning until started(), then kRunning (or kNone when it did not start).
  enum State : int { kNone = 0, kSpawning = 1, kRunning = 2 };

  Type type = file;
  std::string path;               ///< file or folder; its c_str() is what the handler uses
  std::atomic<pid_t> pid{-1};     ///< child
  std::atomic<int> state{kNone};  ///< child
  std::atomic<CleanupNode*> next{nullptr};
};

}  // namespace detail

namespace {

using detail::CleanupNode;

// Process-wide by necessity: a signal handler sees no other state.
std::atomic<CleanupNode*> registry_head{nullptr};
// Held by normal code (never by the handler) while it links or unlinks a node.
std::mutex registry_mutex;
// Set by the first handler before it reads the registry; from then on no node is freed.
std::atomic<bool> cleaning{false};

constexpr int kSignals[] = {SIGINT, SIGTERM, SIGHUP};

// ScopedTerminalSettings': the settings are written before the descriptor publishes them.
termios terminal_settings{};
std::atomic<int> terminal_fd{-1};

// mark_progress_line's: a progress line stands on standard error.
std::atomic<bool> progress_line_shown{false};

void publish(CleanupNode* node) {
  const std::lock_guard lock(registry_mutex);
  node->next.store(registry_head.load());
  registry_head.store(node);
}

/// Unlinks `node` and frees it unless a handler may be reading it. Sequentially consistent
/// atomics order the unlink before the test of `cleaning`, and a handler's store to `cleaning`
/// before its reads of the list: either the handler cannot reach the node any more, or this
/// sees `cleaning` and leaves the node alone (the process is ending anyway).
void retire(CleanupNode* node) noexcept {
  {
    const std::lock_guard lock(registry_mutex);
    std::atomic<CleanupNode*>* link = &registry_head;
    while (link->load() != nullptr && link->load() != node) link = &link->load()->next;
    if (link->load() == node) link->store(node->next.load());
  }
  if (!cleaning.load()) delete node;
}

// ---- In the signal handler: async-signal-safe calls only (tcsetattr, write, kill, waitpid, nanosleep,
// open, openat, unlinkat, close, sigaction, raise, and getdents64, a bare Linux system call), no
// allocation, no lock.

/// Carriage return and erase to the end of the line: the progress line goes (its stream,
/// std::cerr, is unbuffered: nothing of it is left to come after).
void erase_progress_line() {
  constexpr char kErase[] = "\r\033[K";
  if (progress_line_shown.load()) (void)!::write(STDERR_FILENO, kErase, sizeof kErase - 1);
}

/// TCSANOW: after a hang-up, output that cannot drain must not hold the handler.
void restore_terminal() {
  const int fd = terminal_fd.load();
  if (fd >= 0) ::tcsetattr(fd, TCSANOW, &terminal_settings);
}

void sleep_ms(long ms) {
  timespec t{0, ms * 1000000L};
  while (::nanosleep(&t, &t) != 0 && errno == EINTR) {
  }
}

/// True once `pid` has ended and been reaped (here or by the thread that started it).
bool reaped(pid_t pid) {
  int status = 0;
  const pid_t r = ::waitpid(pid, &status, WNOHANG);
  return r == pid || (r < 0 && errno != EINTR);
}

/// SIGTERM to every running child, then wait up to 2 s for each (ffmpeg closes its output on
/// SIGTERM), then SIGKILL and reap what is left.
void stop_children() {
  for (CleanupNode* n = registry_head.load(); n != nullptr; n = n->next.load()) {
    if (n->type != CleanupNode::child) continue;
    // The thread starting it has the signals blocked: it is not this one, and soon done.
    while (n->state.load() == CleanupNode::kSpawning) sleep_ms(1);
    if (n->state.load() == CleanupNode::kRunning) ::kill(n->pid.load(), SIGTERM);
  }
  for (CleanupNode* n = registry_head.load(); n != nullptr; n = n->next.load()) {
    if (n->type != CleanupNode::child || n->state.load() != CleanupNode::kRunning) continue;
    const pid_t pid = n->pid.load();
    bool done = false;
    for (int waited = 0; !(done = reaped(pid)) && waited < 2000; waited += 10) sleep_ms(10);
    if (!done) {
      ::kill(pid, SIGKILL);
      int status = 0;
      while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
      }
    }
  }
}

/// Copies the component [p, end) of a path into `name`; false when it does not fit a name.
bool component(const char* p, const char* end, char (&name)[NAME_MAX + 1]) {
  const auto length = static_cast<std::size_t>(end - p);
  if (length == 0 || length > NAME_MAX) return false;
  std::memcpy(name, p, length);
  name[length] = '\0';
  return true;
}

/// Opens (O_PATH) the folder that holds the last component of `path`, which goes to `name`,
/// walking one component at a time with openat, so that a path of any length works (a
/// single call refuses one longer than PATH_MAX). -1 on failure.
int open_parent(const char* path, char (&name)[NAME_MAX + 1]) {
  constexpr int kFlags = O_PATH | O_DIRECTORY | O_CLOEXEC;
  int dir = *path == '/' ? ::open("/", kFlags) : ::openat(AT_FDCWD, ".", kFlags);
  for (const char* p = path; dir >= 0;) {
    while (*p == '/') ++p;
    const char* end = p;
    while (*end != '\0' && *end != '/') ++end;
    const char* next = end;
    while (*next == '/') ++next;
    if (!component(p, end, name)) break;
    if (*next == '\0') return dir;  // `name` is the last component
    const int sub = ::openat(dir, name, kFlags);
    ::close(dir);
    dir = sub;
    p = next;
  }
  if (dir >= 0) ::close(dir);
  return -1;
}

/// Removes the file at `path`, of any length.
void remove_file(const char* path) {
  char name[NAME_MAX + 1];
  const int parent = open_parent(path, name);
  if (parent < 0) return;
  ::unlinkat(parent, name, 0);
  ::close(parent);
}

/// Removes the files of a folder this run filled (no subfolders), then the folder. Another
/// thread may still be writing into it (the frame pipeline's, while a video renders): a file
/// it creates after the listing makes the folder non-empty again, so the listing is repeated
/// until the folder goes (a pass takes microseconds, a frame milliseconds).
void remove_folder(const char* path) {
  char name[NAME_MAX + 1];
  const int parent = open_parent(path, name);
  if (parent < 0) return;
  for (int attempt = 0; attempt < 1000; ++attempt) {
    const int fd = ::openat(parent, name, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd >= 0) {
      alignas(8) char buffer[4096];
      for (ssize_t n; (n = ::getdents64(fd, buffer, sizeof buffer)) > 0;) {
        for (ssize_t at = 0; at < n;) {
          const auto* entry = reinterpret_cast<const dirent64*>(buffer + at);
          at += entry->d_reclen;
          if (std::strcmp(entry->d_name, ".") != 0 && std::strcmp(entry->d_name, "..") != 0)
            ::unlinkat(fd, entry->d_name, 0);
        }
      }
      ::close(fd);
    }
    if (::unlinkat(parent, name, AT_REMOVEDIR) == 0 || errno != ENOTEMPTY) break;
  }
  ::close(parent);
}

void remove_temporaries() {
  for (CleanupNode* n = registry_head.load(); n != nullptr; n = n->next.load())
    if (n->type == CleanupNode::file) remove_file(n->path.c_str());
  for (CleanupNode* n = registry_head.load(); n != nullptr; n = n->next.load())
    if (n->type == CleanupNode::folder) remove_folder(n->path.c_str());
}

extern "C" void clean_up_and_end(int sig) {
  // One handler cleans; one that starts meanwhile on another thread waits for the end.
  if (cleaning.exchange(true)) {
    for (;;) ::pause();
  }
  const int saved_errno = errno;
  restore_terminal();
  erase_progress_line();
  stop_children();
  remove_temporaries();
  // Again: a thread still running meanwhile (the frames') may have drawn it anew.
  erase_progress_line();
  struct sigaction default_action {};
  default_action.sa_handler = SIG_DFL;
  sigemptyset(&default_action.sa_mask);
  ::sigaction(sig, &default_action, nullptr);
  errno = saved_errno;
  // Delivered when this handler returns (the signal is blocked while it runs): the process
  // ends as the signal asks, with the status a shell expects of it.
  ::raise(sig);
}

}  // namespace

void install_interrupt_cleanup() {
  struct sigaction action {};
  action.sa_handler = clean_up_and_end;
  sigemptyset(&action.sa_mask);
  for (int sig : kSignals) sigaddset(&action.sa_mask, sig);  // no second handler on this thread
  for (int sig : kSignals) {
    struct sigaction old {};
    if (::sigaction(sig, nullptr, &old) == 0 && old.sa_handler == SIG_IGN) continue;
    ::sigaction(sig, &action, nullptr);
  }
}

ScopedTempPath::ScopedTempPath(const std::filesystem::path& path, Kind kind) {
  auto node = std::make_unique<CleanupNode>();
  node->type = kind == Kind::folder ? CleanupNode::folder : CleanupNode::file;
  node->path = path.native();
  publish(node.get());
  node_ = node.release();
}

ScopedTempPath::ScopedTempPath(ScopedTempPath&& other) noexcept : node_(std::exchange(other.node_, nullptr)) {}

ScopedTempPath& ScopedTempPath::operator=(ScopedTempPath&& other) noexcept {
  if (this != &other) {
    release();
    node_ = std::exchange(other.node_, nullptr);
  }
  return *this;
}

void ScopedTempPath::release() noexcept {
  if (node_ != nullptr) retire(std::exchange(node_, nullptr));
}

ScopedChildProcess::ScopedChildProcess() {
  auto node = std::make_unique<CleanupNode>();
  node->type = CleanupNode::child;
  node->state.store(CleanupNode::kSpawning);
  // Blocked before the node is published: a handler on this thread would wait for started()
  // for ever.
  sigset_t block;
  sigemptyset(&block);
  for (int sig : kSignals) sigaddset(&block, sig);
  signals_blocked_ = ::pthread_sigmask(SIG_BLOCK, &block, &previous_mask_) == 0;
  try {
    publish(node.get());
  } catch (...) {
    started(-1);
    throw;
  }
  node_ = node.release();
}

void ScopedChildProcess::started(pid_t pid) noexcept {
  if (node_ != nullptr) {
    node_->pid.store(pid);
    node_->state.store(pid > 0 ? CleanupNode::kRunning : CleanupNode::kNone);
  }
  // A signal that came meanwhile is delivered now, to a handler that knows the child.
  if (signals_blocked_) ::pthread_sigmask(SIG_SETMASK, &previous_mask_, nullptr);
  signals_blocked_ = false;
}

void ScopedChildProcess::release() noexcept {
  if (node_ == nullptr) return;
  node_->state.store(CleanupNode::kNone);
  retire(std::exchange(node_, nullptr));
}

ScopedChildProcess::~ScopedChildProcess() {
  if (signals_blocked_) started(-1);
  release();
}

void mark_progress_line(bool shown) noexcept { progress_line_shown.store(shown); }

ScopedTerminalSettings::ScopedTerminalSettings(int fd, const termios& settings) noexcept {
  terminal_settings = settings;
  terminal_fd.store(fd);
}

ScopedTerminalSettings::~ScopedTerminalSettings() { terminal_fd.store(-1); }

}  // namespace hexaglide::app
