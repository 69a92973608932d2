#pragma once
// A counting replacement of the global operator new, for the tests that show a loop does not touch the
// heap (issue 7): allocation_count() before and after, the difference is what the loop allocated.
//
// A replacement operator new may not be inline and must be defined once per program
// ([replacement.functions]), so this header DEFINES it: include it from exactly one .cpp of a test
// executable (each tests/<area>/ folder is one executable, tests/CMakeLists.txt). A second inclusion in
// the same executable fails to link (multiple definition); it cannot go unnoticed.
#include <atomic>
#include <cstddef>
#include <cstdlib>
#include <new>

// GCC 12 sees an inlined std::allocator's `new` paired with the free() below and warns; the pair
// (malloc in operator new, free in operator delete) is matched, so the warning is a false positive. Not
// popped: the warning is raised in the including file's code, wherever it inlines these definitions.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#endif

namespace sideslip::testing {

// Calls of operator new (new[] and the nothrow forms call it too) since the program started.
inline std::atomic<std::size_t> g_operator_new_calls{0};

inline std::size_t allocation_count() { return g_operator_new_calls.load(std::memory_order_relaxed); }

}  // namespace sideslip::testing

void* operator new(std::size_t size) {
  sideslip::testing::g_operator_new_calls.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
