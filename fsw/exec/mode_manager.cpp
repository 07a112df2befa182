#include "fsw/exec/mode_manager.hpp"

#include "fsw/exec/exec_events.hpp"

namespace syncarm::exec {
namespace {

std::int32_t packModes(Mode from, Mode to) noexcept {
  return (static_cast<std::int32_t>(from) << 8) | static_cast<std::int32_t>(to);
}

}  // namespace

bool ModeManager::isAllowed(Mode from, Mode to, ModeCause cause) noexcept {
  if (from == to) return true;
  if (to == Mode::kHold) return true;  // safing is always allowed
  return cause == ModeCause::kCommand;
}

Status ModeManager::request(Mode to, ModeCause cause, std::uint16_t detail) noexcept {
  const Mode from = mode();
  if (from == to) return Status::kOk;
  if (!isAllowed(from, to, cause)) {
    m_events.report(events::kModeRejected, Severity::kWarningLo, packModes(from, to),
                    static_cast<std::int32_t>(cause));
    return Status::kInvalidTransition;
  }
  m_mode.store(to, std::memory_order_release);
  m_transitions.fetch_add(1, std::memory_order_relaxed);
  const Severity sev = to == Mode::kHold ? Severity::kWarningHi : Severity::kActivityHi;
  m_events.report(events::kModeChange, sev, packModes(from, to),
                  (static_cast<std::int32_t>(cause) << 16) | detail);
  return Status::kOk;
}

void ModeManager::reset() noexcept {
  const Mode from = mode();
  m_mode.store(Mode::kStandby, std::memory_order_release);
  m_transitions.fetch_add(1, std::memory_order_relaxed);
  m_events.report(events::kModeChange, Severity::kActivityHi, packModes(from, Mode::kStandby),
                  static_cast<std::int32_t>(ModeCause::kStartup) << 16);
}

}  // namespace syncarm::exec
