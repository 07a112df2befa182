#pragma once
// Event ids of the mission app (range event_range::kApp).

#include "fsw/exec/event_sink.hpp"

namespace syncarm::app::events {

/// The controller refused the nav sample (non-finite). a0 = gnc::Status; a1 = tick (low 32 bits).
inline constexpr exec::EventId kControlRejected = exec::event_range::kApp + 0x01;
/// The guidance law failed; the arm holds (zero rate). a0 = gnc::Status; a1 = tick.
inline constexpr exec::EventId kGuidanceFailed = exec::event_range::kApp + 0x02;

}  // namespace syncarm::app::events
