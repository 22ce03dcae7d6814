#pragma once
/// Files written whole or not at all, also when the run is interrupted (docs/interface.md
/// "Files"). Temporary files and folders register here before they are created, and child
/// processes (ffmpeg) before they are started. SIGINT, SIGTERM and SIGHUP then stop and reap
/// every registered child, remove every registered temporary, and end the process as the
/// signal asks.
///
/// The registry is a linked list of heap nodes, each allocated and filled before it is
/// published, so that it has no size or path-length limit and registering can fail only by
/// throwing std::bad_alloc, never silently. The signal handler only reads it (atomic loads)
/// and calls async-signal-safe functions; the normal code that adds and removes nodes holds a
/// mutex among its own threads, never frees a node a handler may be reading, and never
/// changes a node once published.
#include <signal.h>
#include <termios.h>

#include <filesystem>

#include <sys/types.h>

namespace hexaglide::app {

/// Installs the signal handlers (once per process; main calls it). A signal that was ignored
/// when the program started (`nohup`, a background job of a non-interactive shell) stays ignored.
void install_interrupt_cleanup();

namespace detail {
struct CleanupNode;
}

/// Registers a temporary for removal on interruption while this object lives: a file
/// (unlinked), or a folder that this run fills with files (they are removed, then the folder).
/// Register before creating it. Throws std::bad_alloc when it cannot register; any number of
/// paths of any length can be registered.
class ScopedTempPath {
 public:
  enum class Kind { file, folder };

  ScopedTempPath() = default;
  explicit ScopedTempPath(const std::filesystem::path& path, Kind kind = Kind::file);
  ScopedTempPath(ScopedTempPath&& other) noexcept;
  ScopedTempPath& operator=(ScopedTempPath&& other) noexcept;
  ScopedTempPath(const ScopedTempPath&) = delete;
  ScopedTempPath& operator=(const ScopedTempPath&) = delete;
  ~ScopedTempPath() { release(); }

  /// Stops watching the path (after it was renamed or removed).
  void release() noexcept;
  /// True while registered.
  bool watching() const { return node_ != nullptr; }

 private:
  detail::CleanupNode* node_ = nullptr;
};

/// A child process to stop and reap on interruption, before the temporaries are removed (the
/// child may be writing one): it gets SIGTERM, and SIGKILL if it has not ended 2 s later.
/// Use: construct, start the child, call started(pid); once it has ended, wait for it with
/// WNOWAIT (it stays a zombie, so its pid cannot be reused), call release(), then reap it.
class ScopedChildProcess {
 public:
  /// Registers a child about to start, and blocks SIGINT, SIGTERM and SIGHUP on this thread
  /// until started(), so that no interruption falls between the start and the registration
  /// (a handler running meanwhile on another thread waits for started()). Start the child
  /// with an empty signal mask. Throws std::bad_alloc when it cannot register.
  ScopedChildProcess();
  ScopedChildProcess(const ScopedChildProcess&) = delete;
  ScopedChildProcess& operator=(const ScopedChildProcess&) = delete;
  ~ScopedChildProcess();

  /// The child's pid, or -1 when it could not be started. Unblocks the signals.
  void started(pid_t pid) noexcept;
  /// Stops watching (the child has ended and was waited for, or never started).
  void release() noexcept;

 private:
  detail::CleanupNode* node_ = nullptr;
  bool signals_blocked_ = false;
  sigset_t previous_mask_{};
};

/// Whether a progress line (progress_line.hpp) stands on standard error, a terminal: an
/// interruption then erases it first, so that the shell's next prompt starts on a clean line.
void mark_progress_line(bool shown) noexcept;

/// Terminal settings to put back on interruption, first of all, while this object lives: the
/// menu's line editor keeps the terminal prepared for the whole session (input/line_editor.cpp),
/// and the shell must not be left with it. One at a time (the line editor is one per process).
class ScopedTerminalSettings {
 public:
  ScopedTerminalSettings(int fd, const termios& settings) noexcept;
  ScopedTerminalSettings(const ScopedTerminalSettings&) = delete;
  ScopedTerminalSettings& operator=(const ScopedTerminalSettings&) = delete;
  ~ScopedTerminalSettings();
};

}  // namespace hexaglide::app
