#pragma once
/// @file
/// Test support: counts every call of the global operator new (plain, array, aligned and
/// nothrow forms), so a test can state the contract "this step allocates nothing". Include this
/// header in exactly ONE source file of a test program: it replaces the program's global operator
/// new and delete.
///
/// @code
///   const omnisteer::test_support::AllocationCounter counter;
///   Step(params, input, dt, &state);
///   EXPECT_EQ(counter.count(), 0);
/// @endcode

#include <atomic>
#include <cstdlib>
#include <new>

namespace omnisteer::test_support {

/// Calls of the global operator new since the program started.
inline std::atomic<long> g_allocation_calls{0};

/// Counts the allocations made after its construction.
class AllocationCounter {
 public:
  AllocationCounter() : start_(g_allocation_calls.load()) {}
  [[nodiscard]] long count() const { return g_allocation_calls.load() - start_; }

 private:
  long start_;
};

}  // namespace omnisteer::test_support

// new and delete forward to malloc and free; gcc flags that pairing once they are inlined
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void* operator new(std::size_t size) {
  omnisteer::test_support::g_allocation_calls.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return ::operator new(size); }
void* operator new(std::size_t size, std::align_val_t alignment) {
  omnisteer::test_support::g_allocation_calls.fetch_add(1, std::memory_order_relaxed);
  const std::size_t a = static_cast<std::size_t>(alignment);
  // aligned_alloc wants a multiple of the alignment
  if (void* p = std::aligned_alloc(a, ((size == 0 ? 1 : size) + a - 1) / a * a)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size, std::align_val_t alignment) {
  return ::operator new(size, alignment);
}
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  try {
    return ::operator new(size);
  } catch (const std::bad_alloc&) {
    return nullptr;
  }
}
void* operator new[](std::size_t size, const std::nothrow_t& tag) noexcept {
  return ::operator new(size, tag);
}
void* operator new(std::size_t size, std::align_val_t alignment, const std::nothrow_t&) noexcept {
  try {
    return ::operator new(size, alignment);
  } catch (const std::bad_alloc&) {
    return nullptr;
  }
}
void* operator new[](std::size_t size, std::align_val_t alignment,
                     const std::nothrow_t& tag) noexcept {
  return ::operator new(size, alignment, tag);
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
#pragma GCC diagnostic pop
