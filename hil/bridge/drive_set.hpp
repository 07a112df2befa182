#pragma once
// The 7 virtual joint drives on the bus side of the bridge: CANopen nodes,
// their ports, and the joint behind them (JointIo: the simulator over DDS in
// SIL, or RigidJoints for standalone runs and tests). Two layouts: one shared
// port for all nodes (CAN-over-UDP, loop bus), or one port per node with its
// own CAN_RAW_FILTER (SocketCAN, as seven separate drives would have).

#include <array>
#include <cstdint>
#include <span>

#include "fsw/can/can_port.hpp"
#include "hil/canopen/node.hpp"

namespace syncarm::hil::bridge {

namespace co = syncarm::hil::canopen;

/// What the drives actuate and sense. Called once per SYNC in OPERATIONAL.
class JointIo {
 public:
  virtual ~JointIo() = default;
  /// Applies `tau` (N·m, one per joint, latched at this SYNC) over the coming
  /// tick and returns the joint state sampled for this SYNC (rad, rad/s).
  /// Returns false when no sample is available (the drives then send no TPDO1).
  virtual bool step(std::span<const double> tau, std::span<double> q,
                    std::span<double> qd) noexcept = 0;
};

/// Seven independent joints of inertia J (kg m^2) each: J qdd = tau, tau held
/// over each tick of dt (exact integration for piecewise-constant torque).
/// The sample returned at SYNC k is the state at t_k (before the tick's torque
/// acts), so position k+1 reflects the torque latched at SYNC k.
class RigidJoints final : public JointIo {
 public:
  RigidJoints(double inertia, double dt) noexcept : m_inertia(inertia), m_dt(dt) {}
  bool step(std::span<const double> tau, std::span<double> q,
            std::span<double> qd) noexcept override;
  std::array<double, co::kNodes> q{};   ///< rad
  std::array<double, co::kNodes> qd{};  ///< rad/s

 private:
  double m_inertia;
  double m_dt;
};

/// Most frames a drive set sends per SYNC: 7 TPDO1 + 7 heartbeats + 7 EMCY.
inline constexpr std::size_t kMaxTxPerSync = 3 * co::kNodes;

/// Counters of the drive set.
struct DriveSetCounters {
  std::uint64_t syncs = 0;  ///< SYNCs acted on
  std::uint64_t txFrames = 0;
  std::uint64_t txErrors = 0;
  std::uint64_t rxOther = 0;  ///< error frames, malformed input, timeouts mid-SYNC
};

/// The drives. Construct, attach ports, configure(), boot(), then service().
class DriveSet {
 public:
  DriveSet(JointIo& io, double torqueLimitNm) noexcept;

  /// All nodes on one port (filters: the union of the nodes' COB-IDs).
  void attachShared(can::CanPort& port) noexcept;
  /// Node i+1 on ports[i], each with its own filter (NMT, SYNC, its RPDO1).
  void attachPerNode(std::span<can::CanPort* const> ports) noexcept;

  /// Sets the acceptance filters. Returns the first failing port status, or kOk.
  can::Status configure() noexcept;
  /// Boots every node (boot-up messages). Returns kOk or the first send failure.
  can::Status boot() noexcept;

  /// Receives and handles frames for up to `timeoutUs` per wait until one
  /// wait comes back empty. A SYNC runs the joints once every node has it
  /// (per-node ports receive it separately), then the TPDO1s go out.
  /// Returns kOk, or the first port status that is not kOk/kTimeout.
  can::Status service(std::int64_t timeoutUs) noexcept;

  co::Node& node(std::uint8_t id) noexcept { return m_nodes[id - 1]; }
  [[nodiscard]] const DriveSetCounters& counters() const noexcept { return m_counters; }

 private:
  can::Status sendOutputs(std::size_t nodeIndex, const co::NodeOutputs& out) noexcept;
  can::Status flush(std::size_t lo, std::size_t hi) noexcept;
  can::Status dispatch(std::size_t portIndex, const can::CanFrame& f) noexcept;
  can::Status onSync() noexcept;
  can::CanPort& portOf(std::size_t nodeIndex) noexcept;

  JointIo& m_io;
  std::array<co::Node, co::kNodes> m_nodes;
  std::array<can::CanPort*, co::kNodes> m_ports{};
  bool m_shared = true;
  std::array<bool, co::kNodes> m_syncSeen{};  ///< node i has the SYNC being assembled
  std::size_t m_syncSeenCount = 0;
  DriveSetCounters m_counters;
};

}  // namespace syncarm::hil::bridge
