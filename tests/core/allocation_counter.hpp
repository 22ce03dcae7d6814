#pragma once
// Counts heap allocations in a marked section (like Drake's LimitMalloc): the test binary
// interposes malloc, so operator new, Eigen's aligned_malloc and any library call are seen.
#include <cstddef>

namespace hexaglide::testing {

/// Number of malloc calls made by this thread since the process started.
std::size_t allocations_so_far();

/// Allocations made between construction and count().
class AllocationCounter {
 public:
  AllocationCounter() : start_(allocations_so_far()) {}
  std::size_t count() const { return allocations_so_far() - start_; }

 private:
  std::size_t start_;
};

}  // namespace hexaglide::testing
