#include "allocation_counter.hpp"

#include <cstdlib>

extern "C" void* __libc_malloc(std::size_t size);

namespace {
thread_local std::size_t allocations = 0;
}

// Interposes glibc's malloc for the whole test process; the memory is glibc's, so free,
// realloc and the aligned variants stay glibc's own.
extern "C" void* malloc(std::size_t size) {
  ++allocations;
  return __libc_malloc(size);
}

namespace hexaglide::testing {
std::size_t allocations_so_far() { return allocations; }
}  // namespace hexaglide::testing
