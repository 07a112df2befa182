#pragma once
// Event ids of fsw/io (range event_range::kIo), with the meaning of a0/a1.
#include "fsw/exec/event_sink.hpp"

namespace syncarm::io::events {

using exec::EventId;
inline constexpr EventId kDdsCallFailed =
    exec::event_range::kIo + 0;  ///< a0 = call site, a1 = dds return code
inline constexpr EventId kSampleRejected =
    exec::event_range::kIo + 1;  ///< a0 = topic (TopicId), a1 = reason (RejectReason)
inline constexpr EventId kTcRejected = exec::event_range::kIo + 3;    ///< a0 = seq, a1 = TcStatus
inline constexpr EventId kTcAccepted = exec::event_range::kIo + 4;    ///< a0 = seq, a1 = kind
inline constexpr EventId kJointBusFault =
    exec::event_range::kIo + 7;  ///< a0 = joints missing this tick (bits), a1 = episode tick

/// Topics named in kSampleRejected.
enum TopicId : int { kTopicNav = 1, kTopicJoint = 2, kTopicTc = 3 };
/// Why a sample was rejected.
enum RejectReason : int {
  kInvalidInfo = 1,
  kWrongRun = 2,
  kNonFinite = 3,
  kBadQuaternion = 4,
  kTickMismatch = 5
};

}  // namespace syncarm::io::events
