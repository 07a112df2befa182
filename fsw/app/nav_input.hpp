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
#include "fsw/io/joint_bus.hpp"
#include "fsw/io/topics.hpp"

namespace syncarm::app {

/// Why a NavState sample is refused (an io::events::RejectReason), 0 when it
/// is accepted: another run, a non-finite field, a quaternion not unit (2 %).
int checkNavState(const syncarm_msg_NavState& s, std::uint32_t runId) noexcept;

class NavInput {
 public:
  explicit NavInput(exec::EventSink& events) noexcept : m_events(events) {}
  /// The nav reader (on the domain's waitset) and the joint bus. Init time.
  /// Returns kOk or kDdsError.
  io::IoStatus prepare(io::DdsDomain& d, const io::Topics& t, std::uint32_t runId,
                       io::JointBus& bus) noexcept;
  /// Takes every new sample of both sources. I/O thread.
  void poll() noexcept;

  /// A nav sample and a joint measurement of one (episode, tick) are held.
  bool pairReady() const noexcept;
  /// The held nav sample is (episode, tick).
  bool navIs(std::uint32_t episode, std::uint32_t tick) const noexcept;
  /// The held nav sample (valid after poll() found one).
  const syncarm_msg_NavState& nav() const noexcept { return m_nav; }
  /// Fills the state part of `f` (all but seq) from the held pair.
  void fill(NavFrame& f) noexcept;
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
  std::uint32_t m_busEpisode = 0;  ///< the episode the joint bus was last started for
  bool m_busFaultReported = false;
  std::uint32_t m_navRejected = 0;
  std::uint32_t m_jointMissingTicks = 0;
};

}  // namespace syncarm::app
