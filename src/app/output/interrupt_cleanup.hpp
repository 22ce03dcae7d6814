#pragma once
/// Files written whole or not at all, also when the run is interrupted (interface.md
/// "Files"): temporary files register here, and SIGINT, SIGTERM and SIGHUP remove every
/// registered one before the process ends as the signal asks.
#include <filesystem>

namespace hexaglide::app {

/// Installs the signal handlers (once per process; main calls it).
void install_interrupt_cleanup();

/// Registers a temporary path for removal on interruption while this object lives. The
/// registry is a fixed table (the handler may only call async-signal-safe functions), so a
/// path that does not fit is simply not registered.
class ScopedTempPath {
 public:
  ScopedTempPath() = default;
  explicit ScopedTempPath(const std::filesystem::path& path);
  ScopedTempPath(ScopedTempPath&& other) noexcept;
  ScopedTempPath& operator=(ScopedTempPath&&) = delete;
  ScopedTempPath(const ScopedTempPath&) = delete;
  ~ScopedTempPath() { release(); }

  /// Stops watching the path (after it was renamed or removed).
  void release() noexcept;

 private:
  int slot_ = -1;
};

}  // namespace hexaglide::app
