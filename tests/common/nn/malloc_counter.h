#pragma once
// Counts heap allocations made by this process while counting is on, by
// interposing glibc's malloc family. Include from exactly ONE source file of a
// test binary.
//
// A count of 0 only means something if the interposition is in effect (it is
// not when another malloc wins the symbol, e.g. under a sanitizer), so every
// AllocationCounter first makes deliberate allocations through malloc and
// operator new and throws (failing the test) unless it counted each of them.

#include <atomic>
#include <cstddef>
#include <cstdlib>
#include <new>
#include <stdexcept>
#include <string>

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

/// Allocations made while the guard lives. Throws std::logic_error on
/// construction if a deliberate allocation goes uncounted.
class AllocationCounter {
 public:
  AllocationCounter() {
    g_allocations = 0;
    g_count_allocations = true;
    // Through a volatile pointer so the compiler can neither elide the pair
    // nor call anything but the real malloc.
    void* (*volatile allocate)(std::size_t) = &std::malloc;
    std::free(allocate(64));
    ::operator delete(::operator new(64));  // libstdc++'s operator new calls malloc
    const long seen = g_allocations.exchange(0);
    if (seen != 2) {
      g_count_allocations = false;
      throw std::logic_error("AllocationCounter: counted " + std::to_string(seen) +
                             " of 2 deliberate allocations; malloc is not interposed, so a count "
                             "of 0 would prove nothing");
    }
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
