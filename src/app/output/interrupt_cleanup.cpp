#include "output/interrupt_cleanup.hpp"

#include <unistd.h>

#include <array>
#include <atomic>
#include <csignal>
#include <cstring>
#include <utility>

namespace hexaglide::app {
namespace {

// Process-wide by necessity: a signal handler sees no other state. At most a few temporary
// files are open at once (one per output being written, plus ffmpeg's log).
constexpr int kSlots = 16;
constexpr std::size_t kMaxPath = 4096;

enum SlotState : int { kFree = 0, kClaimed = 1, kActive = 2 };

struct Slot {
  std::atomic<int> state{kFree};
  char path[kMaxPath] = {};
};

std::array<Slot, kSlots> slots;

extern "C" void remove_temporaries_and_end(int sig) {
  for (Slot& s : slots)
    if (s.state.load() == kActive) ::unlink(s.path);
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

}  // namespace

void install_interrupt_cleanup() {
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) std::signal(sig, remove_temporaries_and_end);
}

ScopedTempPath::ScopedTempPath(const std::filesystem::path& path) {
  const std::string& text = path.native();
  if (text.size() >= kMaxPath) return;
  for (int i = 0; i < kSlots; ++i) {
    int expected = kFree;
    if (slots[i].state.compare_exchange_strong(expected, kClaimed)) {
      std::memcpy(slots[i].path, text.c_str(), text.size() + 1);
      slots[i].state.store(kActive);
      slot_ = i;
      return;
    }
  }
}

ScopedTempPath::ScopedTempPath(ScopedTempPath&& other) noexcept : slot_(std::exchange(other.slot_, -1)) {}

void ScopedTempPath::release() noexcept {
  if (slot_ >= 0) slots[slot_].state.store(kFree);
  slot_ = -1;
}

}  // namespace hexaglide::app
