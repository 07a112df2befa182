#pragma once
// Process-wide heap allocation counter for tests (STYLE §4: prove it).
//
// Linking syncarm_alloc_counter replaces the global operator new/delete and
// interposes malloc/calloc/realloc/aligned_alloc/posix_memalign (Eigen goes
// straight to malloc), so any allocation on any thread is counted.
// Under AddressSanitizer the malloc interposition is left to ASan and only
// operator new is counted; allocCounterCountsMalloc() says which.

#include <cstdint>

namespace syncarm::test {

/// Allocations since process start (all threads).
std::uint64_t allocationCount() noexcept;

/// True when malloc-family calls are counted too (not under ASan).
bool allocCounterCountsMalloc() noexcept;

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
