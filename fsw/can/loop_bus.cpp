// In-memory broadcast bus for host tests.
#include "fsw/can/loop_bus.hpp"

#include "fsw/core/assert.hpp"

namespace syncarm::can {

LoopBus::LoopBus() {
  for (LoopPort& p : m_ports) {
    p.m_bus = this;
  }
}

LoopPort& LoopBus::port(std::size_t i) noexcept {
  SYNCARM_ASSERT(i < kLoopPorts);
  return m_ports[i];
}

Status LoopBus::inject(const CanFrame& f) noexcept {
  broadcast(nullptr, f);
  return Status::kOk;
}

void LoopBus::broadcast(const LoopPort* from, const CanFrame& f) noexcept {
  ++m_frames;
  for (LoopPort& p : m_ports) {
    if (&p != from) {
      p.deliver(f);
    }
  }
}

void LoopPort::deliver(const CanFrame& f) noexcept {
  if (!passes(f, std::span(m_filters.data(), m_filterCount))) {
    ++m_stats.rxFiltered;
    return;
  }
  if (m_count == m_queue.size()) {
    ++m_stats.dropped;
    return;
  }
  m_queue[(m_head + m_count) % m_queue.size()] = f;
  ++m_count;
}

Status LoopPort::setFilters(std::span<const CanFilter> filters) noexcept {
  if (filters.size() > kMaxFilters) {
    return Status::kBadArgument;
  }
  for (std::size_t i = 0; i < filters.size(); ++i) {
    m_filters[i] = filters[i];
  }
  m_filterCount = filters.size();
  return Status::kOk;
}

Status LoopPort::send(const CanFrame& frame) noexcept {
  if (frame.dlc > kMaxDlc) {
    return Status::kBadArgument;
  }
  if (m_bus->m_busOff) {
    ++m_stats.txErrors;
    m_state = BusState::kBusOff;
    return Status::kBusOff;
  }
  ++m_stats.txFrames;
  m_bus->broadcast(this, frame);
  return Status::kOk;
}

Status LoopPort::receive(CanFrame& out, std::int64_t /*timeoutUs: never blocks*/) noexcept {
  out = CanFrame{};
  if (m_count == 0) {
    return Status::kTimeout;
  }
  out = m_queue[m_head];
  m_head = (m_head + 1) % m_queue.size();
  --m_count;
  if (out.isError()) {
    ++m_stats.errorFrames;
    return applyErrorFrame(out, m_state);
  }
  ++m_stats.rxFrames;
  return Status::kOk;
}

}  // namespace syncarm::can
