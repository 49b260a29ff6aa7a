#pragma once
// Counts heap allocations made by this process while counting is on, by
// interposing glibc's malloc family. Include from exactly ONE source file of a
// test binary.

#include <atomic>
#include <cstddef>

extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* pointer, std::size_t size);
void* __libc_memalign(std::size_t alignment, std::size_t size);
}

namespace mact::testing {

inline std::atomic<bool> g_count_allocations{false};
inline std::atomic<long> g_allocations{0};

inline void note_allocation() {
  if (g_count_allocations.load(std::memory_order_relaxed)) {
    g_allocations.fetch_add(1, std::memory_order_relaxed);
  }
}

/// Allocations made while the guard lives.
class AllocationCounter {
 public:
  AllocationCounter() {
    g_allocations = 0;
    g_count_allocations = true;
  }
  ~AllocationCounter() { g_count_allocations = false; }
  long count() const { return g_allocations.load(); }
};

}  // namespace mact::testing

extern "C" {
void* malloc(std::size_t size) {
  mact::testing::note_allocation();
  return __libc_malloc(size);
}
void* calloc(std::size_t count, std::size_t size) {
  mact::testing::note_allocation();
  return __libc_calloc(count, size);
}
void* realloc(void* pointer, std::size_t size) {
  mact::testing::note_allocation();
  return __libc_realloc(pointer, size);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t size) {
  mact::testing::note_allocation();
  *out = __libc_memalign(alignment, size);
  return *out != nullptr ? 0 : 12;  // ENOMEM
}
void* aligned_alloc(std::size_t alignment, std::size_t size) {
  mact::testing::note_allocation();
  return __libc_memalign(alignment, size);
}
}
