#pragma once
// Assertions for programming and configuration errors (STYLE §7, channel 1).
// Bad data from outside never reaches an assert: it is a Status and an event.

#include <cstdio>
#include <cstdlib>

namespace syncarm::core {

/// Reports a failed assertion with its context and aborts. Never returns.
[[noreturn]] inline void assertFailed(const char* expr, const char* file, int line) noexcept {
  std::fprintf(stderr, "SYNCARM_ASSERT(%s) failed at %s:%d\n", expr, file, line);
  std::abort();
}

}  // namespace syncarm::core

/// Checks an invariant in every build type (flight code keeps its asserts).
#define SYNCARM_ASSERT(expr) \
  ((expr) ? static_cast<void>(0) : ::syncarm::core::assertFailed(#expr, __FILE__, __LINE__))
