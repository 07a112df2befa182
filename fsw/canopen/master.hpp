#pragma once
// CANopen master of the joint bus, the FSW side (used by fsw/io): NMT master,
// SYNC producer, TPDO1 consumer, RPDO1 producer, heartbeat consumer, EMCY
// consumer, per-node health with detection latency counted in ticks.
//
// One cycle per executive tick k (docs/icd/can.md §Timing):
//   collect(k)        TPDO1s answering SYNC(k), heartbeats, EMCY; health
//   sendTorques(tau)  RPDO1 to every node (applied by the drives at SYNC(k+1))
//   sendSync(k+1)     the SYNC that closes tick k and opens tick k+1
// sendSync(0) opens the first tick. Flight rules: no heap, no exceptions, every
// port status checked; bad frames from outside are counted and dropped.

#include <array>
#include <cstdint>
#include <span>

#include "fsw/can/can_port.hpp"
#include "fsw/canopen/codec.hpp"
#include "fsw/core/assert.hpp"

namespace syncarm::canopen {

/// Result of a master call.
enum class [[nodiscard]] MasterStatus : std::uint8_t{
    kOk = 0,
    kNodeFault,    ///< (collect) at least one node is flagged lost / in EMCY / not operational
    kBusOff,       ///< the port reported bus-off (error frame or refused send)
    kPortError,    ///< the port failed (kOsError / kWrongState); see portStatus()
    kBadArgument,  ///< non-finite torque or wrong span size
};
const char* toString(MasterStatus s) noexcept;

/// Fault bits of one node (NodeHealth::faults).
enum NodeFaultBit : std::uint8_t {
  kFaultTpdoLost = 0x01,        ///< no TPDO1 for kTpdoMissLimit consecutive SYNCs
  kFaultHeartbeatLost = 0x02,   ///< no heartbeat for kHeartbeatTimeoutTicks
  kFaultEmcy = 0x04,            ///< an EMCY with a non-zero code is active
  kFaultNotOperational = 0x08,  ///< heartbeat reports a state other than operational (after start)
};

/// What the master knows about one drive.
struct NodeHealth {
  NmtState state = NmtState::kBootUp;  ///< as its last heartbeat reported
  bool seen = false;                   ///< any heartbeat received
  bool heartbeatSinceStart = false;    ///< a heartbeat arrived after the last NMT start
  std::uint64_t lastTpdoTick = 0;      ///< tick of the last TPDO1 (valid when tpdoSeen)
  bool tpdoSeen = false;
  std::uint64_t lastHeartbeatTick = 0;  ///< tick during which the last heartbeat arrived
  std::uint32_t missedTpdo = 0;         ///< consecutive SYNCs without TPDO1
  std::uint32_t emcyCount = 0;
  std::uint16_t lastEmcyCode = 0;
  std::int32_t lastEmcyDetail = 0;
  std::uint8_t faults = 0;      ///< NodeFaultBit set
  std::uint64_t faultTick = 0;  ///< tick at which `faults` last gained a bit
};

/// One joint's state from its last TPDO1, SI units.
struct JointSample {
  double position = 0.0;  ///< rad
  double velocity = 0.0;  ///< rad/s
  bool fresh = false;     ///< true when it answers this tick's SYNC
};

/// Counters of what came from outside (telemetry).
struct MasterCounters {
  std::uint64_t rxFrames = 0;
  std::uint64_t txFrames = 0;
  std::uint64_t unknownCob = 0;  ///< unknown COB-ID, extended, remote, or a node id > 7
  std::uint64_t wrongDlc = 0;    ///< known COB-ID with the wrong length
  std::uint64_t badValue = 0;    ///< undefined heartbeat state etc.
  std::uint64_t unexpected = 0;  ///< master-only frames (SYNC/NMT/RPDO) from someone else
  std::uint64_t lateTpdo = 0;    ///< TPDO1 arriving after its tick was collected
  std::uint64_t duplicateTpdo = 0;
  std::uint64_t errorFrames = 0;
  std::uint64_t busOff = 0;
  std::uint64_t malformed = 0;    ///< transport-level decode failures
  std::uint64_t unsupported = 0;  ///< well-formed frames the port skipped (CAN FD)
  std::uint64_t busSilent = 0;    ///< times the bus was declared silent
  std::uint64_t emcy = 0;
  std::uint64_t torqueSaturated = 0;  ///< torque commands clipped to the int32 range
};

/// The joint-bus master. Construct on a port, configure(), then cycle.
class Master {
 public:
  explicit Master(can::CanPort& port) noexcept : m_port(port) {}

  /// Accept-all filter on the port (the master counts what it does not know).
  /// Returns kOk, kPortError.
  MasterStatus configure() noexcept;

  /// NMT: processes what is queued, then sends `command` to `node` (0: all).
  /// Returns kOk, kBusOff, kPortError.
  MasterStatus sendNmt(NmtCommand command, std::uint8_t node) noexcept;

  /// Sends SYNC for tick `tick` and opens its collection window; frames still
  /// queued from the closing tick are processed first (a TPDO1 among them is late).
  /// Returns kOk, kBusOff, kPortError.
  MasterStatus sendSync(std::uint64_t tick) noexcept;

  /// Receives until every node answered the last SYNC (each wait up to
  /// `timeoutUs`; the window ends at the first empty wait; nodes already
  /// flagged lost are not waited for), then takes what
  /// else is already queued (heartbeats, EMCY, error frames), then updates health. Joint samples of
  /// nodes that did not answer keep their last value with fresh = false. Returns kOk, kNodeFault,
  /// kBusOff, kPortError.
  MasterStatus collect(std::int64_t timeoutUs) noexcept;

  /// collect() in pieces, for a caller that must keep serving other inputs
  /// while the drives answer: beginCollect() once per SYNC, gather() as often
  /// as needed (receives for up to `sliceUs` while TPDO1s are missing, then
  /// what is queued; kOk, kBusOff, kPortError), endCollect() to close the
  /// window (health; kOk, kNodeFault, kBusOff). The same frames give the
  /// same result as one collect().
  void beginCollect() noexcept;
  MasterStatus gather(std::int64_t sliceUs) noexcept { return pump(sliceUs, /*late=*/false); }
  MasterStatus endCollect() noexcept;
  /// Every node not flagged lost has answered the last SYNC.
  [[nodiscard]] bool answeredAll() const noexcept { return allExpectedAnswered(); }

  /// RPDO1 to node i+1 with tau[i] (N·m) and `controlWord`. tau.size() must be
  /// kNodes. A batching port sends them with the next sendSync() (one datagram). Returns kOk,
  /// kBadArgument (size / non-finite, nothing sent), kBusOff, kPortError.
  MasterStatus sendTorques(std::span<const double> tau, std::uint16_t controlWord) noexcept;

  /// Joint i (0-based, < kNodes) as last received. Asserts on a bad index.
  [[nodiscard]] const JointSample& joint(std::size_t i) const noexcept {
    SYNCARM_ASSERT(i < kNodes);
    return m_joints[i];
  }
  /// Node i (1-based node id, 1..kNodes) health. Asserts on a bad id.
  [[nodiscard]] const NodeHealth& health(std::uint8_t node) const noexcept {
    SYNCARM_ASSERT(node >= 1 && node <= kNodes);
    return m_health[node - 1];
  }
  [[nodiscard]] const MasterCounters& counters() const noexcept { return m_counters; }
  /// True when any node has a fault bit or the bus is off or silent: the FSW goes HOLD.
  [[nodiscard]] bool faulted() const noexcept;
  [[nodiscard]] bool busOff() const noexcept { return m_busOff; }
  /// True while no drive has sent anything for kBusSilentLimit SYNCs in a row
  /// (after NMT start): the whole bus is gone, not one drive. Cleared by the
  /// next frame from any drive.
  [[nodiscard]] bool busSilent() const noexcept { return m_busSilent; }
  /// Tick at which the bus was last declared silent (valid when busSilent()).
  [[nodiscard]] std::uint64_t busSilentTick() const noexcept { return m_busSilentTick; }
  /// Tick at which the bus-off was first seen (valid when busOff()).
  [[nodiscard]] std::uint64_t busOffTick() const noexcept { return m_busOffTick; }
  /// The tick of the SYNC last sent.
  [[nodiscard]] std::uint64_t tick() const noexcept { return m_tick; }
  /// The last port status that was not kOk/kTimeout (diagnostics).
  [[nodiscard]] can::Status portStatus() const noexcept { return m_portStatus; }

 private:
  MasterStatus send(const CanFrame& f) noexcept;
  MasterStatus flush() noexcept;
  MasterStatus portResult(can::Status s) noexcept;
  /// Bus-off seen (a refused send or an error frame): the first sight since
  /// the last restart sets busOff(), busOffTick() and counts one bus-off.
  void latchBusOff() noexcept;
  MasterStatus pump(std::int64_t timeoutUs, bool late) noexcept;
  [[nodiscard]] bool allExpectedAnswered() const noexcept;
  void handle(const CanFrame& f, bool late) noexcept;
  void onTpdo(const CanFrame& f, bool late) noexcept;
  void onHeartbeat(const CanFrame& f) noexcept;
  void onEmcy(const CanFrame& f) noexcept;
  void setFault(NodeHealth& h, std::uint8_t bit) noexcept;
  MasterStatus evaluate() noexcept;
  void evaluateBus() noexcept;

  can::CanPort& m_port;
  std::array<JointSample, kNodes> m_joints{};
  std::array<NodeHealth, kNodes> m_health{};
  std::array<bool, kNodes> m_answered{};
  MasterCounters m_counters;
  std::uint64_t m_tick = 0;
  bool m_started = false;  ///< NMT start sent: heartbeat states other than operational are faults
  bool m_busOff = false;
  std::uint64_t m_busOffTick = 0;
  bool m_syncSent = false;
  bool m_heardDrive = false;        ///< a frame from a drive since the last evaluate()
  std::uint32_t m_silentSyncs = 0;  ///< consecutive SYNCs collected with no drive heard
  bool m_busSilent = false;
  std::uint64_t m_busSilentTick = 0;
  can::Status m_portStatus = can::Status::kOk;
};

}  // namespace syncarm::canopen
