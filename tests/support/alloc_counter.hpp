#pragma once
// Process-wide heap allocation counter for tests (STYLE §4: prove it).
//
// Linking syncarm_alloc_counter counts every allocation on any thread:
//   - plain builds: it replaces the global operator new/delete and interposes
//     malloc/calloc/realloc/aligned_alloc/posix_memalign (Eigen goes straight
//     to malloc);
//   - sanitizer builds (ASan, TSan), whose runtime owns malloc and operator
//     new: it installs the runtime's malloc hook, which sees both.
// A test that proves "no heap" first asserts allocCounterIsLive(), so it can
// never pass because the counter went blind.

#include <cstdint>

namespace syncarm::test {

/// Allocations since process start (all threads).
std::uint64_t allocationCount() noexcept;

/// Makes one malloc and one operator new and says whether both were
/// counted. Every zero-allocation test asserts it.
bool allocCounterIsLive() noexcept;

/// Called on the allocating thread for every allocation counted (after the
/// count), while installed; nullptr removes it. The per-thread tracer of
/// syncarm-fsw-alloccount (alloc_trace.hpp) is one.
using AllocationObserver = void (*)() noexcept;
void setAllocationObserver(AllocationObserver f) noexcept;

/// Counts the allocations made while it is alive.
class AllocationScope {
 public:
  AllocationScope() noexcept : m_start(allocationCount()) {}
  /// Allocations since construction.
  std::uint64_t count() const noexcept { return allocationCount() - m_start; }

 private:
  std::uint64_t m_start;
};

}  // namespace syncarm::test
