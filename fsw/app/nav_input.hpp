#pragma once
// The nav input component (I/O thread, SPEC §8): NavState samples from the
// simulator (DDS) and joint measurements from the joint bus, each checked
// at the edge, paired by (episode, tick) into the NavFrame the executive
// latches (its external input). A bus that cycles on its own (CAN) is
// started on each new episode; a joint bus fault is reported once per
// onset and flagged in the frame (control then holds).
#include <cstdint>

#include "fsw/app/gnc_ports.hpp"
#include "fsw/exec/event_sink.hpp"
#include "fsw/io/dds_endpoint.hpp"
#include "fsw/io/dds_joint_bus.hpp"
#include "fsw/io/joint_bus.hpp"
#include "fsw/io/topics.hpp"
#include "fsw/model/robot_model.hpp"

namespace syncarm::app {

/// Bounds of a plausible NavState (docs/icd/inputs.md). Far outside the
/// motion-synchronization phase (SPEC §3-§4: base 5 m +- 0.25 m from the
/// target, spin <= 3.5 deg/s, EE speed < 0.1 m/s), so only a broken
/// estimator or link reaches them.
inline constexpr double kNavMaxPosition = 100.0;  ///< m: |r0|, |ee_p|
inline constexpr double kNavMaxRate = 1.0;        ///< rad/s: |w0|, |ee_w|, |target_w|
inline constexpr double kNavMaxSpeed = 10.0;      ///< m/s: |r0dot|, |ee_v|
/// |q0|^2 within 1 +- this; each element of ee_R ee_R^T - I within +- this.
inline constexpr double kNavUnitTolerance = 0.02;

/// Why a NavState sample is refused (an io::events::RejectReason), 0 when it
/// is accepted, checked in this order: another run (kWrongRun), a NaN or
/// infinity in a field the FSW uses (kNonFinite), a vector beyond its bound
/// above (kOutOfRange; target_w as w0), q0 or target_q not unit
/// (kBadQuaternion), ee_R not a rotation (kBadRotation). target_q and
/// target_w feed the run-time assurance guard's prediction.
int checkNavState(const syncarm_msg_NavState& s, std::uint32_t runId) noexcept;

/// kTickBackwards when (episode, tick) is of the episode last accepted and
/// older than its tick, other than tick 0 (a restarted simulator begins its
/// episode again); 0 otherwise (a resend of the same tick, a newer tick, a
/// new episode, or nothing accepted yet).
int checkNavOrder(std::uint32_t episode, std::uint32_t tick, bool haveLast,
                  std::uint32_t lastEpisode, std::uint32_t lastTick) noexcept;

/// The joint-state bounds (DdsJointBus::setRange): the controller's URDF
/// limits of its first 7 joints (position lower/upper, velocity).
io::JointRange jointRangeOf(const model::RobotModel& m) noexcept;

class NavInput {
 public:
  explicit NavInput(exec::EventSink& events) noexcept : m_events(events) {}
  /// The nav reader (on the domain's waitset) and the joint bus. Init time.
  /// Returns kOk or kDdsError.
  io::IoStatus prepare(io::DdsDomain& d, const io::Topics& t, std::uint32_t runId,
                       io::JointBus& bus) noexcept;
  /// Takes every new sample of both sources. I/O thread.
  void poll() noexcept;
  /// poll()'s step for one NavState: checked (checkNavState, checkNavOrder)
  /// and held, or counted (navRejected) and reported (kSampleRejected, a0
  /// kTopicNav, a1 the reason). Returns whether it is held. I/O thread.
  bool accept(const syncarm_msg_NavState& s) noexcept;
  /// The run whose samples are accepted (prepare sets it; unit tests without DDS).
  void setRunId(std::uint32_t runId) noexcept { m_runId = runId; }
  /// The joint bus polled and marked (prepare sets it; unit tests without DDS).
  void setJointBus(io::JointBus& bus) noexcept { m_bus = &bus; }

  /// A nav sample and a joint measurement of one (episode, tick) are held.
  bool pairReady() const noexcept;
  /// The held nav sample is (episode, tick).
  bool navIs(std::uint32_t episode, std::uint32_t tick) const noexcept;
  /// The held nav sample (valid after poll() found one).
  const syncarm_msg_NavState& nav() const noexcept { return m_nav; }
  /// Fills the state part of `f` (all but seq) from the held pair.
  void fill(NavFrame& f) noexcept;
  /// The joint bus's fault state into `f` (jointFault), with its events at an
  /// onset. Also on a stale tick: a bus that went silent with the sim's
  /// answers (a dead bridge in lockstep) is named, not only the stale nav.
  void markJointBus(NavFrame& f) noexcept;
  /// Forgets the held nav sample (and the joint one with `joint`).
  void consume(bool joint) noexcept;

  std::uint32_t navRejected() const noexcept { return m_navRejected; }
  std::uint32_t jointMissingTicks() const noexcept { return m_jointMissingTicks; }
  const io::JointBus& bus() const noexcept { return *m_bus; }

 private:
  exec::EventSink& m_events;
  io::Reader<syncarm_msg_NavState> m_reader;
  io::JointBus* m_bus = nullptr;
  std::uint32_t m_runId = 0;
  syncarm_msg_NavState m_nav{};
  io::JointMeasurement m_joint{};
  bool m_haveNav = false, m_haveJoint = false;
  bool m_haveAccepted = false;  ///< a nav sample was accepted since boot
  std::uint32_t m_acceptedEpisode = 0, m_acceptedTick = 0;  ///< the last one accepted
  std::uint32_t m_busEpisode = 0;  ///< the episode the joint bus was last started for
  bool m_busFaultReported = false;
  bool m_busSilentReported = false;
  std::uint32_t m_navRejected = 0;
  std::uint32_t m_jointMissingTicks = 0;
};

}  // namespace syncarm::app
