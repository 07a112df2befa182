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
/// A telecommand refused for its source: bad-source, too-many-sources or
/// seq-reused (kTcRejected(seq, status) follows it).
inline constexpr EventId kTcSourceRejected =
    exec::event_range::kIo + 8;  ///< a0 = source, a1 = TcStatus

/// The joint bus went silent: no drive sent anything for canopen::kBusSilentLimit
/// SYNCs (a bus-off behind a tunnel that forwards no error frames).
inline constexpr EventId kJointBusSilent =
    exec::event_range::kIo + 12;  ///< a0 = joint_faults bits, a1 = episode tick

/// A flight writer's serdata pool is empty (fsw/io/serdata_pool.hpp): the
/// sample was not sent (Cyclone holds every slot: readers not acknowledging).
inline constexpr EventId kSerdataPoolExhausted =
    exec::event_range::kIo + 13;  ///< a0 = the pool's slots, a1 = 0

/// Topics named in kSampleRejected.
enum TopicId : int { kTopicNav = 1, kTopicJoint = 2, kTopicTc = 3 };
/// Why a sample was rejected.
enum RejectReason : int {
  kInvalidInfo = 1,
  kWrongRun = 2,
  kNonFinite = 3,
  kBadQuaternion = 4,
  kTickMismatch = 5,
  kOutOfRange = 6,     ///< a finite value beyond its bound (docs/icd/inputs.md)
  kBadRotation = 7,    ///< a rotation matrix not orthonormal (2 %) or a reflection
  kTickBackwards = 8,  ///< an older tick of the episode last accepted (not a resend, not 0)
};

}  // namespace syncarm::io::events
