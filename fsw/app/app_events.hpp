#pragma once
// Event ids of the GNC components (range event_range::kApp), with a0/a1.
#include "fsw/exec/event_sink.hpp"

namespace syncarm::app::events {

using exec::EventId;
/// The controller refused the nav sample (non-finite). a0 = gnc::Status, a1 = episode tick.
inline constexpr EventId kControlRejected = exec::event_range::kApp + 0x01;
/// The guidance law failed; the arm holds (zero rate). a0 = gnc::Status, a1 = episode tick.
inline constexpr EventId kGuidanceFault = exec::event_range::kApp + 0x02;
/// No fresh nav for the stale limit: HOLD. a0 = nav age (ticks), a1 = last fresh tick.
inline constexpr EventId kNavStale = exec::event_range::kApp + 0x03;
/// A new episode started (control and guidance reset). a0 = episode, a1 = 0.
inline constexpr EventId kEpisodeStart = exec::event_range::kApp + 0x04;
/// Run-time assurance (gnc::RtaGuidance), one event per switch, raised by the
/// guidance task at the step that switched:
/// the policy's command left the envelope, DLS flies from this step.
/// a0 = gnc::RtaCheck bits the policy's command fired, a1 = episode tick.
inline constexpr EventId kRtaToRecovery = exec::event_range::kApp + 0x05;
/// The policy flies again (dwell served, return margins met).
/// a0 = switches back to the policy this episode, a1 = episode tick.
inline constexpr EventId kRtaToPrimary = exec::event_range::kApp + 0x06;
/// DLS's command left the envelope too: zero command, HOLD (reason rta).
/// a0 = gnc::RtaCheck bits the recovery's command fired, a1 = episode tick.
inline constexpr EventId kRtaToHold = exec::event_range::kApp + 0x07;

}  // namespace syncarm::app::events
