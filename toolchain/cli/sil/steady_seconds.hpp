#pragma once
// The clock of the ground side's timeouts (ground.cpp, child.cpp, the tap, the SIL tests).
#include <chrono>

namespace syncarm::ground {

/// Seconds on the steady clock (any epoch: for differences only).
inline double nowS() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace syncarm::ground
