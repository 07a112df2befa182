// Seven virtual joint drives behind one or seven CAN ports.
#include "hil/bridge/drive_set.hpp"

#include "fsw/core/assert.hpp"

namespace syncarm::hil::bridge {

bool RigidJoints::step(std::span<const double> tau, std::span<double> qOut,
                       std::span<double> qdOut) noexcept {
  for (std::size_t i = 0; i < co::kNodes; ++i) {
    qOut[i] = q[i];
    qdOut[i] = qd[i];
    const double a = tau[i] / m_inertia;
    q[i] += qd[i] * m_dt + 0.5 * a * m_dt * m_dt;
    qd[i] += a * m_dt;
  }
  return true;
}

namespace {
template <std::size_t... I>
std::array<co::Node, co::kNodes> makeNodes(double limit, std::index_sequence<I...>) noexcept {
  return {co::Node(static_cast<std::uint8_t>(I + 1), limit)...};
}
}  // namespace

DriveSet::DriveSet(JointIo& io, double torqueLimitNm) noexcept
    : m_io(io), m_nodes(makeNodes(torqueLimitNm, std::make_index_sequence<co::kNodes>{})) {}

void DriveSet::attachShared(can::CanPort& port) noexcept {
  m_ports.fill(&port);
  m_shared = true;
}

void DriveSet::attachPerNode(std::span<can::CanPort* const> ports) noexcept {
  SYNCARM_ASSERT(ports.size() == co::kNodes);
  for (std::size_t i = 0; i < co::kNodes; ++i) {
    SYNCARM_ASSERT(ports[i] != nullptr);
    m_ports[i] = ports[i];
  }
  m_shared = false;
}

can::CanPort& DriveSet::portOf(std::size_t nodeIndex) noexcept {
  SYNCARM_ASSERT(m_ports[nodeIndex] != nullptr);
  return *m_ports[nodeIndex];
}

can::Status DriveSet::configure() noexcept {
  constexpr std::uint32_t kExact = can::kSffMask | can::kEffFlag | can::kRtrFlag;
  if (m_shared) {
    std::array<can::CanFilter, 2 + co::kNodes> f{};
    f[0] = {co::kCobNmt, kExact};
    f[1] = {co::kCobSync, kExact};
    for (std::uint8_t i = 0; i < co::kNodes; ++i) {
      f[2 + i] = {co::rpdo1Cob(static_cast<std::uint8_t>(i + 1)), kExact};
    }
    return portOf(0).setFilters(f);
  }
  for (std::uint8_t i = 0; i < co::kNodes; ++i) {
    const std::array<can::CanFilter, 3> f{{{co::kCobNmt, kExact},
                                           {co::kCobSync, kExact},
                                           {co::rpdo1Cob(static_cast<std::uint8_t>(i + 1)), kExact}}};
    const can::Status s = portOf(i).setFilters(f);
    if (s != can::Status::kOk) {
      return s;
    }
  }
  return can::Status::kOk;
}

can::Status DriveSet::sendOutputs(std::size_t nodeIndex, const co::NodeOutputs& out) noexcept {
  can::Status first = can::Status::kOk;
  for (std::size_t k = 0; k < out.count; ++k) {
    const can::Status s = portOf(nodeIndex).send(out.frames[k]);
    if (s == can::Status::kOk) {
      ++m_counters.txFrames;
    } else {
      ++m_counters.txErrors;
      if (first == can::Status::kOk) first = s;
    }
  }
  return first;
}

can::Status DriveSet::boot() noexcept {
  can::Status first = can::Status::kOk;
  for (std::size_t i = 0; i < co::kNodes; ++i) {
    co::NodeOutputs out;
    m_nodes[i].boot(out);
    const can::Status s = sendOutputs(i, out);
    if (first == can::Status::kOk) first = s;
  }
  return first;
}

can::Status DriveSet::onSync() noexcept {
  ++m_counters.syncs;
  std::array<double, co::kNodes> tau{};
  std::array<double, co::kNodes> q{};
  std::array<double, co::kNodes> qd{};
  for (std::size_t i = 0; i < co::kNodes; ++i) {
    tau[i] = m_nodes[i].latch();
  }
  if (!m_io.step(tau, q, qd)) {
    return can::Status::kOk;
  }
  can::Status first = can::Status::kOk;
  for (std::size_t i = 0; i < co::kNodes; ++i) {
    co::NodeOutputs out;
    m_nodes[i].sample(q[i], qd[i], out);
    const can::Status s = sendOutputs(i, out);
    if (first == can::Status::kOk) first = s;
  }
  return first;
}

// Hands a frame received on port `portIndex` to the node(s) behind it; `sync`
// becomes true when an OPERATIONAL node saw a SYNC.
can::Status DriveSet::dispatch(std::size_t portIndex, const can::CanFrame& f, bool& sync) noexcept {
  can::Status first = can::Status::kOk;
  const std::size_t lo = m_shared ? 0 : portIndex;
  const std::size_t hi = m_shared ? co::kNodes : portIndex + 1;
  for (std::size_t i = lo; i < hi; ++i) {
    co::NodeOutputs out;
    if (m_nodes[i].handle(f, out) == co::NodeEvent::kSync) {
      sync = true;
    }
    const can::Status s = sendOutputs(i, out);
    if (first == can::Status::kOk) first = s;
  }
  return first;
}

can::Status DriveSet::service(std::int64_t timeoutUs) noexcept {
  const std::size_t nPorts = m_shared ? 1 : co::kNodes;
  for (;;) {
    bool anything = false;
    bool sync = false;
    for (std::size_t p = 0; p < nPorts; ++p) {
      can::CanFrame f{};
      // Only the first port waits: a frame on one drive's socket is on all of them.
      const can::Status s = portOf(p).receive(f, (p == 0) ? timeoutUs : (anything ? timeoutUs : 0));
      if (s == can::Status::kTimeout) {
        continue;
      }
      if (s != can::Status::kOk) {
        ++m_counters.rxOther;
        if (s == can::Status::kErrorFrame || s == can::Status::kMalformed || s == can::Status::kBusOff) {
          anything = true;
          continue;
        }
        return s;
      }
      anything = true;
      const can::Status d = dispatch(p, f, sync);
      if (d != can::Status::kOk) {
        return d;
      }
    }
    if (sync) {
      const can::Status s = onSync();
      if (s != can::Status::kOk) {
        return s;
      }
    }
    if (!anything) {
      return can::Status::kOk;
    }
  }
}

}  // namespace syncarm::hil::bridge
