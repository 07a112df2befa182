#pragma once
// Success monitor of SPEC §6 / paper §4.1, sampled once per agent step.
// A sample is inside when r~_ax < position, r~_tx < position and
// theta~ < angle. A run of k consecutive inside samples lasts k * dt (each
// sample stands for its agent step). Success: the longest run lasts at least
// `hold`. First entry: the time stamp of the first inside sample.

#include <cstdint>

#include "fsw/gnc/ee_state.hpp"

namespace syncarm::gnc {

/// What the monitor reports at any time (and at the end of an episode).
struct SuccessReport {
  bool success = false;
  bool entered = false;
  double firstEntryTime = -1.0;  ///< s; -1 when never inside
  double longestInside = 0.0;    ///< s, longest consecutive time inside
  double totalInside = 0.0;      ///< s, all inside samples
  EeErrors final{};              ///< errors of the last sample
};

class SuccessMonitor {
 public:
  /// thresholds: the success definition; dt: the sampling period (s, > 0).
  /// Returns kBadArgument for a non-positive dt or threshold.
  [[nodiscard]] Status configure(const SuccessThresholds& thresholds, double dt);
  /// Forgets everything (start of an episode).
  void reset();
  /// One sample at time t (s) with errors e. Returns whether it is inside.
  bool update(double t, const EeErrors& e);
  const SuccessReport& report() const { return m_report; }
  /// Whether errors e are inside the thresholds.
  bool inside(const EeErrors& e) const;

 private:
  SuccessThresholds m_thresholds{};
  double m_dt = 0.0;
  std::int64_t m_holdSamples = 0;
  std::int64_t m_run = 0;
  std::int64_t m_longest = 0;
  std::int64_t m_total = 0;
  SuccessReport m_report{};
};

}  // namespace syncarm::gnc
