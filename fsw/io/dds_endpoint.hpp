#pragma once
// Thin, allocation-free wrappers over the Cyclone DDS C API (STYLE §9): a
// participant, typed readers and writers with preallocated sample buffers,
// and one waitset. Entities are created in prepare() in a fixed order with
// the QoS named beside each (docs/icd/dds.md); every return code is checked
// and reported; only samples with valid_data are handed out.
// Thread context: one thread per DdsDomain (the owner's).
#include <dds/dds.h>

#include <array>
#include <cstddef>
#include <cstdint>

#include "fsw/exec/event_sink.hpp"
#include "fsw/io/io_events.hpp"
#include "fsw/io/io_status.hpp"

namespace syncarm::io {

/// QoS profiles of the ICD (docs/icd/dds.md §QoS).
enum class QosProfile : std::uint8_t {
  kStream,     ///< BEST_EFFORT, KEEP_LAST 1, VOLATILE: per-tick state and commands (lockstep resends)
  kCommand,    ///< RELIABLE, KEEP_LAST 16, VOLATILE: telecommands, acks, episode control
  kTelemetry,  ///< RELIABLE, KEEP_LAST 512, VOLATILE: telemetry frames
};

/// Largest DDS domain id Cyclone accepts (ports 7400 + 250 d + ...).
inline constexpr std::uint32_t kMaxDomainId = 232;

/// Reports a failed DDS call (rc < 0) as an event; returns true when rc >= 0.
bool ddsOk(dds_return_t rc, int site, exec::EventSink* events) noexcept;

/// The readers a writer has matched so far (-1 on error).
inline int matchedReaders(dds_entity_t writer) noexcept {
  dds_publication_matched_status_t st{};
  if (dds_get_publication_matched_status(writer, &st) < 0) return -1;
  return static_cast<int>(st.current_count);
}

/// The participant and its waitset. One per process.
class DdsDomain {
 public:
  DdsDomain() = default;
  ~DdsDomain();
  DdsDomain(const DdsDomain&) = delete;
  DdsDomain& operator=(const DdsDomain&) = delete;

  /// Creates the participant on `domainId` (0..232) and a waitset. The
  /// Cyclone config comes from CYCLONEDDS_URI (the launcher writes a
  /// loopback-only one) followed by our receive-buffer sizing
  /// (io_config.hpp, kDdsSizingXml). Returns kOk, kBadConfig (domain out of
  /// range, CYCLONEDDS_URI longer than 4 kB), kDdsError.
  IoStatus prepare(std::uint32_t domainId, exec::EventSink* events) noexcept;
  /// Creates a topic of type `desc` named `name`. Returns the entity or < 0.
  dds_entity_t topic(const dds_topic_descriptor_t* desc, const char* name) noexcept;
  /// A reader / writer on `topic` with `profile`. Returns the entity or < 0.
  dds_entity_t reader(dds_entity_t topic, QosProfile profile) noexcept;
  dds_entity_t writer(dds_entity_t topic, QosProfile profile) noexcept;
  /// Attaches a reader's data-available condition to the waitset.
  IoStatus attach(dds_entity_t reader) noexcept;
  /// Blocks until a sample arrives on an attached reader or `timeoutNs` passes.
  /// With a spin budget (setSpin), it first polls the waitset for up to that
  /// long and blocks only for what is left. Returns kOk (something to take),
  /// kTimeout, kDdsError.
  IoStatus wait(std::int64_t timeoutNs) noexcept;
  /// The most wait() polls before it blocks, ns (0: it blocks at once, the
  /// default; at most kMaxSpinNs). In lockstep the next sample often comes
  /// within tens of µs, sooner than a blocked thread is woken (docs/sil.md
  /// § Lockstep speed); the price is a CPU busy for up to the budget per
  /// wait. Returns kOk, or kBadConfig above kMaxSpinNs (the budget unchanged).
  IoStatus setSpin(std::int64_t spinNs) noexcept;
  [[nodiscard]] std::int64_t spinNs() const noexcept { return m_spinNs; }
  static constexpr std::int64_t kMaxSpinNs = 1'000'000;
  dds_entity_t participant() const noexcept { return m_participant; }
  exec::EventSink* events() const noexcept { return m_events; }

 private:
  dds_entity_t m_participant = 0;
  dds_entity_t m_waitset = 0;
  exec::EventSink* m_events = nullptr;
  std::int64_t m_spinNs = 0;
};

/// A typed reader with N preallocated samples (T: an idlc-generated fixed-size struct).
template <typename T, std::size_t N = 4>
class Reader {
 public:
  /// Creates the reader on an existing topic. Returns kOk or kDdsError.
  IoStatus prepare(DdsDomain& d, dds_entity_t topic, QosProfile profile, bool attach) noexcept {
    m_domain = &d;
    m_reader = d.reader(topic, profile);
    if (m_reader < 0) return IoStatus::kDdsError;
    for (std::size_t i = 0; i < N; ++i) m_ptrs[i] = &m_samples[i];
    return attach ? d.attach(m_reader) : IoStatus::kOk;
  }
  /// Takes what is there; calls f(const T&) for each valid sample, oldest
  /// first. Invalid samples (disposal / no-writer notices) are skipped.
  /// Returns the number of valid samples, or -1 on a DDS error (event logged).
  template <typename F>
  int take(F&& f) noexcept {
    if (m_reader <= 0) return -1;
    int valid = 0;
    while (true) {
      const dds_return_t n = dds_take(m_reader, m_ptrs.data(), m_infos.data(), N, N);
      if (!ddsOk(n, 10, m_domain->events())) return -1;
      for (dds_return_t i = 0; i < n; ++i) {
        if (!m_infos[static_cast<std::size_t>(i)].valid_data) continue;
        ++valid;
        f(m_samples[static_cast<std::size_t>(i)]);
      }
      if (n < static_cast<dds_return_t>(N)) return valid;
    }
  }
  dds_entity_t entity() const noexcept { return m_reader; }

 private:
  DdsDomain* m_domain = nullptr;
  dds_entity_t m_reader = 0;
  std::array<T, N> m_samples{};
  std::array<void*, N> m_ptrs{};
  std::array<dds_sample_info_t, N> m_infos{};
};

/// A typed writer.
template <typename T>
class Writer {
 public:
  /// Creates the writer on an existing topic. Returns kOk or kDdsError.
  IoStatus prepare(DdsDomain& d, dds_entity_t topic, QosProfile profile) noexcept {
    m_domain = &d;
    m_writer = d.writer(topic, profile);
    return m_writer < 0 ? IoStatus::kDdsError : IoStatus::kOk;
  }
  /// Publishes one sample. Returns kOk or kDdsError (event logged).
  IoStatus write(const T& sample) noexcept {
    if (m_writer <= 0) return IoStatus::kNotPrepared;
    return ddsOk(dds_write(m_writer, &sample), 20, m_domain->events()) ? IoStatus::kOk
                                                                       : IoStatus::kDdsError;
  }
  /// Readers matched so far (-1 on error).
  int matched() const noexcept { return matchedReaders(m_writer); }
  dds_entity_t entity() const noexcept { return m_writer; }

 private:
  DdsDomain* m_domain = nullptr;
  dds_entity_t m_writer = 0;
};

}  // namespace syncarm::io
