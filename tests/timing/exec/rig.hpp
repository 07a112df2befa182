#pragma once
// Test rig: an event log, a lockstep clock and an executive, heap-allocated
// before start() (the executive is large), plus helpers to read the log.
// Job execution time is injected: the rig configures the declared clock
// (declared_time.hpp), so a job costs what its tasks declare and a loaded
// host can neither add nor hide a budget overrun.

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "fsw/exec/event_log.hpp"
#include "fsw/exec/executive.hpp"
#include "fsw/exec/lockstep_clock.hpp"
#include "tests/timing/exec/declared_time.hpp"

namespace syncarm::test {

struct Rig {
  exec::EventLog log;
  exec::LockstepClock clock{log};
  exec::Executive ex{log};

  /// Configures with `table` (which must outlive the rig), `threading` and
  /// declared job time (DeclaredJobTime::spend).
  exec::Status configure(std::span<const exec::RateGroupSpec> table, exec::Threading threading,
                         std::int64_t lockstepWaitNs = exec::kDefaultLockstepWaitNs) {
    exec::ExecConfig cfg;
    cfg.table = table;
    cfg.threading = threading;
    cfg.lockstepWaitNs = lockstepWaitNs;
    cfg.jobTimer = &kDeclaredJobTime;
    return ex.configure(cfg, clock);
  }

  /// Every stored event, oldest first (drains the log). Not for use under AllocationScope.
  std::vector<exec::Event> drainAll() {
    std::vector<exec::Event> out(exec::kEventLogCapacity);
    out.resize(log.drain(out));
    return out;
  }
};

inline std::unique_ptr<Rig> makeRig() {
  return std::make_unique<Rig>();
}

/// Events with id `id` among `evs`.
inline std::vector<exec::Event> withId(const std::vector<exec::Event>& evs, exec::EventId id) {
  std::vector<exec::Event> out;
  for (const auto& e : evs) {
    if (e.id == id) out.push_back(e);
  }
  return out;
}

/// gtest parameter name of a threading mode ("Single", "PerGroup").
inline std::string threadingName(const ::testing::TestParamInfo<exec::Threading>& info) {
  return info.param == exec::Threading::kSingle ? "Single" : "PerGroup";
}

inline std::int32_t packModes(exec::Mode from, exec::Mode to) {
  return (static_cast<std::int32_t>(from) << 8) | static_cast<std::int32_t>(to);
}

}  // namespace syncarm::test
