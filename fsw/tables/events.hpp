#pragma once
// A small, pluggable event interface for bad outside data and state changes
// (STYLE §7, channel 3). The executive's event log will implement EventSink;
// CountingEventSink is the fixed-storage default and what tests use.
// report() is called from the caller's thread (telecommand or guidance
// context): an implementation must be real-time safe and must not allocate.

#include <array>
#include <cstddef>
#include <cstdint>

namespace syncarm::tables {

enum class EventSeverity : std::uint8_t { kInfo, kWarningLo, kWarningHi };

/// Event ids of the table service; arg0/arg1 meanings beside each.
enum class EventId : std::uint16_t {
  kChunkRejected = 1,  ///< arg0 TableStatus, arg1 chunk offset
  kUploadRejected,     ///< arg0 TableStatus, arg1 requested size
  kCommitRejected,     ///< arg0 TableStatus, arg1 image version in the header (0 if unread)
  kCommitAccepted,     ///< arg0 new image version, arg1 active version
  kSwapped,            ///< arg0 now-active version, arg1 previous version (0: none)
  kRollbackRequested,  ///< arg0 version to return to, arg1 active version
  kRollbackRejected,   ///< arg0 TableStatus
  kBootLoaded,         ///< arg0 image version
  kBootHold,           ///< arg0 TableStatus (why no policy: guidance stays in HOLD)
  kPersistFailed,      ///< arg0 errno
};

struct Event {
  EventId id{};
  EventSeverity severity = EventSeverity::kInfo;
  std::uint32_t arg0 = 0;
  std::uint32_t arg1 = 0;
};

/// Where a component reports events. Not owning; must outlive the component.
class EventSink {
 public:
  virtual void report(const Event& event) noexcept = 0;

 protected:
  ~EventSink() = default;
};

/// Keeps the last kCapacity events in a ring and a total count.
class CountingEventSink final : public EventSink {
 public:
  static constexpr std::size_t kCapacity = 64;

  void report(const Event& event) noexcept override {
    m_ring[m_total % kCapacity] = event;
    ++m_total;
  }
  /// Events reported since construction.
  std::uint64_t total() const noexcept { return m_total; }
  /// The most recent event (default Event if none).
  Event last() const noexcept { return m_total == 0 ? Event{} : m_ring[(m_total - 1) % kCapacity]; }
  /// How many of the retained events have this id.
  std::size_t countOf(EventId id) const noexcept {
    std::size_t n = 0;
    const std::size_t kept = m_total < kCapacity ? static_cast<std::size_t>(m_total) : kCapacity;
    for (std::size_t i = 0; i < kept; ++i) n += m_ring[i].id == id ? 1 : 0;
    return n;
  }

 private:
  std::array<Event, kCapacity> m_ring{};
  std::uint64_t m_total = 0;
};

}  // namespace syncarm::tables
