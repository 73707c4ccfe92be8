// Counts heap allocations (malloc, calloc, realloc, aligned allocation and operator new)
// made by the calling thread between construction and count(). Link alloc_counter.cpp
// into the test executable.
#pragma once

#include <cstdint>

namespace wheeltwin::testing {

/// Number of heap allocations made by this thread since it started.
std::uint64_t thread_allocations() noexcept;

/// Counts this thread's allocations within a scope.
class AllocationCounter {
 public:
  AllocationCounter() noexcept : start_(thread_allocations()) {}
  std::uint64_t count() const noexcept { return thread_allocations() - start_; }

 private:
  std::uint64_t start_;
};

}  // namespace wheeltwin::testing
