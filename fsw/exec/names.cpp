// Printable names of the executive's enums and event ids.
#include "fsw/exec/exec_events.hpp"
#include "fsw/exec/status.hpp"

namespace syncarm::exec {

const char* toString(Status s) noexcept {
  switch (s) {
    case Status::kOk:
      return "kOk";
    case Status::kBadConfig:
      return "kBadConfig";
    case Status::kFull:
      return "kFull";
    case Status::kWrongState:
      return "kWrongState";
    case Status::kTickOutOfOrder:
      return "kTickOutOfOrder";
    case Status::kStopped:
      return "kStopped";
    case Status::kInvalidTransition:
      return "kInvalidTransition";
    case Status::kOsError:
      return "kOsError";
    case Status::kBadCpu:
      return "kBadCpu";
  }
  return "?";
}

const char* toString(Mode m) noexcept {
  switch (m) {
    case Mode::kStandby:
      return "STANDBY";
    case Mode::kSync:
      return "SYNC";
    case Mode::kHold:
      return "HOLD";
  }
  return "?";
}

const char* toString(ModeCause c) noexcept {
  switch (c) {
    case ModeCause::kStartup:
      return "startup";
    case ModeCause::kCommand:
      return "command";
    case ModeCause::kOverrun:
      return "overrun";
    case ModeCause::kDeadlineMiss:
      return "deadline-miss";
    case ModeCause::kWatchdog:
      return "watchdog";
    case ModeCause::kTask:
      return "task";
  }
  return "?";
}

namespace events {

const char* eventName(EventId id) noexcept {
  switch (id) {
    case kModeChange:
      return "kModeChange";
    case kModeRejected:
      return "kModeRejected";
    case kBudgetOverrun:
      return "kBudgetOverrun";
    case kDeadlineMiss:
      return "kDeadlineMiss";
    case kReleaseSkipped:
      return "kReleaseSkipped";
    case kWatchdog:
      return "kWatchdog";
    case kTickOutOfOrder:
      return "kTickOutOfOrder";
    case kTickLate:
      return "kTickLate";
    case kNoRealtimePriority:
      return "kNoRealtimePriority";
    case kNoMemoryLock:
      return "kNoMemoryLock";
    case kEventsSuppressed:
      return "kEventsSuppressed";
    case kStarted:
      return "kStarted";
    case kCpuRefused:
      return "kCpuRefused";
    default:
      return nullptr;
  }
}

}  // namespace events
}  // namespace syncarm::exec
