#pragma once
// CANopen node side of one joint drive (used by the bridge): the CiA 301 NMT
// state machine, SYNC-driven heartbeat, RPDO1 latched at the next SYNC, TPDO1
// on SYNC, a torque limit that refuses larger commands and reports them by
// EMCY, CiA 402 cyclic synchronous torque mode gated by the control word.
// No heap, no exceptions. Fault injection hooks for tests. The protocol it
// speaks (codec, COB-IDs, scalings) is the flight side's: fsw/canopen.

#include <array>
#include <atomic>
#include <cstdint>

#include "fsw/canopen/codec.hpp"

namespace syncarm::hil::canopen {

// The drive side speaks the flight protocol: its names are ours too.
using namespace syncarm::canopen;

/// Frames a node wants sent after one call (at most heartbeat + EMCY + TPDO).
struct NodeOutputs {
  std::array<CanFrame, 4> frames{};
  std::size_t count = 0;
  void push(const CanFrame& f) noexcept {
    if (count < frames.size()) frames[count++] = f;
  }
};

/// What handle() saw.
enum class NodeEvent : std::uint8_t {
  kNone = 0,  ///< not for this node, or consumed with no further action
  kSync,      ///< SYNC in OPERATIONAL: call latch(), step the joint, then sample()
  kIgnored,   ///< for this node but refused (wrong DLC / value): counted
};

/// Switches for fault-injection tests (a drive that dies, a muted heartbeat).
/// Atomic: a test may flip them while the drives run in their own thread.
struct NodeFaultInjection {
  std::atomic<bool> silent{false};       ///< sends nothing at all (a dead drive)
  std::atomic<bool> noHeartbeat{false};  ///< TPDOs continue, heartbeats stop
};

/// Counters of one node.
struct NodeCounters {
  std::uint64_t syncs = 0;
  std::uint64_t rpdos = 0;
  std::uint64_t refused = 0;  ///< RPDO1 torques beyond the limit
  std::uint64_t ignored = 0;  ///< frames for this node with a wrong DLC / value
};

/// One virtual joint drive. Construct, boot(), then handle() every frame.
class Node {
 public:
  /// `id` 1..kNodes; `torqueLimitNm` > 0: commands with |tau| above it are refused.
  Node(std::uint8_t id, double torqueLimitNm) noexcept;

  /// Power-on or reset: boot-up message, then PRE-OPERATIONAL.
  void boot(NodeOutputs& out) noexcept;

  /// Processes one received frame (NMT, SYNC, own RPDO1; others return kNone).
  NodeEvent handle(const CanFrame& f, NodeOutputs& out) noexcept;

  /// At SYNC: the command received since the previous SYNC becomes the output.
  /// Returns the torque to apply, N·m: 0 unless OPERATIONAL with operation
  /// enabled (control word 0x000F pattern, quick stop not active) and the
  /// command was accepted.
  double latch() noexcept;

  /// TPDO1 with the joint's position (rad) and velocity (rad/s) sampled for this SYNC.
  void sample(double position, double velocity, NodeOutputs& out) noexcept;

  [[nodiscard]] std::uint8_t id() const noexcept { return m_id; }
  [[nodiscard]] NmtState state() const noexcept { return m_state; }
  [[nodiscard]] double appliedTorque() const noexcept { return m_applied; }
  [[nodiscard]] const NodeCounters& counters() const noexcept { return m_counters; }
  NodeFaultInjection& inject() noexcept { return m_inject; }

 private:
  void push(NodeOutputs& out, const CanFrame& f) const noexcept;
  void onNmt(const NmtMsg& m, NodeOutputs& out) noexcept;
  void onRpdo(const Rpdo1& r, NodeOutputs& out) noexcept;

  std::uint8_t m_id;
  std::int32_t m_limitCounts;
  NmtState m_state = NmtState::kBootUp;
  Rpdo1 m_pending{};        ///< last accepted RPDO1 (CiA 301: PDO data persists)
  bool m_refusing = false;  ///< the last RPDO1 was refused; EMCY sent, not yet reset
  double m_applied = 0.0;
  std::uint64_t m_syncCount = 0;
  NodeCounters m_counters;
  NodeFaultInjection m_inject;
};

}  // namespace syncarm::hil::canopen
