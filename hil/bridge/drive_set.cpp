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
    const std::array<can::CanFilter, 3> f{
        {{co::kCobNmt, kExact},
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

// Sends what batching ports queued (one datagram per port; a no-op elsewhere).
can::Status DriveSet::flush(std::size_t lo, std::size_t hi) noexcept {
  can::Status first = can::Status::kOk;
  for (std::size_t i = lo; i < hi; ++i) {
    if (m_shared && i > lo) break;  // one port behind every node
    const can::Status s = portOf(i).flush();
    if (s != can::Status::kOk) {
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
  const can::Status f = flush(0, co::kNodes);
  return first != can::Status::kOk ? first : f;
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
    return flush(0, co::kNodes);  // no answer; whatever was queued still goes
  }
  can::Status first = can::Status::kOk;
  for (std::size_t i = 0; i < co::kNodes; ++i) {
    co::NodeOutputs out;
    m_nodes[i].sample(q[i], qd[i], out);
    const can::Status s = sendOutputs(i, out);
    if (first == can::Status::kOk) first = s;
  }
  const can::Status f = flush(0, co::kNodes);  // the tick's TPDO1s (+ heartbeats) together
  return first != can::Status::kOk ? first : f;
}

// Hands a frame received on port `portIndex` to the node(s) behind it and
// marks a SYNC as seen by them.
can::Status DriveSet::dispatch(std::size_t portIndex, const can::CanFrame& f) noexcept {
  can::Status first = can::Status::kOk;
  const std::size_t lo = m_shared ? 0 : portIndex;
  const std::size_t hi = m_shared ? co::kNodes : portIndex + 1;
  const bool isSync = co::classify(f).kind == co::MessageKind::kSync;
  for (std::size_t i = lo; i < hi; ++i) {
    co::NodeOutputs out;
    (void)m_nodes[i].handle(f, out);  // a SYNC is acted on below, once all nodes have it
    if (isSync && !m_syncSeen[i]) {
      m_syncSeen[i] = true;
      ++m_syncSeenCount;
    }
    const can::Status s = sendOutputs(i, out);
    if (first == can::Status::kOk) first = s;
  }
  const can::Status flushed = flush(lo, hi);
  return first != can::Status::kOk ? first : flushed;
}

can::Status DriveSet::service(std::int64_t timeoutUs) noexcept {
  const std::size_t nPorts = m_shared ? 1 : co::kNodes;
  for (;;) {
    bool anything = false;
    for (std::size_t p = 0; p < nPorts; ++p) {
      // A port whose node already has this SYNC waits until every node has it:
      // vcan delivers to each socket in its own time, and a second SYNC must
      // not merge into the first. Wait on port 0 when idle, on laggards when
      // a SYNC is partly in; otherwise poll.
      if (m_syncSeen[p]) {
        continue;
      }
      const bool wait = (m_syncSeenCount == 0) ? (p == 0) : true;
      can::CanFrame f{};
      const can::Status s = portOf(p).receive(f, wait ? timeoutUs : 0);
      if (s == can::Status::kTimeout) {
        continue;
      }
      anything = true;
      if (s != can::Status::kOk) {
        ++m_counters.rxOther;
        if (s == can::Status::kErrorFrame || s == can::Status::kMalformed ||
            s == can::Status::kUnsupported || s == can::Status::kBusOff) {
          continue;
        }
        return s;
      }
      const can::Status d = dispatch(p, f);
      if (d != can::Status::kOk) {
        return d;
      }
    }
    if (m_syncSeenCount == co::kNodes) {
      m_syncSeen.fill(false);
      m_syncSeenCount = 0;
      const can::Status s = onSync();
      if (s != can::Status::kOk) {
        return s;
      }
      continue;
    }
    if (!anything) {
      return can::Status::kOk;
    }
  }
}

}  // namespace syncarm::hil::bridge
