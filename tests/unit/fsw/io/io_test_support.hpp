#pragma once
// Small helpers of the fsw/io unit tests (no DDS domain anywhere): an
// unthrottled recording event sink and telecommand builders; the scratch
// folder for the table service's persisted image is tests/support's.

#include <array>
#include <cstdint>
#include <cstring>
#include <vector>

#include "fsw/exec/event_sink.hpp"
#include "fsw/exec/rate_group_table.hpp"
#include "fsw/io/telecommand.hpp"
#include "fsw/nn/crc32c.hpp"
#include "tests/support/scratch_dir.hpp"

namespace syncarm::io::test {

inline constexpr std::uint32_t kRunId = 4242;
/// The ground client (source) of the single-client tests.
inline constexpr std::uint32_t kSource = 1;

/// The flight rate-group table with overruns logged only (as the SIL's).
inline constexpr std::array<exec::RateGroupSpec, 4> kLoggedFlightTable =
    exec::withPolicy(exec::kFlightRateGroups, exec::OverrunPolicy::kLog);

/// Keeps every reported event (up to kCapacity) with no throttle, so a test
/// can check the exact event of each rejection. Fixed storage, no heap.
class RecordingSink final : public exec::EventSink {
 public:
  static constexpr std::size_t kCapacity = 256;
  void report(exec::EventId id, exec::Severity severity, std::int32_t a0,
              std::int32_t a1) noexcept override {
    if (m_count < kCapacity) m_events[m_count] = exec::Event{0, id, severity, a0, a1};
    ++m_count;
  }
  /// Events reported since construction.
  std::size_t size() const noexcept { return m_count; }
  /// The most recent event (all zero when none).
  exec::Event last() const noexcept {
    return m_count == 0 ? exec::Event{} : m_events[(m_count - 1) % kCapacity];
  }
  /// Stored event `i` (i < min(size(), kCapacity)).
  exec::Event at(std::size_t i) const noexcept { return m_events[i % kCapacity]; }
  /// How many stored events have this id.
  std::size_t countOf(exec::EventId id) const noexcept {
    std::size_t n = 0;
    for (std::size_t i = 0; i < m_count && i < kCapacity; ++i) n += m_events[i].id == id ? 1 : 0;
    return n;
  }

 private:
  std::array<exec::Event, kCapacity> m_events{};
  std::size_t m_count = 0;
};

using syncarm::test::ScratchDir;

/// A telecommand of run `runId` from `source` with every field but these zero.
inline void makeTc(syncarm_msg_Telecommand& tc, std::uint32_t runId, std::uint32_t seq, TcKind kind,
                   std::uint32_t arg0 = 0, std::uint32_t source = kSource) {
  std::memset(&tc, 0, sizeof(tc));
  tc.run_id = runId;
  tc.source = source;
  tc.seq = seq;
  tc.kind = static_cast<std::uint8_t>(kind);
  tc.arg0 = arg0;
}

/// A CHUNK carrying bytes [at, at + n) of `image` with their CRC-32C.
inline void makeChunk(syncarm_msg_Telecommand& tc, std::uint32_t runId, std::uint32_t seq,
                      const std::vector<std::uint8_t>& image, std::size_t at, std::size_t n,
                      std::uint32_t source = kSource) {
  makeTc(tc, runId, seq, TcKind::kChunk, static_cast<std::uint32_t>(at), source);
  std::memcpy(tc.data, image.data() + at, n);
  tc.length = static_cast<std::uint32_t>(n);
  tc.crc = nn::crc32c(image.data() + at, n);
}

}  // namespace syncarm::io::test
