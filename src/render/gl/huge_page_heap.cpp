#include "gl/huge_page_heap.hpp"

#include <malloc.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <mutex>

#include <sys/mman.h>

namespace hexaglide::render::detail {

namespace {

constexpr std::uintptr_t kHugePage = std::uintptr_t{2} << 20;
constexpr int kLargestMmapThreshold = 32 << 20;  // glibc's DEFAULT_MMAP_THRESHOLD_MAX on 64-bit
constexpr int kHeapPad = 256 << 20;
constexpr int kDefaultTopPad = 128 << 10;  // glibc's DEFAULT_TOP_PAD

void prepare_heap() {
  mallopt(M_MMAP_THRESHOLD, kLargestMmapThreshold);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  mallopt(M_TOP_PAD, kHeapPad);
  // A block larger than the heap's free room makes it grow, by the block and the whole pad:
  // from the block to the new end is the heap's new room.
  const auto before = reinterpret_cast<std::uintptr_t>(sbrk(0));
  void* block = std::malloc(kLargestMmapThreshold - (1 << 20));
  const auto after = reinterpret_cast<std::uintptr_t>(sbrk(0));
  const auto at = reinterpret_cast<std::uintptr_t>(block);
  if (block != nullptr && at < after && after > before) {
    const std::uintptr_t lo = (at + kHugePage - 1) & ~(kHugePage - 1), hi = after & ~(kHugePage - 1);
    if (hi > lo) madvise(reinterpret_cast<void*>(lo), hi - lo, MADV_HUGEPAGE);
  }
  std::free(block);
  mallopt(M_TOP_PAD, kDefaultTopPad);
}

}  // namespace

void use_huge_page_heap() {
  static std::once_flag once;
  std::call_once(once, prepare_heap);
}

}  // namespace hexaglide::render::detail
